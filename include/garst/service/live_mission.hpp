// One mission as the service runs it (docs/service.md#how-a-mission-runs): the scenario as
// reported so far, the execution of the plan in force (mission/execution.hpp, the simulator's),
// and the events that change them. An event is applied at its time t_s: the plan is carried out
// up to t_s, the event changes the state, and the fires it adds to the pool (new ones, those a
// lost UAV leaves) are inserted at their cheapest place, so the plan in force covers every fire
// that some place serves. The planner (server.hpp) re-optimises in the background and its plan
// replaces the one in force when it is ready.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "garst/io/projection.hpp"
#include "garst/mission/execution.hpp"
#include "garst/mission/simulator.hpp"

namespace garst::service {

// How a mission is planned: the solver, its options and each re-plan's budget. Given as query
// parameters of POST /missions (docs/service.md#missions).
struct MissionOptions {
  std::string solver = "memetic";
  double replan_time_limit_s = 2.0;
  std::int64_t replan_evaluations = 0;  // 0: the time limit alone
  std::uint64_t seed = 1;
  double kappa = EvaluationOptions{}.kappa;
  bool crews = false;  // the solver plans crews (its option crews=true, docs/dynamic.md#crews)
  // A mission made from a GeoJSON scenario keeps where its plane is on the map (its local
  // projection's centre, docs/geo.md): events may then give lon/lat, and its plans export to
  // flight stacks (GET /missions/ID/qgc). Set from the scenario, never by a query parameter.
  std::optional<std::array<double, 2>> map_centre;  // lon, lat

  mission::SimulateOptions simulate_options() const;
};
nlohmann::json options_to_json(const MissionOptions& o);
// `stored`: the options as the database keeps them (map_centre allowed), else a request's.
MissionOptions parse_options(const nlohmann::json& doc, const std::string& label,
                             bool stored = false);

// What the planner plans from: a copy, so that it plans while events go on being applied.
struct PlanningInput {
  ScenarioSpec scenario;
  mission::MissionState state;
  Routes plan;
  std::int64_t seq = 0;
};

class LiveMission {
 public:
  // A new mission at t = 0: the scenario's fires with appears_s = 0 are burning, the others are
  // reported later by their own events (a scenario's appears_s > 0 is refused: the events say
  // when a fire is reported).
  LiveMission(ScenarioSpec scenario, MissionOptions options);
  // A mission from a snapshot (snapshot()), as a restart finds it.
  LiveMission(const nlohmann::json& snapshot, MissionOptions options);

  // The mission after one more event (docs/service.md#events). InputError "event: <field> ..."
  // when the event is malformed or does not fit the mission.
  LiveMission applied(const nlohmann::json& event) const;

  const ScenarioSpec& scenario() const { return scenario_; }
  const mission::MissionState& state() const { return run_.state(); }
  const Routes& plan() const { return run_.plan(); }
  const MissionOptions& options() const { return options_; }
  std::int64_t seq() const { return seq_; }
  PlanningInput planning_input() const { return {scenario_, run_.state(), run_.plan(), seq_}; }

  // The plan in force as the evaluator schedules it from now: mission indices, the re-plan
  // problem and its evaluation.
  mission::ReplanResult plan_in_force() const;
  // The scenario with its distances (the fires' growth, the UAVs' rates).
  const Scenario& world() const { return *world_; }

  // Makes `routes` (mission indices; a re-plan from an earlier state) the plan in force from
  // now: the fires it lacks are inserted, those no longer burning dropped. Returns the plan as a
  // document (docs/service.md#plans), without version fields.
  nlohmann::json adopt(const Routes& routes, bool budget_cut);
  // The mission as JSON: its state file, the plan in force and the quenches under way.
  nlohmann::json snapshot() const;

 private:
  void rebuild_world();
  void apply_fires(const nlohmann::json& event, double t);
  int uav_index(const nlohmann::json& event) const;
  int fire_index(const nlohmann::json& event) const;
  void insert_into_plan(Route fires);
  mission::ReplanResult scheduled(mission::ReplanProblem problem,
                                  const Routes& problem_routes) const;

  ScenarioSpec scenario_;
  MissionOptions options_;
  std::shared_ptr<const Scenario> world_;  // scenario_ with its distances, for the physics
  mission::Execution run_;
  std::int64_t seq_ = 0;  // events applied
};

// The plan of `input` made by the mission's solver within its budget: mission indices.
// `event` with positions given as lon/lat (docs/service.md#events) turned into the scenario's
// plane by `projection` (a GeoJSON mission's); InputError when lon/lat come without one.
nlohmann::json event_in_plane(const nlohmann::json& event, const io::LocalProjection* projection);

// The first plan of a mission is greedy's (at once, so that POST /missions answers with a plan);
// every later one the solver's, warm-started from the plan in force. `interrupt`, when raised,
// stops the search as at its budget (the service is shutting down).
mission::ReplanResult plan_mission(const PlanningInput& input, const MissionOptions& options,
                                   std::int64_t version, const std::atomic<bool>* interrupt);

}  // namespace garst::service
