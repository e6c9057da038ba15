#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/study/compare.hpp"
#include "options.hpp"
#include "solver_options.hpp"

namespace garst::cli {

namespace {

std::string table(const CompareResult& r) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "%-8s %9s %9s %11s %12s %9s %9s %12s %12s\n", "solver", "success",
                "mean_inf", "mean_Q_min", "mean_gap_%", "gap_over", "best_hit", "median_t_s", "median_cpu_s");
  out << line;
  for (const CompareRow& row : r.rows) {
    std::snprintf(line, sizeof line, "%-8s %4d/%-4d %9.3f %11.2f %12.3f %9d %9d %12.4f %12.4f\n",
                  row.solver.c_str(), row.successes, row.ran, row.mean_infeasible, row.mean_quench_s / 60,
                  row.mean_gap_pct, row.gap_defined, row.best_hits, row.median_runtime_s, row.median_cpu_s);
    out << line;
  }
  int proven = 0;
  for (bool p : r.best_proven) proven += p;
  out << "best known: proven optimal on " << proven << "/" << r.best_proven.size() << " instances\n";
  return out.str();
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json to_json(const CompareResult& r) {
  nlohmann::json doc;
  for (const CompareRow& row : r.rows)
    doc["rows"].push_back({{"solver", row.solver},
                           {"ran", row.ran},
                           {"successes", row.successes},
                           {"mean_infeasible", row.mean_infeasible},
                           {"mean_quench_s", row.mean_quench_s},
                           {"gap_defined", row.gap_defined},
                           {"mean_gap_pct", number_or_null(row.mean_gap_pct)},
                           {"best_hits", row.best_hits},
                           {"median_runtime_s", number_or_null(row.median_runtime_s)},
                           {"median_cpu_s", number_or_null(row.median_cpu_s)}});
  for (const CompareRun& run : r.runs) {
    nlohmann::json j = {{"instance", r.instance_names[run.instance]}, {"solver", run.solver}, {"seed", run.seed},
                        {"ran", run.ran}};
    if (run.ran) {
      j["metrics"] = io::metrics_to_json(run.metrics);
      j["runtime_s"] = run.runtime_s;
      j["cpu_s"] = run.cpu_s;
      j["routes"] = run.routes;
      j["info"] = io::report_to_json(run.report);
      j["proven_optimal"] = run.proven_optimal();
      j["gap_pct"] = number_or_null(gap_pct(run.objective(), r.best_known[run.instance]));
    } else {
      j["refusal"] = run.refusal;
    }
    doc["runs"].push_back(j);
  }
  return doc;
}

std::string to_csv(const CompareResult& r) {
  std::ostringstream out;
  out.precision(17);
  out << "instance,solver,seed,ran,success,infeasible,total_quench_time_s,completion_time_s,mean_fer,runtime_s,"
         "proven_optimal,gap_pct,cpu_s\n";
  for (const CompareRun& run : r.runs) {
    out << r.instance_names[run.instance] << "," << run.solver << "," << run.seed << "," << run.ran << ",";
    if (run.ran)
      out << run.metrics.success << "," << run.metrics.infeasible << "," << run.metrics.total_quench_time_s << ","
          << run.metrics.completion_time_s << "," << run.metrics.mean_fer << "," << run.runtime_s << ","
          << run.proven_optimal() << "," << gap_pct(run.objective(), r.best_known[run.instance]) << ","
          << run.cpu_s;
    else
      out << ",,,,,,,,";
    out << "\n";
  }
  return out.str();
}

}  // namespace

void add_compare(CLI::App& app) {
  struct Args {
    CompareOptions options;
    std::string solvers = "garst,greedy", json_out, csv_out;
    SolverOptionArgs solver_options;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("compare", "Run several solvers on the same instances and tabulate them");
  cmd->add_option("--fires", args->options.generator.fires, "Fires per generated instance")->capture_default_str()->check(CLI::Range(1, 10000));
  cmd->add_option("--uavs", args->options.generator.uavs, "UAVs per generated instance")->capture_default_str()->check(CLI::Range(1, 1000));
  cmd->add_option("--instances", args->options.instances, "Generated instances")->capture_default_str()->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", args->options.seed, "Seed of the instances and of the solvers")->capture_default_str();
  cmd->add_option("--spread-rate", args->options.generator.spread_rate, "Spread rate of generated instances, m/s")
      ->capture_default_str()->check(CLI::Range(1e-6, 1e3));
  cmd->add_option("--width", args->options.generator.width, "Area width, m")->capture_default_str()->check(CLI::Range(1.0, 1e7));
  cmd->add_option("--height", args->options.generator.height, "Area height, m")->capture_default_str()->check(CLI::Range(1.0, 1e7));
  cmd->add_option("--solvers", args->solvers, "Comma-separated solver names")->capture_default_str();
  cmd->add_option("--scenarios", args->options.scenarios_dir, "Read the instances from this folder's *.json instead");
  cmd->add_option("--time-limit", args->options.solve.time_limit_s, "Per-solve wall-clock limit, s")->check(CLI::Range(0.0, 1e9));
  cmd->add_option("--threads", args->options.solve.threads, "Threads per solve")->capture_default_str()->check(CLI::Range(1, 256));
  cmd->add_option("--json", args->json_out, "Write every run and the table as JSON");
  cmd->add_option("--csv", args->csv_out, "Write every run as CSV");
  add_evaluation_options(*cmd, args->options.solve.evaluation);
  add_solver_options(*cmd, args->solver_options, true);
  cmd->callback([args] {
    std::stringstream list(args->solvers);
    for (std::string name; std::getline(list, name, ',');)
      if (!name.empty()) args->options.solvers.push_back(name);
    args->options.solver_options = solver_option_map(args->solver_options, args->options.solvers);
    args->options.progress = [](const std::string& line) { std::cerr << line << "\n"; };
    const CompareResult r = run_comparison(args->options);
    if (!args->json_out.empty()) io::write_file_atomic(args->json_out, to_json(r).dump(2) + "\n");
    if (!args->csv_out.empty()) io::write_file_atomic(args->csv_out, to_csv(r));
    std::cout << table(r);
  });
}

}  // namespace garst::cli
