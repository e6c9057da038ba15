#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "commands.hpp"
#include "garst/io/geojson.hpp"
#include "garst/io/output.hpp"
#include "garst/io/scenario_io.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/plot/views.hpp"
#include "garst/solvers/bound.hpp"
#include "garst/solvers/budget.hpp"
#include "garst/solvers/solver.hpp"
#include "garst/util/error.hpp"
#include "garst/util/stopwatch.hpp"
#include "interrupt.hpp"
#include "map_outputs.hpp"
#include "options.hpp"
#include "solver_options.hpp"
#include "summary.hpp"

namespace garst::cli {

namespace {

// --comm-radius is cbba's option comm_radius: the range is that option's, from cbba's table.
CLI::Validator cbba_comm_radius_range() {
  for (const SolverInfo& solver : solver_catalogue())
    for (const OptionInfo& option : solver.options)
      if (solver.name == "cbba" && option.name == "comm_radius")
        return finite_range(option.min, option.max);
  throw std::logic_error("cbba has no option comm_radius");
}

// Without -o the solution goes into the working directory as <scenario stem>.solution.json
// (stdin.solution.json for a scenario read from stdin).
std::string default_output(const std::string& scenario_path) {
  if (io::is_stdio(scenario_path)) return "stdin.solution.json";
  return std::filesystem::path(scenario_path).stem().string() + ".solution.json";
}

std::string where(const std::string& path) {
  return io::is_stdio(path) ? std::string("stdout") : path;
}

// Without --time-limit (and without --no-time-limit) the solver gets the default budget, when it
// takes one (docs/solvers.md#default-budget). True when it was set.
bool set_default_time_limit(SolveOptions& options, bool no_time_limit, const Solver& solver,
                            const Scenario& scenario) {
  if (no_time_limit || std::isfinite(options.time_limit_s)) return false;
  const std::optional<double> budget = default_budget_s(solver, scenario, options);
  if (budget) options.time_limit_s = *budget;
  return budget.has_value();
}

}  // namespace

void add_solve(CLI::App& app) {
  struct Args {
    std::string scenario, output, svg, initial, solver = "memetic";
    MapArgs map;
    std::uint64_t seed = 1;
    SolveOptions options;
    bool quiet = false, no_time_limit = false;
    std::optional<double> comm_radius;  // shorthand for --option comm_radius=R
    SolverOptionArgs solver_options;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "solve", "Plan routes and schedules; print a summary and write the solution JSON");
  cmd->add_option("SCENARIO", args->scenario, "Scenario JSON or GeoJSON (.geojson; - : stdin)")
      ->required();
  std::string names;
  for (const auto& n : solver_names()) names += (names.empty() ? "" : ", ") + n;
  cmd->add_option("--solver", args->solver, "Solver: " + names)->capture_default_str();
  cmd->add_option("--seed", args->seed, "Random seed")->capture_default_str()->check(seed_value());
  auto* time_limit =
      cmd->add_option("--time-limit", args->options.time_limit_s,
                      "Wall-clock limit, s, reading included (default: 60 s, n/20 s past 1200 "
                      "fires; none with --evaluation-limit or for exact)")
          ->check(finite_range(options::kTimeLimit));
  cmd->add_flag("--no-time-limit", args->no_time_limit,
                "No default time limit: run until the solver stops on its own")
      ->excludes(time_limit);
  add_evaluation_limit_option(*cmd, args->options.evaluation_limit);
  cmd->add_option("--initial", args->initial,
                  "Warm start: a solution file whose routes the solver starts from and never "
                  "returns worse than");
  cmd->add_option("--threads", args->options.threads, "Threads (the result does not depend on it)")
      ->capture_default_str()
      ->check(finite_range(options::kThreads));
  cmd->add_option("-o,--output", args->output,
                  "Solution file (default: <scenario stem>.solution.json; - : stdout)");
  cmd->add_option("--svg", args->svg, "Also draw the route map to this SVG file");
  cmd->add_option(
         "--comm-radius", args->comm_radius,
         "cbba: UAVs whose starts are at most this far apart (m) talk (= --option comm_radius=R)")
      ->check(cbba_comm_radius_range());
  add_solver_options(*cmd, args->solver_options, false);
  add_map_options(*cmd, args->map, "the plan");
  cmd->add_flag("-q,--quiet", args->quiet, "Print no summary and no progress lines");
  add_evaluation_options(*cmd, args->options.evaluation);
  cmd->callback([args] {
    // --time-limit bounds the command from here, reading and precomputing included: the solver
    // gets what remains (docs/cli.md#time-limit).
    const Stopwatch command_clock;
    const std::string output = args->output.empty() ? default_output(args->scenario) : args->output;
    // Every output is checked before any work (docs/cli.md#atomic-output).
    std::vector<std::string> outputs{output, args->svg};
    for (const std::string& path : map_output_paths(args->map)) outputs.push_back(path);
    io::check_output_paths(outputs, {args->scenario, args->initial, args->solver_options.file});
    io::GeoContext geo;
    const Scenario scenario(io::read_any_scenario(args->scenario, &geo));
    check_map_outputs(args->map, geo, scenario);
    // Checked here against the scenario, so that a bad file is an InputError naming it.
    if (!args->initial.empty())
      args->options.initial_routes = io::read_routes_file(args->initial, scenario);
    OptionMap options = solver_option_map(args->solver_options, {args->solver})[args->solver];
    if (args->comm_radius) options["comm_radius"] = *args->comm_radius;
    const std::unique_ptr<Solver> solver = make_solver(args->solver, options);
    const bool default_limit =
        set_default_time_limit(args->options, args->no_time_limit, *solver, scenario);
    // Computed before the solve so that its progress lines give the gap the summary will.
    const PlanBound bound = plan_lower_bound(scenario);
    args->options.bound = &bound;
    if (!args->quiet)
      args->options.progress = [](const std::string& line) { std::cerr << line << "\n"; };
    args->options.interrupt = catch_interrupts();
    Rng rng(args->seed);
    const double setup_s = command_clock.elapsed_s(), time_limit_s = args->options.time_limit_s;
    // The route bound's share of the limit is kept back for the certificate (docs/bound.md#budget).
    args->options.time_limit_s = solver_time_limit_s(time_limit_s, setup_s);
    const auto t0 = std::chrono::steady_clock::now();
    const SolveResult result = solver->solve(scenario, rng, args->options);
    const double runtime =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const Evaluation evaluation = evaluate(scenario, result.routes, args->options.evaluation);
    // The certificate of docs/bound.md: valid under either policy (a late task only delays).
    RouteBoundLimits route_limits;
    route_limits.time_limit_s =
        route_bound_time_s(scenario, time_limit_s, command_clock.elapsed_s(), runtime);
    route_limits.interrupt = args->options.interrupt;
    const PlanCertificate certificate = certify_plan(
        scenario, bound, result.routes, evaluation.objective(), evaluation.crews, route_limits);

    io::SolveTiming timing{setup_s, std::nullopt, default_limit};
    if (std::isfinite(time_limit_s)) timing.time_limit_s = time_limit_s;
    const nlohmann::json doc =
        io::solution_to_json({solver->name(), args->seed, runtime, &scenario, &result.routes,
                              &result.history, &result.report, &evaluation, &certificate, &timing});
    std::vector<io::OutputFile> files{{output, doc.dump(2) + "\n"}};
    if (!args->svg.empty())
      files.push_back({args->svg, plot::route_map_svg(scenario, evaluation,
                                                      {args->options.evaluation.policy,
                                                       args->options.evaluation.kappa})});
    if (args->map.any())
      add_map_files(files, args->map,
                    {scenario,
                     geo,
                     evaluation,
                     scenario,
                     io::plan_timelines(scenario, evaluation),
                     {solver->name(), args->seed}});
    write_outputs_with_map(files, args->map);  // all or none
    report_map_outputs(args->map);
    if (!args->quiet)
      print_summary(report_stream({output, args->svg, args->map.geojson, args->map.kml}), scenario,
                    evaluation, solver->name(), runtime, &certificate);
    if (default_limit && result.report.stopped_by_time_limit)
      std::cerr << "stopped by the default time limit of " << time_limit_s << " s for "
                << scenario.num_fires()
                << " fires (docs/solvers.md#default-budget); --time-limit S or --no-time-limit "
                   "to change it\n";
    if (result.report.interrupted) {
      std::cerr << "interrupted: the best plan so far is written to " << where(output) << "\n";
      throw Interrupted{};
    }
    std::cerr << "solution written to " << where(output) << "\n";
  });
}

}  // namespace garst::cli
