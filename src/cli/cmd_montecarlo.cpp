#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "dynamic_options.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/io/study_io.hpp"
#include "garst/study/montecarlo.hpp"
#include "garst/study/work_estimate.hpp"
#include "garst/util/error.hpp"
#include "interrupt.hpp"
#include "options.hpp"
#include "solver_options.hpp"
#include "study_output.hpp"
#include "summary.hpp"

namespace garst::cli {

namespace {

std::string table(const MonteCarloResult& r) {
  std::ostringstream out;
  char line[256];
  out << "Table II (means over all runs)\n";
  std::snprintf(line, sizeof line, "%5s %5s %6s %9s %16s %13s %9s %9s\n", "n", "m", "runs",
                "success%", "completion_min", "quench_min", "FER", "mean_inf");
  out << line;
  for (const auto& row : r.rows) {
    std::snprintf(line, sizeof line, "%5d %5d %6d %9.1f %16.2f %13.2f %9.2f %9.3f\n", row.fires,
                  row.uavs, row.runs, row.success_rate, row.mean_completion_min,
                  row.mean_quench_min, row.mean_fer, row.mean_infeasible);
    out << line;
  }
  for (const auto& row : r.rows) {
    if (!row.clairvoyant) continue;
    std::snprintf(line, sizeof line, "%5s %5s %6s %9.1f %16s %13.2f %9s %9.3f  (clairvoyant)\n", "",
                  "", "", row.clairvoyant->success_rate, "", row.clairvoyant->mean_quench_min, "",
                  row.clairvoyant->mean_infeasible);
    out << line;
  }
  bool any = false;
  for (const auto& row : r.rows) any = any || row.table1.has_value();
  if (any) {
    out << "\nTable I (run 0 of each n; J in minutes)\n";
    std::snprintf(line, sizeof line, "%5s %10s %10s %10s %10s %12s %12s\n", "n", "J0_best",
                  "J0_mean", "JN_best", "JN_mean", "feasible_0", "feasible_N");
    out << line;
    for (const auto& row : r.rows) {
      if (!row.table1) continue;
      const TableOneRow& t = *row.table1;
      std::snprintf(line, sizeof line, "%5d %10.2f %10.2f %10.2f %10.2f %12d %12d\n", row.fires,
                    t.J0_best_min, t.J0_mean_min, t.JN_best_min, t.JN_mean_min, t.initial_feasible,
                    t.final_feasible);
      out << line;
    }
  }
  return out.str();
}

// Runs spread over threads and processes (docs/limits.md#studies-that-cannot-finish).
void check_montecarlo_work(const MonteCarloOptions& o) {
  StudyWork work;
  work.parallel = o.threads * study_processes();
  for (const int n : o.fires)
    work.cpu_s +=
        double(o.runs) * estimated_run_seconds(o.solver, n, o.generator.uavs, o.solve.time_limit_s);
  const std::string what =
      "montecarlo: " + std::to_string(static_cast<long long>(o.runs) * o.fires.size()) + " runs";
  const auto warning = check_study_work(work, what, "--runs");
  if (warning && is_output_process()) std::cerr << *warning << "\n";
}

}  // namespace

void add_montecarlo(CLI::App& app) {
  struct Args {
    MonteCarloOptions options;
    std::string json_out, csv_out;
    bool quiet = false;
    SolverOptionArgs solver_options;
    DynamicArgs dynamic;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("montecarlo", "The paper's Monte-Carlo study (Tables I and II)");
  cmd->add_option("--fires", args->options.fires, "Numbers of fires, comma-separated")
      ->delimiter(',')
      ->capture_default_str()
      ->check(finite_range(options::kFires));
  cmd->add_option("--uavs", args->options.generator.uavs, "UAVs")
      ->capture_default_str()
      ->check(finite_range(options::kUavs));
  cmd->add_option("--runs", args->options.runs, "Runs per number of fires")
      ->capture_default_str()
      ->check(finite_range(options::kRuns));
  cmd->add_option("--solver", args->options.solver, "Solver")->capture_default_str();
  cmd->add_option("--seed", args->options.seed, "Seed of the whole study")
      ->capture_default_str()
      ->check(seed_value());
  cmd->add_option("--threads", args->options.threads,
                  "Threads (runs are spread over them; same result for any)")
      ->capture_default_str()
      ->check(finite_range(options::kThreads));
  cmd->add_option("--spread-rate", args->options.generator.spread_rate, "Spread rate, m/s")
      ->capture_default_str()
      ->check(finite_range(options::kSpreadRate));
  cmd->add_option("--time-limit", args->options.solve.time_limit_s, "Per-run wall-clock limit, s")
      ->check(finite_range(options::kTimeLimit));
  add_evaluation_limit_option(*cmd, args->options.solve.evaluation_limit);
  add_area_options(*cmd, args->options.generator.width, args->options.generator.height);
  cmd->add_option("--json", args->json_out, "Write the rows and every run (with seeds) as JSON");
  cmd->add_option("--csv", args->csv_out, "Write every run as CSV");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress bar");
  add_evaluation_options(*cmd, args->options.solve.evaluation);
  add_solver_options(*cmd, args->solver_options, false);
  add_dynamic_options(*cmd, args->dynamic);
  add_online_option(*cmd, args->options.online);
  cmd->callback([args] {
    io::check_output_paths({args->json_out, args->csv_out}, {args->solver_options.file});
    GeneratorOptions g = args->options.generator;
    for (const int n : args->options.fires) {  // the dynamic options' limits hold for every n
      g.fires = n;
      args->options.dynamic = args->dynamic.chosen(g);
    }
    args->options.solver_options =
        solver_option_map(args->solver_options, {args->options.solver})[args->options.solver];
    check_montecarlo_work(args->options);
    args->options.solve.interrupt = catch_interrupts();
    auto bar = std::make_shared<ProgressBar>();
    if (!args->quiet) args->options.progress = [bar](int done, int total) { (*bar)(done, total); };
    // `args` owns the checkpoint that holds this queue: a raw pointer here, for a shared_ptr would
    // make a cycle that is never freed (LeakSanitizer reports it).
    const auto queue = [study = args.get()](StudyOutput& out, const MonteCarloResult& r) {
      if (!study->json_out.empty())
        out.write(study->json_out,
                  io::montecarlo_to_json(r, study->options.solver, study->options.seed).dump(2) +
                      "\n");
      if (!study->csv_out.empty()) out.write(study->csv_out, io::montecarlo_to_csv(r));
    };
    args->options.checkpoint = checkpoints<MonteCarloResult>(queue);
    const MonteCarloResult r = run_montecarlo(args->options);
    if (!is_output_process()) return;
    StudyOutput out(r.failure);
    queue(out, r);
    out.finish(r.runs.size());
    report_stream({args->json_out, args->csv_out}) << table(r);
  });
}

}  // namespace garst::cli
