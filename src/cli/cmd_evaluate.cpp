#include <iostream>
#include <memory>

#include "commands.hpp"
#include "garst/io/geojson.hpp"
#include "garst/io/scenario_io.hpp"
#include "garst/io/solution_io.hpp"
#include "options.hpp"

namespace garst::cli {

void add_evaluate(CLI::App& app) {
  struct Args {
    std::string scenario, solution;
    EvaluationOptions evaluation;
    bool with_schedule = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("evaluate", "Print the metrics of a solution's routes as JSON");
  cmd->add_option("SCENARIO", args->scenario, "Scenario JSON or GeoJSON (.geojson)")->required();
  cmd->add_option("SOLUTION", args->solution, "Solution JSON (only \"routes\" is read)")
      ->required();
  add_evaluation_options(*cmd, args->evaluation);
  cmd->add_flag("--schedule", args->with_schedule, "Also print the schedule");
  cmd->callback([args] {
    io::check_output_paths({}, {args->scenario, args->solution});  // stdin once at most
    const Scenario scenario(io::read_any_scenario(args->scenario));
    const Routes routes = io::read_routes_file(args->solution, scenario);
    const Evaluation e = evaluate(scenario, routes, args->evaluation);
    nlohmann::json out = io::metrics_to_json(e.metrics);
    if (args->with_schedule)
      out = {{"metrics", out}, {"schedule", io::schedule_to_json(scenario, e.schedule)}};
    std::cout << out.dump(2) << "\n";
  });
}

}  // namespace garst::cli
