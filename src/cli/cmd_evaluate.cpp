#include <iostream>
#include <memory>

#include "commands.hpp"
#include "garst/io/geojson.hpp"
#include "garst/io/output.hpp"
#include "garst/io/scenario_io.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/util/error.hpp"
#include "options.hpp"

namespace garst::cli {

namespace {

// The plan evaluated; a plan whose crews wait on each other under the chosen policy is an error
// in the solution file (read_routes_file checks it under the default policy).
Evaluation evaluate_naming(const std::string& solution, const Scenario& scenario,
                           const Routes& routes, const EvaluationOptions& options) {
  try {
    return evaluate(scenario, routes, options);
  } catch (const InputError& e) {
    throw InputError(io::input_label(solution) + ": " + e.what());
  }
}

}  // namespace

void add_evaluate(CLI::App& app) {
  struct Args {
    std::string scenario, solution;
    EvaluationOptions evaluation;
    bool with_schedule = false, with_fires = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("evaluate", "Print the metrics of a solution's routes as JSON");
  cmd->add_option("SCENARIO", args->scenario, "Scenario JSON or GeoJSON (.geojson)")->required();
  cmd->add_option("SOLUTION", args->solution, "Solution JSON (only \"routes\" is read)")
      ->required();
  add_evaluation_options(*cmd, args->evaluation);
  cmd->add_flag("--schedule", args->with_schedule, "Also print the schedule");
  cmd->add_flag("--fires", args->with_fires,
                "Also print each fire's crew and out time, or why it is unserved");
  cmd->callback([args] {
    io::check_output_paths({}, {args->scenario, args->solution});  // stdin once at most
    const Scenario scenario(io::read_any_scenario(args->scenario));
    const Routes routes = io::read_routes_file(args->solution, scenario);
    const Evaluation e = evaluate_naming(args->solution, scenario, routes, args->evaluation);
    nlohmann::json out = io::metrics_to_json(e.metrics);
    if (args->with_schedule || args->with_fires) {
      out = {{"metrics", out}};
      if (args->with_schedule) out["schedule"] = io::schedule_to_json(scenario, e);
      if (args->with_schedule && scenario.has_supplies()) {
        out["stops"] = io::stops_to_json(scenario, e.stops);
        out["levels"] = io::levels_to_json(scenario, e.levels);
      }
      if (args->with_fires) out["fires"] = io::fires_to_json(scenario, e.fires);
    }
    std::cout << out.dump(2) << "\n";
  });
}

}  // namespace garst::cli
