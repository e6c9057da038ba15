#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <unistd.h>

#include "commands.hpp"
#include "dynamic_options.hpp"
#include "garst/io/scenario_io.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/io/study_io.hpp"
#include "garst/study/compare.hpp"
#include "garst/study/work_estimate.hpp"
#include "garst/util/error.hpp"
#include "interrupt.hpp"
#include "options.hpp"
#include "solver_options.hpp"
#include "study_output.hpp"
#include "summary.hpp"

namespace garst::cli {

namespace {

std::string table(const CompareResult& r) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "%-8s %9s %9s %11s %12s %9s %9s %12s %12s\n", "solver",
                "success", "mean_inf", "mean_Q_min", "mean_gap_%", "gap_over", "best_hit",
                "median_t_s", "median_cpu_s");
  out << line;
  for (const CompareRow& row : r.rows) {
    std::snprintf(line, sizeof line, "%-8s %4d/%-4d %9.3f %11.2f %12.3f %9d %9d %12.4f %12.4f\n",
                  row.solver.c_str(), row.successes, row.ran, row.mean_infeasible,
                  row.mean_quench_s / 60, row.mean_gap_pct, row.gap_defined, row.best_hits,
                  row.median_runtime_s, row.median_cpu_s);
    out << line;
    if (const auto& c = row.clairvoyant) {
      std::snprintf(line, sizeof line, "%-8s %4d/%-4d %9.3f %11.2f  (clairvoyant)\n", "",
                    c->successes, row.ran, c->mean_infeasible, c->mean_quench_s / 60);
      out << line;
    }
  }
  int proven = 0;
  for (bool p : r.best_proven) proven += p;
  out << "best known: proven optimal on " << proven << "/" << r.best_proven.size()
      << " instances\n";
  return out.str();
}

// Every *.json of `folder`, sorted by name, as the instances.
std::vector<NamedScenario> read_scenario_folder(const std::string& folder) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw InputError("--scenarios must be a folder (got " + folder + ")");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError("--scenarios folder has no .json files (got " + folder + ")");
  std::vector<NamedScenario> scenarios;
  for (const auto& f : files)
    scenarios.push_back({f.filename().string(), io::read_scenario_file(f.string())});
  return scenarios;
}

// run_comparison builds an instance when its first run starts and drops it after its last
// (docs/limits.md#studies-and-solvers-at-their-maxima): one instance at a time per process, so
// only one instance that cannot fit is refused, before any work, instead of failing on
// bad_alloc. A Scenario holds 8·(n² + n·m) bytes of distances; the limit is the machine's memory.
void refuse_instance_beyond_memory(const CompareOptions& o) {
  const double n = o.generator.fires, m = o.generator.uavs;
  const double bytes = 8 * (n * n + n * m);
  const double memory = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
  if (memory > 0 && bytes > memory)
    throw RefusedError("--fires: one instance of " + std::to_string(o.generator.fires) +
                       " fires would hold about " +
                       std::to_string(static_cast<long long>(bytes / (1u << 20))) +
                       " MiB, more than this machine's memory (" +
                       std::to_string(static_cast<long long>(memory / (1u << 20))) + " MiB)");
}

// Runs one at a time per process (run_comparison), so the study's wall time is its runs' sum
// over the processes (docs/limits.md#studies-that-cannot-finish).
void check_compare_work(const CompareOptions& o) {
  StudyWork work;
  work.parallel = study_processes();
  std::vector<std::pair<int, int>> sizes;  // fires and UAVs of each instance
  if (o.scenarios.empty()) sizes.assign(o.instances, {o.generator.fires, o.generator.uavs});
  for (const NamedScenario& given : o.scenarios)
    sizes.emplace_back(static_cast<int>(given.spec.fires.size()),
                       static_cast<int>(given.spec.uavs.size()));
  for (const auto& [fires, uavs] : sizes)
    for (const std::string& solver : o.solvers)
      work.cpu_s += estimated_run_seconds(solver, fires, uavs, o.solve.time_limit_s);
  const std::string what = "compare: " + std::to_string(sizes.size() * o.solvers.size()) + " runs";
  const auto warning = check_study_work(work, what, "--instances");
  if (warning && is_output_process()) std::cerr << *warning << "\n";
}

}  // namespace

void add_compare(CLI::App& app) {
  auto dynamic = std::make_shared<DynamicArgs>();
  struct Args {
    CompareOptions options;
    std::string solvers = "garst,greedy", scenarios_dir, json_out, csv_out;
    SolverOptionArgs solver_options;
  };
  auto args = std::make_shared<Args>();
  auto* cmd =
      app.add_subcommand("compare", "Run several solvers on the same instances and tabulate them");
  cmd->add_option("--fires", args->options.generator.fires, "Fires per generated instance")
      ->capture_default_str()
      ->check(finite_range(options::kFires));
  cmd->add_option("--uavs", args->options.generator.uavs, "UAVs per generated instance")
      ->capture_default_str()
      ->check(finite_range(options::kUavs));
  cmd->add_option("--instances", args->options.instances, "Generated instances")
      ->capture_default_str()
      ->check(finite_range(options::kInstances));
  cmd->add_option("--seed", args->options.seed, "Seed of the instances and of the solvers")
      ->capture_default_str()
      ->check(seed_value());
  cmd->add_option("--spread-rate", args->options.generator.spread_rate,
                  "Spread rate of generated instances, m/s")
      ->capture_default_str()
      ->check(finite_range(options::kSpreadRate));
  add_area_options(*cmd, args->options.generator.width, args->options.generator.height);
  cmd->add_option("--solvers", args->solvers, "Comma-separated solver names")
      ->capture_default_str();
  cmd->add_option("--scenarios", args->scenarios_dir,
                  "Read the instances from this folder's *.json instead");
  add_evaluation_limit_option(*cmd, args->options.solve.evaluation_limit);
  cmd->add_option("--time-limit", args->options.solve.time_limit_s, "Per-solve wall-clock limit, s")
      ->check(finite_range(options::kTimeLimit));
  cmd->add_option("--threads", args->options.solve.threads, "Threads per solve")
      ->capture_default_str()
      ->check(finite_range(options::kThreads));
  cmd->add_option("--json", args->json_out, "Write every run and the table as JSON");
  cmd->add_option("--csv", args->csv_out, "Write every run as CSV");
  add_evaluation_options(*cmd, args->options.solve.evaluation);
  add_solver_options(*cmd, args->solver_options, true);
  add_dynamic_options(*cmd, *dynamic);
  add_online_option(*cmd, args->options.online);
  cmd->callback([args, dynamic] {
    io::check_output_paths({args->json_out, args->csv_out}, {args->solver_options.file});
    args->options.dynamic = dynamic->chosen(args->options.generator);
    std::stringstream list(args->solvers);
    for (std::string name; std::getline(list, name, ',');)
      if (!name.empty()) args->options.solvers.push_back(name);
    // The library says "compare needs at least one solver"; here the user is told which flag.
    if (args->options.solvers.empty()) throw InputError("--solvers must name at least one solver");
    if (!args->scenarios_dir.empty())
      args->options.scenarios = read_scenario_folder(args->scenarios_dir);
    else
      refuse_instance_beyond_memory(args->options);
    args->options.solver_options = solver_option_map(args->solver_options, args->options.solvers);
    check_compare_work(args->options);
    args->options.solve.interrupt = catch_interrupts();
    args->options.progress = [](const std::string& line) { std::cerr << line << "\n"; };
    // `args` owns the checkpoint that holds this queue: a raw pointer here, for a shared_ptr would
    // make a cycle that is never freed (LeakSanitizer reports it).
    const auto queue = [study = args.get()](StudyOutput& out, const CompareResult& r) {
      if (!study->json_out.empty())
        out.write(study->json_out, io::compare_to_json(r).dump(2) + "\n");
      if (!study->csv_out.empty()) out.write(study->csv_out, io::compare_to_csv(r));
    };
    args->options.checkpoint = checkpoints<CompareResult>(queue);
    const CompareResult r = run_comparison(args->options);
    if (!is_output_process()) return;
    StudyOutput out(r.failure);
    queue(out, r);
    out.finish(r.runs.size());
    report_stream({args->json_out, args->csv_out}) << table(r);
  });
}

}  // namespace garst::cli
