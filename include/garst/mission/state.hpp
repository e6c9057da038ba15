// A mission state (docs/dynamic.md#mission-state): everything a planner needs at time t.
// Re-planning from it is an ordinary static problem: make_replan_problem() turns the state into a
// Scenario whose UAVs start where and when they become free and whose fires are the burning ones at
// their current size, so the one evaluator and every solver plan from a state with no second copy
// of the schedule rules.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "garst/model/scenario.hpp"
#include "garst/schedule/evaluator.hpp"

namespace garst::mission {

enum class UavActivity { idle, flying, quenching, refilling, lost };
enum class FireStatus { unknown, burning, quenching, out, escaped };

const char* activity_name(UavActivity a);
const char* status_name(FireStatus s);

struct UavState {
  UavActivity activity = UavActivity::idle;
  double x = 0, y = 0;  // where it is at the state's time (quenching: at its fire)
  int fire = -1;        // flying to / quenching this fire (mission index); -1 otherwise
  double until_s = 0;   // quenching, refilling: when it ends (the UAV is busy until then)
  // With water and batteries (docs/dynamic.md#tank-and-battery-levels): the seconds of spraying
  // left in its tank and of flight left on its battery now; absent, a full tank, and on the
  // ground with a fresh battery.
  std::optional<double> tank_s{}, battery_s{};
  // Flying to / refilling at this refill point (Scenario::point index; then `fire` is −1);
  // −1 otherwise. A refilling UAV is at the point until `until_s`.
  int point{-1};
};

struct FireState {
  FireStatus status = FireStatus::unknown;
  double area_m2 = 0;  // burning (and quenching, in a mission with crews): its area now
};

// Indices are those of the mission's scenario (ScenarioSpec::uavs / fires).
struct MissionState {
  double t_s = 0;
  std::vector<UavState> uavs;
  std::vector<FireState> fires;
  // A mission that plans crews (docs/dynamic.md#crews): a quench under way is shared and
  // re-planned with the rest instead of committed. Several UAVs may quench one fire, a
  // quenching fire keeps its area, and the re-plan problem holds the fire (at that area) and
  // its crew (UAVs at the fire, free now), so a re-plan can send more UAVs or call one away.
  bool crews = false;
};

// The static problem of re-planning from a state, and how its indices map to the mission's.
// Its UAVs are the ones not lost: each leaves where it is at the state's time (a quenching one:
// from its fire when the quench ends; a flying one: from the point it has reached, so a flight
// may be diverted). Its fires are the burning ones, each reported at the state's time with its
// current area. Fires being quenched are not in it: a re-plan never interrupts a quench; in a
// mission with crews (MissionState::crews) they are, and their crews are UAVs at the fire.
struct ReplanProblem {
  Scenario scenario;
  std::vector<int> mission_uav;   // problem UAV k is mission UAV mission_uav[k]
  std::vector<int> mission_fire;  // problem fire k is mission fire mission_fire[k]

  Routes to_mission(const Routes& problem_routes, int mission_uavs) const;
  // The part of `mission_routes` (mission indices) that is in this problem, in order.
  Routes from_mission(const Routes& mission_routes) const;
};

// `mission` gives the UAVs' speeds, rates and ids and the fires' positions, spread rates and ids;
// `state` says where everything is. A loss the mission's UAV specs announce (lost_s later than
// the state's time) is kept: the planner knows it.
// `world`, when given, is `mission` as a Scenario: the problem copies its fires' distances from
// it instead of computing them again (the same values; the cost of re-planning many times).
ReplanProblem make_replan_problem(const ScenarioSpec& mission, const MissionState& state,
                                  const Scenario* world = nullptr);

// Why `state` does not fit `mission` (wrong list sizes, a UAV quenching a fire that is not being
// quenched, a quench that ends before the state's time, ...), as "uavs[2].fire ..." text;
// nullopt when it fits.
std::optional<std::string> state_problem(const ScenarioSpec& mission, const MissionState& state);

// The largest critical area any UAV still in the mission has for `fire`: past it the fire has
// escaped (no UAV can put it out alone). In a mission with crews, the whole fleet still flying
// together: its summed quench rate's critical area.
double largest_critical_area(const Scenario& mission, const MissionState& state, int fire);

}  // namespace garst::mission
