#include "garst/mission/state.hpp"

#include <algorithm>
#include <cmath>

namespace garst::mission {

const char* activity_name(UavActivity a) {
  switch (a) {
    case UavActivity::idle: return "idle";
    case UavActivity::flying: return "flying";
    case UavActivity::quenching: return "quenching";
    case UavActivity::refilling: return "refilling";
    case UavActivity::lost: return "lost";
  }
  return "?";
}

const char* status_name(FireStatus s) {
  switch (s) {
    case FireStatus::unknown: return "unknown";
    case FireStatus::burning: return "burning";
    case FireStatus::quenching: return "quenching";
    case FireStatus::out: return "out";
    case FireStatus::escaped: return "escaped";
  }
  return "?";
}

namespace {

// The base a UAV idle at (x, y) is on (within kAtBaseTolerance_m); −1 for none.
int base_at(const ScenarioSpec& mission, double x, double y) {
  for (std::size_t k = 0; k < mission.bases.size(); ++k)
    if (std::hypot(mission.bases[k].x - x, mission.bases[k].y - y) <= kAtBaseTolerance_m)
      return static_cast<int>(k);
  return -1;
}

// The UAV's levels when the re-plan's UAV starts (docs/dynamic.md#tank-and-battery-levels):
// the state's, less the quench a committed UAV sprays until it is free. A UAV idle at a base is
// on the ground there with a fresh battery (as a stop at a base swaps it); any other UAV given
// a battery level is in the air. A refilling UAV starts when its refill ends, with a full tank,
// on the ground at a base or in the air at a water point, its battery drained while it pumps.
void set_levels(UavSpec& spec, const ScenarioSpec& mission, const UavState& u, double t,
                bool crews) {
  spec.tank_left_s.reset();  // the state's levels are the UAV's now, the scenario's are not
  spec.battery_left_s.reset();
  spec.base.reset();  // it starts where it is now, at a base only if it is idle there
  const bool refilling = u.activity == UavActivity::refilling;
  const double busy =
      (u.activity == UavActivity::quenching && !crews) || refilling ? u.until_s - t : 0.0;
  if (u.tank_s && !refilling) spec.tank_left_s = std::max(0.0, *u.tank_s - busy);
  int base = -1;
  if (refilling && u.point < static_cast<int>(mission.bases.size()))
    base = u.point;
  else if (u.activity == UavActivity::idle && u.battery_s)
    base = base_at(mission, u.x, u.y);
  if (base >= 0) {
    spec.base = mission.bases[base].id;
    spec.x = mission.bases[base].x;
    spec.y = mission.bases[base].y;
  } else if (u.battery_s) {
    spec.battery_left_s = *u.battery_s - busy;
  }
}

// The UAV as the re-plan sees it: where it will next be free, and when.
UavSpec replan_uav(const ScenarioSpec& mission, const UavState& u, int index, double t,
                   bool crews) {
  UavSpec spec = mission.uavs[index];
  if (u.activity == UavActivity::quenching) {
    spec.x = mission.fires[u.fire].x;
    spec.y = mission.fires[u.fire].y;
    // Committed, it is free when its quench ends; in a crew, now, at the fire it sprays.
    spec.available_s = crews ? std::max(t, spec.available_s) : u.until_s;
  } else if (u.activity == UavActivity::refilling) {  // free at the point when the refill ends
    const RefillPointSpec& at = refill_point(mission, u.point);
    spec.x = at.x;
    spec.y = at.y;
    spec.available_s = std::max(u.until_s, spec.available_s);
  } else {
    spec.x = u.x;
    spec.y = u.y;
    spec.available_s = std::max(t, spec.available_s);  // not before it was released
  }
  if (spec.lost_s && !(*spec.lost_s > spec.available_s)) spec.lost_s = spec.available_s;
  set_levels(spec, mission, u, t, crews);
  return spec;
}

// The fire as the re-plan sees it: reported now, at its current size.
FireSpec replan_fire(const ScenarioSpec& mission, const FireState& f, int index, double t) {
  FireSpec spec = mission.fires[index];
  spec.initial_area = f.area_m2;
  spec.radius.reset();  // the size is the current area, not the reported radius
  spec.appears_s = t;
  return spec;
}

std::string at(const char* list, std::size_t k, const char* field) {
  return std::string(list) + "[" + std::to_string(k) + "]." + field;
}

// A level the scenario's UAV does not carry, or above its full level (the rule of the
// scenario's own levels at the start, garst::level_problem).
std::optional<std::string> state_level_problem(const UavSpec& spec, const UavState& u,
                                               std::size_t i) {
  if (const auto why = level_problem(u.tank_s, spec.tank_s, "tank_s"))
    return at("uavs", i, "tank_s") + " " + *why;
  if (const auto why = level_problem(u.battery_s, spec.endurance_s, "endurance_s"))
    return at("uavs", i, "battery_s") + " " + *why;
  return std::nullopt;
}

// A UAV flying to or refilling at a refill point: the point must be the mission's, and only
// those two activities have one; a refill ends after the state's time.
std::optional<std::string> point_problem(const ScenarioSpec& mission, const MissionState& state,
                                         const UavState& u, std::size_t i) {
  const bool takes_point =
      u.activity == UavActivity::refilling || u.activity == UavActivity::flying;
  if (u.point < 0) {
    if (u.activity == UavActivity::refilling) return at("uavs", i, "stop") + " is missing";
    return std::nullopt;
  }
  if (!takes_point)
    return at("uavs", i, "stop") + " is only for a flying or refilling UAV (got status " +
           activity_name(u.activity) + ")";
  if (u.point >= num_refill_points(mission))
    return at("uavs", i, "stop") + " must name a base or water point of the scenario";
  if (u.activity == UavActivity::refilling && !(u.until_s > state.t_s))
    return at("uavs", i, "until_s") + " must be after t_s (got " + std::to_string(u.until_s) + ")";
  return std::nullopt;
}

}  // namespace

ReplanProblem make_replan_problem(const ScenarioSpec& mission, const MissionState& state,
                                  const Scenario* world) {
  ScenarioSpec spec = mission;
  spec.uavs.clear();
  spec.fires.clear();
  std::vector<int> uavs, fires;
  for (std::size_t i = 0; i < state.uavs.size(); ++i) {
    if (state.uavs[i].activity == UavActivity::lost) continue;
    spec.uavs.push_back(
        replan_uav(mission, state.uavs[i], static_cast<int>(i), state.t_s, state.crews));
    uavs.push_back(static_cast<int>(i));
  }
  for (std::size_t j = 0; j < state.fires.size(); ++j) {
    const FireStatus status = state.fires[j].status;
    if (status != FireStatus::burning && !(state.crews && status == FireStatus::quenching))
      continue;
    spec.fires.push_back(replan_fire(mission, state.fires[j], static_cast<int>(j), state.t_s));
    fires.push_back(static_cast<int>(j));
  }
  Scenario problem = world ? Scenario(std::move(spec), *world, fires) : Scenario(std::move(spec));
  return {std::move(problem), std::move(uavs), std::move(fires)};
}

Routes ReplanProblem::to_mission(const Routes& problem_routes, int mission_uavs) const {
  Routes out(mission_uavs);
  for (std::size_t k = 0; k < problem_routes.size(); ++k)
    for (const int f : problem_routes[k])  // a stop names the same refill point in both
      out[mission_uav[k]].push_back(is_stop(f) ? f : mission_fire[f]);
  return out;
}

Routes ReplanProblem::from_mission(const Routes& mission_routes) const {
  std::vector<int> problem_fire_of;
  for (std::size_t k = 0; k < mission_fire.size(); ++k) {
    if (mission_fire[k] >= static_cast<int>(problem_fire_of.size()))
      problem_fire_of.resize(mission_fire[k] + 1, -1);
    problem_fire_of[mission_fire[k]] = static_cast<int>(k);
  }
  Routes out(mission_uav.size());
  for (std::size_t k = 0; k < mission_uav.size(); ++k) {
    const int uav = mission_uav[k];
    if (uav >= static_cast<int>(mission_routes.size())) continue;
    for (const int f : mission_routes[uav])
      if (is_stop(f))
        out[k].push_back(f);
      else if (f < static_cast<int>(problem_fire_of.size()) && problem_fire_of[f] >= 0)
        out[k].push_back(problem_fire_of[f]);
  }
  return out;
}

std::optional<std::string> state_problem(const ScenarioSpec& mission, const MissionState& state) {
  const std::size_t m = mission.uavs.size(), n = mission.fires.size();
  if (state.uavs.size() != m)
    return "uavs must have one entry per UAV of the scenario (" + std::to_string(m) + "), got " +
           std::to_string(state.uavs.size());
  if (state.fires.size() != n)
    return "fires must have one entry per fire of the scenario (" + std::to_string(n) + "), got " +
           std::to_string(state.fires.size());
  std::vector<int> quenched_by(n, -1);
  for (std::size_t i = 0; i < m; ++i) {
    const UavState& u = state.uavs[i];
    if (auto why = state_level_problem(mission.uavs[i], u, i)) return why;
    if (auto why = point_problem(mission, state, u, i)) return why;
    const bool to_point = u.point >= 0;
    const bool has_fire =
        (u.activity == UavActivity::flying && !to_point) || u.activity == UavActivity::quenching;
    if (has_fire && (u.fire < 0 || u.fire >= static_cast<int>(n)))
      return at("uavs", i, "fire") + " must be a fire index in [0, " + std::to_string(n) +
             ") (got " + std::to_string(u.fire) + ")";
    if (has_fire && u.activity == UavActivity::flying &&
        state.fires[u.fire].status != FireStatus::burning)
      return at("uavs", i, "fire") + " is fire " + std::to_string(u.fire) + ", which is " +
             status_name(state.fires[u.fire].status) + ", not burning";
    if (u.activity != UavActivity::quenching) continue;
    if (state.fires[u.fire].status != FireStatus::quenching)
      return at("uavs", i, "fire") + " is fire " + std::to_string(u.fire) + ", which is " +
             status_name(state.fires[u.fire].status) + ", not quenching";
    if (quenched_by[u.fire] >= 0 && !state.crews)
      return at("uavs", i, "fire") + " is fire " + std::to_string(u.fire) +
             ", already quenched by uavs[" + std::to_string(quenched_by[u.fire]) + "]";
    quenched_by[u.fire] = static_cast<int>(i);
    if (!(u.until_s > state.t_s))
      return at("uavs", i, "until_s") + " must be after t_s (got " + std::to_string(u.until_s) +
             ")";
  }
  for (std::size_t j = 0; j < n; ++j) {
    const FireState& f = state.fires[j];
    if (f.status == FireStatus::quenching && quenched_by[j] < 0)
      return at("fires", j, "status") + " is quenching, but no UAV quenches it";
    if (f.status == FireStatus::burning && !(f.area_m2 > 0 && std::isfinite(f.area_m2)))
      return at("fires", j, "area_m2") + " must be > 0 for a burning fire";
    if (state.crews && f.status == FireStatus::quenching &&
        !(f.area_m2 > 0 && std::isfinite(f.area_m2)))
      return at("fires", j, "area_m2") +
             " must be > 0 for a quenching fire in a mission with crews";
  }
  return std::nullopt;
}

double largest_critical_area(const Scenario& mission, const MissionState& state, int fire) {
  double largest = 0, fleet_rate = 0;
  for (int i = 0; i < mission.num_uavs(); ++i)
    if (state.uavs[i].activity != UavActivity::lost) {
      largest = std::max(largest, mission.critical_area(i, fire));
      fleet_rate += mission.quench_rate(i);
    }
  return state.crews ? mission.fire_model(fire).critical_area(fleet_rate) : largest;
}

}  // namespace garst::mission
