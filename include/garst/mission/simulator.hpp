// A mission run through time (docs/dynamic.md): the planner knows only the fires reported so far
// and none of the losses to come; at every event (a fire appears, a UAV is lost) it re-plans
// from the mission state, and the simulator executes the plan until the next event. Execution
// is the evaluator's schedule of the re-plan problem (mission/state.hpp), cut at the event: the
// schedule rule has one home even here.
#pragma once

#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "garst/mission/state.hpp"
#include "garst/schedule/evaluator.hpp"
#include "garst/solvers/options.hpp"
#include "garst/solvers/solver.hpp"
#include "garst/util/choices.hpp"
#include "garst/util/random.hpp"

namespace garst::mission {

// How the mission answers an event:
//  reoptimise: the solver re-plans from the state, warm-started from `insert`'s plan;
//  insert: the plan's remainder with each new (or orphaned) fire at its cheapest place;
//  none: the plan's remainder is never changed; a new fire waits until a UAV has finished its
//        route and is then handed out by greedy's rule.
enum class ReplanPolicy { reoptimise, insert, none };
inline constexpr Choices<ReplanPolicy, 3> kReplanPolicies{{{"reoptimise", ReplanPolicy::reoptimise},
                                                           {"insert", ReplanPolicy::insert},
                                                           {"none", ReplanPolicy::none}}};
inline std::string policy_name(ReplanPolicy p) { return std::string(name_of(kReplanPolicies, p)); }

struct SimulateOptions {
  std::string solver = "memetic";
  OptionMap solver_options;
  ReplanPolicy replan = ReplanPolicy::reoptimise;
  // The options of every plan, the first one too, as `garst solve` takes them: time_limit_s and
  // evaluation_limit are each plan's budget (0 evaluations = the solver's own), threads, κ of
  // the objective (evaluation.policy is always skip in a mission), and interrupt: when set and
  // raised (by another thread), every plan still to make stops as at its budget, so the mission
  // ends soon and the caller drops it (the Python module's Ctrl-C, docs/python.md#ctrl-c).
  // progress, initial_routes and bound are the simulator's to set for each plan.
  SolveOptions plan;
  bool clairvoyant = true;  // also solve the mission knowing every event in advance
  // Keep the state at this time (after the events at it, before their re-plan), with the plan
  // then in force: a state file for `garst replan`, or a re-plan to measure.
  std::optional<double> snapshot_at_s;
  std::function<void(const std::string&)> progress;  // the mission's lines: its events and plans
};

using Point = std::array<double, 2>;

// One quench that started. A UAV lost during it leaves it unfinished (completed = false, end_s
// the loss); so does one whose tank ran dry (tank_empty: it left the fire burning, at the area
// its spray left, docs/dynamic.md#tank-and-battery-levels).
struct ExecutedTask {
  int uav = 0, fire = 0;
  double start_s = 0, start_area_m2 = 0, quench_s = 0, end_s = 0;
  bool completed = true;
  bool tank_empty{false};
};

// One flight leg. A leg ends at its fire, or where the UAV turned away (diverted) or was lost.
// A flight to a refill point has `point` (Scenario::point) and fire −1.
struct Flight {
  int uav = 0, fire = 0;
  double depart_s = 0, arrive_s = 0;
  Point from{}, to{};
  bool diverted = false, lost = false;
  int point{-1};
};

struct Replan {
  double t_s = 0;
  std::string trigger;      // "start", "fire <id> appears", "uav <id> lost"
  int known_fires = 0;      // fires reported so far
  int planned_fires = 0;    // burning fires in the re-plan problem
  double cpu_s = 0;         // processor time of the re-plan, all threads
  bool budget_cut = false;  // the budget ended the search: the best plan so far was used
};

struct MissionResult {
  std::vector<ExecutedTask> tasks;
  std::vector<Flight> flights;
  std::vector<StopVisit> stops{};  // with supplies: the stops made (flights home included)
  std::vector<Replan> replans;
  std::vector<FireStatus> final_status;  // per mission fire: out or escaped (or burning)
  Metrics metrics;                       // of the executed mission (docs/dynamic.md#metrics)
  std::optional<Metrics> clairvoyant;
  std::optional<MissionState> snapshot;  // at SimulateOptions::snapshot_at_s
  Routes snapshot_plan;                  // mission indices: the plan's remainder then

  // Per UAV, the fires it put out, in order: with no event, the routes of `solve`'s plan. With
  // supplies, every fire it sprayed (dry or not) and every stop it made, in time order.
  Routes executed_routes(int uavs) const;
};

MissionResult simulate(const Scenario& mission, Rng& rng, const SimulateOptions& options);

// `garst serve` does not run a mission with tanks, batteries or refill points yet
// (docs/dynamic.md#what-is-not-modelled): its missions advance by the events posted to it, and a
// UAV running dry between two of them would need a re-plan no event asks for (simulate re-plans
// then, Simulation::replan_at_dry_ends). Such a scenario is refused (RefusedError) before any
// work, not run as if it had none.
void refuse_supplies(const ScenarioSpec& mission);

// The plan the solver makes from `state` (the command `garst replan`): the problem's routes, in
// mission indices. `warm` (mission indices) is its warm start; empty for a cold one.
struct ReplanResult {
  Routes routes;          // mission indices
  Evaluation evaluation;  // of the problem's plan (absolute times)
  ReplanProblem problem;
  bool budget_cut = false;
  std::int64_t evaluations = 0;  // the solver's report (0 for insert and none)
};
// The warm start of a re-plan: the previous plan's remainder (mission indices), with every
// burning fire it lacks (new, or left by a lost UAV) inserted at its cheapest place, or, for
// `none`, handed out by greedy's rule after the routes. In the problem's indices.
Routes warm_start(const ReplanProblem& problem, const Routes& previous, ReplanPolicy policy);

ReplanResult replan(const ScenarioSpec& mission, const MissionState& state, Rng& rng,
                    const SimulateOptions& options, const Routes& warm = {});

}  // namespace garst::mission
