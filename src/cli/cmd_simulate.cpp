// `garst simulate` and `garst replan`: missions that change while they run (docs/dynamic.md).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "dynamic_options.hpp"
#include "garst/io/geojson.hpp"
#include "garst/io/mission_io.hpp"
#include "garst/io/scenario_io.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/io/timeline.hpp"
#include "garst/solvers/solver.hpp"
#include "garst/util/error.hpp"
#include "map_outputs.hpp"
#include "options.hpp"
#include "solver_options.hpp"
#include "summary.hpp"

namespace garst::cli {

namespace {

// The options simulate and replan share: the solver, its options and each plan's budget.
struct PlanArgs {
  std::string solver = "memetic", output;
  std::uint64_t seed = 1;
  mission::SimulateOptions options;
  SolverOptionArgs solver_options;
  MapArgs map;
  bool quiet = false;
};

// The map of a state's mission: `file` is the .geojson scenario it was read from, whose
// projection puts the plan back in longitude and latitude. Its UAVs and fires must be the
// state's, ids and positions (InputError naming the file and the first that differs).
io::GeoContext state_map(const std::string& file, const ScenarioSpec& state) {
  io::GeoContext geo;
  const ScenarioSpec map = io::read_geojson_scenario(file, &geo);
  auto differs = [&file](const std::string& what) {
    return InputError(file + ": " + what +
                      " is not the state's: not the mission of the state file");
  };
  if (map.uavs.size() != state.uavs.size()) throw differs("the number of UAVs");
  if (map.fires.size() != state.fires.size()) throw differs("the number of fires");
  constexpr double kSame = 1e-3;  // m: both are the same projection of the same positions
  for (std::size_t i = 0; i < map.uavs.size(); ++i)
    if (map.uavs[i].id != state.uavs[i].id || std::abs(map.uavs[i].x - state.uavs[i].x) > kSame ||
        std::abs(map.uavs[i].y - state.uavs[i].y) > kSame)
      throw differs("UAV " + std::to_string(i) + " (" + map.uavs[i].id + ")");
  for (std::size_t j = 0; j < map.fires.size(); ++j)
    if (map.fires[j].id != state.fires[j].id ||
        std::abs(map.fires[j].x - state.fires[j].x) > kSame ||
        std::abs(map.fires[j].y - state.fires[j].y) > kSame)
      throw differs("fire " + std::to_string(j) + " (" + map.fires[j].id + ")");
  return geo;
}

void add_plan_options(CLI::App& cmd, PlanArgs& a) {
  std::string names;
  for (const auto& n : solver_names()) names += (names.empty() ? "" : ", ") + n;
  cmd.add_option("--solver", a.solver, "Solver of every plan: " + names)->capture_default_str();
  cmd.add_option("--seed", a.seed, "Random seed")->capture_default_str()->check(seed_value());
  cmd.add_option("--replan-time-limit", a.options.plan.time_limit_s,
                 "Wall-clock budget of each plan, s (default: the solver's own stopping rule)")
      ->check(finite_range(options::kTimeLimit));
  cmd.add_option("--replan-evaluations", a.options.plan.evaluation_limit,
                 "Budget of each plan in plan evaluations: the same mission on every machine")
      ->check(finite_range(options::kReplanEvaluations));
  cmd.add_option("--threads", a.options.plan.threads, "Threads (the result does not depend on it)")
      ->capture_default_str()
      ->check(finite_range(options::kThreads));
  cmd.add_option("--kappa", a.options.plan.evaluation.kappa, "Penalty per infeasible task in J, s")
      ->capture_default_str()
      ->check(finite_range(options::kKappa));
  add_solver_options(cmd, a.solver_options, false);
  cmd.add_flag("-q,--quiet", a.quiet, "No progress lines and no summary");
}

void finish_plan_options(PlanArgs& a) {
  a.options.solver = a.solver;
  a.options.solver_options = solver_option_map(a.solver_options, {a.solver})[a.solver];
  make_solver(a.solver, a.options.solver_options);  // refuses a bad name or option now
  if (!a.quiet) a.options.progress = [](const std::string& line) { std::cerr << line << "\n"; };
}

}  // namespace

void add_simulate(CLI::App& app) {
  struct Args : PlanArgs {
    std::string scenario, state_output;
    bool no_clairvoyant = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "simulate", "Run a mission through time, re-planning as fires appear and UAVs are lost");
  cmd->add_option("SCENARIO", args->scenario, "Scenario JSON or GeoJSON (.geojson)")->required();
  cmd->add_option("-o,--output", args->output, "Mission file (executed tasks, flights, re-plans)")
      ->required();
  cmd->add_option("--replan", args->options.replan,
                  "At an event: reoptimise (default), insert (cheapest insertion only) or none")
      ->transform(one_of(mission::kReplanPolicies));
  cmd->add_flag("--no-clairvoyant", args->no_clairvoyant,
                "Do not solve the mission knowing every event in advance");
  auto* state_at = cmd->add_option("--state-at", args->options.snapshot_at_s,
                                   "Also write the mission state at this time, s (--state)")
                       ->check(finite_range(options::kStateAt));
  cmd->add_option("--state", args->state_output,
                  "State file to write (for garst replan; needs --state-at)")
      ->needs(state_at);
  state_at->needs(cmd->get_option("--state"));
  add_plan_options(*cmd, *args);
  add_map_options(*cmd, args->map, "the executed mission");
  cmd->callback([args] {
    std::vector<std::string> outputs{args->output, args->state_output};
    for (const std::string& path : map_output_paths(args->map)) outputs.push_back(path);
    io::check_output_paths(outputs, {args->scenario, args->solver_options.file});
    io::GeoContext geo;
    const Scenario scenario(io::read_any_scenario(args->scenario, &geo));
    check_map_outputs(args->map, geo, scenario);
    finish_plan_options(*args);
    args->options.clairvoyant = !args->no_clairvoyant;
    Rng rng(args->seed);
    const mission::MissionResult result = mission::simulate(scenario, rng, args->options);
    const nlohmann::json doc = io::mission_to_json(
        {args->solver, mission::policy_name(args->options.replan), args->seed, &scenario, &result});
    std::vector<io::OutputFile> files{{args->output, doc.dump(2) + "\n"}};
    if (const auto state = io::snapshot_state(scenario, result))
      files.push_back(
          {args->state_output, io::state_to_json(state->scenario, state->state).dump(2) + "\n"});
    if (args->map.any())  // what the UAVs did, not the last plan (docs/qgc.md)
      add_map_files(files, args->map,
                    {scenario,
                     geo,
                     io::executed_evaluation(scenario, result),
                     scenario,
                     io::mission_timelines(scenario, result),
                     {args->solver, args->seed}});
    write_outputs_with_map(files, args->map);  // all or none
    report_map_outputs(args->map);
    const Metrics& m = result.metrics;
    std::ostream& report = report_stream({args->output, args->state_output});
    if (!args->quiet)
      report << "executed: " << (m.success ? "success" : "not every fire put out") << ", "
             << m.infeasible << " fire(s) never put out, total quench " << m.total_quench_time_s
             << " s, " << result.replans.size() << " plan(s)\n";
    if (result.clairvoyant && !args->quiet)
      report << "clairvoyant: " << result.clairvoyant->infeasible
             << " fire(s) never put out, total quench " << result.clairvoyant->total_quench_time_s
             << " s\n";
    std::cerr << "mission written to " << (io::is_stdio(args->output) ? "stdout" : args->output)
              << "\n";
  });
}

void add_replan(CLI::App& app) {
  struct Args : PlanArgs {
    std::string state, map_scenario;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("replan", "Plan from a mission state given in a file");
  cmd->add_option("STATE", args->state, "Mission state JSON (docs/dynamic.md#state-files)")
      ->required();
  cmd->add_option("-o,--output", args->output, "Plan file")->required();
  add_plan_options(*cmd, *args);
  add_map_options(*cmd, args->map, "the plan");
  cmd->add_option("--map-scenario", args->map_scenario,
                  "The .geojson scenario the state's mission was read from: its projection puts "
                  "--geojson, --kml and --qgc-plan on the map");
  cmd->callback([args] {
    std::vector<std::string> outputs{args->output};
    for (const std::string& path : map_output_paths(args->map)) outputs.push_back(path);
    io::check_output_paths(outputs, {args->state, args->solver_options.file, args->map_scenario});
    const io::StateFile file = io::read_state_file(args->state);
    const io::GeoContext geo = args->map_scenario.empty()
                                   ? io::GeoContext{}
                                   : state_map(args->map_scenario, file.scenario);
    const Scenario mission(file.scenario);
    if (args->map.any() && args->map_scenario.empty())
      throw InputError(
          "--geojson, --kml and --qgc-plan of replan need --map-scenario FILE.geojson: a state "
          "file has no longitude/latitude to draw the plan with");
    check_map_outputs(args->map, geo, mission);
    finish_plan_options(*args);
    Rng rng(args->seed);
    const mission::ReplanResult plan =
        mission::replan(file.scenario, file.state, rng, args->options);
    std::vector<io::OutputFile> files{
        {args->output,
         io::replan_to_json(file.scenario, plan, args->solver, args->seed).dump(2) + "\n"}};
    // The map of the plan's problem: each UAV from where it is now.
    if (args->map.any())
      add_map_files(files, args->map,
                    {plan.problem.scenario,
                     geo,
                     plan.evaluation,
                     mission,
                     io::replan_timelines(mission, plan),
                     {args->solver, args->seed}});
    write_outputs_with_map(files, args->map);  // all or none
    report_map_outputs(args->map);
    std::cerr << "plan written to " << args->output << "\n";
  });
}

}  // namespace garst::cli
