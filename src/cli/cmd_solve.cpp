#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "garst/io/scenario_io.hpp"
#include "garst/io/solution_io.hpp"
#include "options.hpp"
#include "summary.hpp"

namespace garst::cli {

namespace {

// Without -o the solution goes next to the working directory as <scenario stem>.solution.json.
std::string default_output(const std::string& scenario_path) {
  return std::filesystem::path(scenario_path).stem().string() + ".solution.json";
}

}  // namespace

void add_solve(CLI::App& app) {
  struct Args {
    std::string scenario, output, solver = "memetic";
    std::uint64_t seed = 1;
    SolveOptions options;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("solve", "Plan routes and schedules; print a summary and write the solution JSON");
  cmd->add_option("SCENARIO", args->scenario, "Scenario JSON")->required();
  std::string names;
  for (const auto& n : solver_names()) names += (names.empty() ? "" : ", ") + n;
  cmd->add_option("--solver", args->solver, "Solver: " + names)->capture_default_str();
  cmd->add_option("--seed", args->seed, "Random seed")->capture_default_str();
  cmd->add_option("--time-limit", args->options.time_limit_s, "Wall-clock limit, s")->check(CLI::Range(0.0, 1e9));
  cmd->add_option("--threads", args->options.threads, "Threads (the result does not depend on it)")
      ->capture_default_str()->check(CLI::Range(1, 256));
  cmd->add_option("-o,--output", args->output, "Solution file (default: <scenario stem>.solution.json)");
  cmd->add_flag("-q,--quiet", args->quiet, "Print no summary");
  add_evaluation_options(*cmd, args->options.evaluation);
  cmd->callback([args] {
    const Scenario scenario(io::read_scenario_file(args->scenario));
    const auto solver = make_solver(args->solver);
    args->options.progress = [](const std::string& line) { std::cerr << line << "\n"; };
    Rng rng(args->seed);
    const auto t0 = std::chrono::steady_clock::now();
    const SolveResult result = solver->solve(scenario, rng, args->options);
    const double runtime = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const Evaluation evaluation = evaluate(scenario, result.routes, args->options.evaluation);

    const std::string output = args->output.empty() ? default_output(args->scenario) : args->output;
    const nlohmann::json doc =
        io::solution_to_json({solver->name(), args->seed, runtime, &result, &evaluation});
    io::write_file_atomic(output, doc.dump(2) + "\n");
    if (!args->quiet) print_summary(std::cout, scenario, evaluation, solver->name(), runtime);
    std::cerr << "solution written to " << output << "\n";
  });
}

}  // namespace garst::cli
