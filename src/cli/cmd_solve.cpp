#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "garst/io/geojson.hpp"
#include "garst/io/scenario_io.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/plot/views.hpp"
#include "garst/solvers/solver.hpp"
#include "garst/util/error.hpp"
#include "options.hpp"
#include "solver_options.hpp"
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
    std::string scenario, output, svg, geojson, initial, solver = "memetic";
    std::uint64_t seed = 1;
    SolveOptions options;
    bool quiet = false;
    std::optional<double> comm_radius;  // shorthand for --option comm_radius=R
    SolverOptionArgs solver_options;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "solve", "Plan routes and schedules; print a summary and write the solution JSON");
  cmd->add_option("SCENARIO", args->scenario, "Scenario JSON or GeoJSON (.geojson)")->required();
  std::string names;
  for (const auto& n : solver_names()) names += (names.empty() ? "" : ", ") + n;
  cmd->add_option("--solver", args->solver, "Solver: " + names)->capture_default_str();
  cmd->add_option("--seed", args->seed, "Random seed")->capture_default_str()->check(seed_value());
  cmd->add_option("--time-limit", args->options.time_limit_s, "Wall-clock limit, s")
      ->check(finite_range(0.0, 1e9));
  add_evaluation_limit_option(*cmd, args->options.evaluation_limit);
  cmd->add_option("--initial", args->initial,
                  "Warm start: a solution file whose routes the solver starts from and never "
                  "returns worse than");
  cmd->add_option("--threads", args->options.threads, "Threads (the result does not depend on it)")
      ->capture_default_str()
      ->check(finite_range(1, 256));
  cmd->add_option("-o,--output", args->output,
                  "Solution file (default: <scenario stem>.solution.json)");
  cmd->add_option("--svg", args->svg, "Also draw the route map to this SVG file");
  cmd->add_option(
         "--comm-radius", args->comm_radius,
         "cbba: UAVs whose starts are at most this far apart (m) talk (= --option comm_radius=R)")
      ->check(finite_range(0.0, 1e9));
  add_solver_options(*cmd, args->solver_options, false);
  cmd->add_option("--geojson", args->geojson,
                  "Also write the plan as GeoJSON (needs a .geojson scenario)");
  cmd->add_flag("-q,--quiet", args->quiet, "Print no summary");
  add_evaluation_options(*cmd, args->options.evaluation);
  cmd->callback([args] {
    io::GeoContext geo;
    const Scenario scenario(io::read_any_scenario(args->scenario, &geo));
    if (!args->geojson.empty() && !geo.projection)
      throw InputError("--geojson needs a .geojson scenario (got " + args->scenario + ")");
    // Checked here against the scenario, so that a bad file is an InputError naming it.
    if (!args->initial.empty())
      args->options.initial_routes = io::read_routes_file(args->initial, scenario);
    OptionMap options = solver_option_map(args->solver_options, {args->solver})[args->solver];
    if (args->comm_radius) options["comm_radius"] = *args->comm_radius;
    const std::unique_ptr<Solver> solver = make_solver(args->solver, options);
    args->options.progress = [](const std::string& line) { std::cerr << line << "\n"; };
    Rng rng(args->seed);
    const auto t0 = std::chrono::steady_clock::now();
    const SolveResult result = solver->solve(scenario, rng, args->options);
    const double runtime =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const Evaluation evaluation = evaluate(scenario, result.routes, args->options.evaluation);

    const std::string output = args->output.empty() ? default_output(args->scenario) : args->output;
    const nlohmann::json doc =
        io::solution_to_json({solver->name(), args->seed, runtime, &scenario, &result.routes,
                              &result.history, &result.report, &evaluation});
    io::write_file_atomic(output, doc.dump(2) + "\n");
    if (!args->svg.empty())
      io::write_file_atomic(args->svg, plot::route_map_svg(scenario, evaluation,
                                                           {args->options.evaluation.policy,
                                                            args->options.evaluation.kappa}));
    if (!args->geojson.empty()) {
      io::write_plan_geojson(args->geojson, scenario, geo, evaluation,
                             {solver->name(), args->seed});
      std::cerr << "plan written to " << args->geojson << "\n";
    }
    if (!args->quiet) print_summary(std::cout, scenario, evaluation, solver->name(), runtime);
    std::cerr << "solution written to " << output << "\n";
  });
}

}  // namespace garst::cli
