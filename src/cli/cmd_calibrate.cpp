#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/io/study_io.hpp"
#include "garst/study/calibration.hpp"
#include "garst/util/error.hpp"
#include "interrupt.hpp"
#include "options.hpp"
#include "study_output.hpp"

namespace garst::cli {

namespace {

void print_header() {
  std::printf("%9s %8s", "phi_s", "score");
  for (const auto& p : paper_table2())
    std::printf(" | n=%-2d succ%%  compl  quench   FER", p.fires);
  std::printf("\n%9s %8s", "paper", "");
  for (const auto& p : paper_table2())
    std::printf(" |      %5.1f %6.2f %7.2f %5.2f", p.success_rate, p.mean_completion_min,
                p.mean_quench_min, p.mean_fer);
  std::printf("\n");
}

void print_point(const CalibrationPoint& point) {
  std::printf("%9.4f %8.4f", point.spread_rate, point.score);
  for (const auto& row : point.rows)
    std::printf(" | n=%-2d %5.1f %6.2f %7.2f %5.2f", row.fires, row.success_rate,
                row.mean_completion_min, row.mean_quench_min, row.mean_fer);
  std::printf("\n");
  std::fflush(stdout);
}

}  // namespace

void add_calibrate(CLI::App& app) {
  struct Args {
    CalibrationOptions options;
    double from = 0.03, to = 0.15, step = 0.01;
    std::string json_out;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  args->options.study.runs = 100;
  auto* cmd = app.add_subcommand("calibrate",
                                 "Sweep the spread rate and score our Table II against the paper's "
                                 "(sum of squared log-ratios)");
  cmd->add_option("--from", args->from, "First spread rate, m/s")
      ->capture_default_str()
      ->check(finite_range(options::kSpreadRate));
  cmd->add_option("--to", args->to, "Last spread rate, m/s")
      ->capture_default_str()
      ->check(finite_range(options::kSpreadRate));
  cmd->add_option("--step", args->step, "Step, m/s")
      ->capture_default_str()
      ->check(finite_range(options::kSpreadRate));
  cmd->add_option("--seeds", args->options.seeds,
                  "Study seeds (fire layouts), comma-separated; results pooled")
      ->delimiter(',')
      ->capture_default_str()
      ->check(seed_value());
  cmd->add_option("--fires", args->options.study.fires, "Numbers of fires, comma-separated")
      ->delimiter(',')
      ->capture_default_str()
      ->check(finite_range(options::kFires));
  cmd->add_option("--uavs", args->options.study.generator.uavs, "UAVs")
      ->capture_default_str()
      ->check(finite_range(options::kUavs));
  cmd->add_option("--runs", args->options.study.runs, "Runs per number of fires and seed")
      ->capture_default_str()
      ->check(finite_range(options::kRuns));
  cmd->add_option("--solver", args->options.study.solver, "Solver")->capture_default_str();
  cmd->add_option("--threads", args->options.study.threads, "Threads (same result for any)")
      ->capture_default_str()
      ->check(finite_range(options::kThreads));
  cmd->add_option("--json", args->json_out,
                  "Write every point (spread rate, score, pooled rows) as JSON");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress bar");
  add_evaluation_options(*cmd, args->options.study.solve.evaluation);
  cmd->callback([args] {
    io::check_output_paths({args->json_out});
    check_paper_rows(args->options.study.fires, "--fires");
    // Its table is printed on stdout as the points are scored, so stdout cannot carry the JSON.
    if (io::is_stdio(args->json_out))
      throw InputError("calibrate prints its table on stdout: give --json a file, not -");
    args->options.spread_rates = spread_rate_grid(args->from, args->to, args->step);
    args->options.study.solve.interrupt = catch_interrupts();
    auto bar = std::make_shared<ProgressBar>();
    if (!args->quiet) args->options.progress = [bar](int done, int total) { (*bar)(done, total); };
    // `args` owns the checkpoint that holds this queue: a raw pointer here, for a shared_ptr would
    // make a cycle that is never freed (LeakSanitizer reports it).
    const auto queue = [study = args.get()](StudyOutput& out, const CalibrationResult& r) {
      if (!study->json_out.empty())
        out.write(study->json_out, io::calibration_to_json(r).dump(2) + "\n");
    };
    args->options.checkpoint = checkpoints<CalibrationResult>(queue);
    const CalibrationResult r = calibrate_spread_rate(args->options);
    if (!is_output_process()) return;
    StudyOutput out(r.failure);
    queue(out, r);
    std::size_t runs = 0;
    for (const auto& point : r.points)
      for (const auto& row : point.rows) runs += static_cast<std::size_t>(row.runs);
    out.finish(runs);
    print_header();
    for (const auto& point : r.points) print_point(point);
    std::printf("best phi_s = %.4f m/s (score %.4f)\n", r.points[r.best].spread_rate,
                r.points[r.best].score);
  });
}

}  // namespace garst::cli
