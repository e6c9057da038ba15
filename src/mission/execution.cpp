#include "garst/mission/execution.hpp"

#include <algorithm>
#include <cmath>
#include <span>

namespace garst::mission {

namespace {

Point lerp(const Point& a, const Point& b, double f) {
  return {a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f};
}

// UAV k's tank and battery in `e` at time t (docs/model.md#tank-and-battery-levels): linear
// between its points, the later of two at one time (after a refill), held before the first and
// after the last.
std::array<double, 2> levels_at(const Evaluation& e, int k, double t) {
  const LevelPoint* before = nullptr;
  const LevelPoint* after = nullptr;
  for (const LevelPoint& l : e.levels) {
    if (l.uav != k) continue;
    if (l.t_s <= t)
      before = &l;
    else if (!after)
      after = &l;
  }
  if (!before && !after) return {INFINITY, INFINITY};
  if (!before) return {after->tank_s, after->battery_s};
  if (!after || !std::isfinite(t)) return {before->tank_s, before->battery_s};
  const double f = (t - before->t_s) / (after->t_s - before->t_s);
  const auto mix = [f](double a, double b) { return std::isfinite(a) ? a + (b - a) * f : a; };
  return {mix(before->tank_s, after->tank_s), mix(before->battery_s, after->battery_s)};
}

// A level a state can hold: what the UAV carries, never below empty. (A plan past its endurance
// has the battery below 0; the state forgets the excess already flown, and a re-plan counts only
// what its own plan would fly past empty.)
std::optional<double> state_level(double level) {
  if (!std::isfinite(level)) return std::nullopt;
  return std::max(0.0, level);
}

}  // namespace

EvaluationOptions mission_evaluation(double kappa) { return {InfeasiblePolicy::skip, kappa}; }

Execution::Execution(const ScenarioSpec& mission, bool crews) {
  state_.crews = crews;
  const std::size_t m = mission.uavs.size();
  state_.uavs.resize(m);
  for (std::size_t i = 0; i < m; ++i) {
    const UavSpec& u = mission.uavs[i];
    state_.uavs[i] = {UavActivity::idle, u.x, u.y, -1, 0, u.tank_left_s, u.battery_left_s};
  }
  state_.fires.resize(mission.fires.size());
  open_flight_.resize(m);
  open_task_.assign(m, -1);
  plan_.assign(m, {});
}

Execution::Execution(MissionState state, Routes plan,
                     const std::vector<ExecutedTask>& open_quenches)
    : state_(std::move(state)), plan_(std::move(plan)) {
  open_flight_.resize(state_.uavs.size());
  open_task_.assign(state_.uavs.size(), -1);
  plan_.resize(state_.uavs.size());
  for (const ExecutedTask& t : open_quenches) {
    open_task_[t.uav] = static_cast<int>(tasks_.size());
    tasks_.push_back(t);
  }
}

std::vector<ExecutedTask> Execution::open_quenches() const {
  std::vector<ExecutedTask> out;
  for (const int t : open_task_)
    if (t >= 0) out.push_back(tasks_[t]);
  return out;
}

bool Execution::sprays_dry(int uav) const {
  return state_.uavs[uav].activity == UavActivity::quenching && open_task_[uav] >= 0 &&
         tasks_[open_task_[uav]].tank_empty;
}

double Execution::next_dry_end() const {
  double t = INFINITY;
  for (std::size_t u = 0; u < state_.uavs.size(); ++u)
    if (sprays_dry(static_cast<int>(u))) t = std::min(t, state_.uavs[u].until_s);
  return t;
}

void Execution::set_plan(Routes plan, std::optional<ReplanProblem> problem) {
  plan_ = std::move(plan);
  planned_ = std::move(problem);
}

void Execution::fire_appears(int fire, double area_m2) {
  state_.fires[fire] = {FireStatus::burning, area_m2};
  planned_.reset();
}

void Execution::add_fire() {
  state_.fires.emplace_back();
  planned_.reset();
}

void Execution::uav_lost(const Scenario& world, int uav) {
  UavState& u = state_.uavs[uav];
  const double t = state_.t_s;
  if (u.activity == UavActivity::quenching && open_task_[uav] >= 0) {
    ExecutedTask& task = tasks_[open_task_[uav]];
    task.quench_s = t - task.start_s;
    task.end_s = t;
    task.completed = false;
    if (state_.crews) {
      // The fire's area now is in the state already; the crew left goes on without this UAV,
      // and with nobody left the fire burns.
      const auto others = std::count_if(state_.uavs.begin(), state_.uavs.end(), [&](auto& o) {
        return &o != &u && o.activity == UavActivity::quenching && o.fire == task.fire;
      });
      if (others == 0) state_.fires[task.fire].status = FireStatus::burning;
    } else {
      // The fire grows back from what the quench has left (docs/model.md#area-under-mitigation).
      const double area = world.fire_model(task.fire).area_under_mitigation(
          task.start_area_m2, world.quench_rate(uav), task.quench_s);
      state_.fires[task.fire] = {FireStatus::burning, area};
    }
  } else if (open_flight_[uav]) {
    close_flight(uav, {u.x, u.y}, t, false, true);
  } else if (u.activity == UavActivity::refilling) {  // its refill ends with it
    for (auto s = stops_.rbegin(); s != stops_.rend(); ++s)
      if (s->uav == uav) {
        s->end_s = t;
        break;
      }
  }
  u = {UavActivity::lost, u.x, u.y, -1, 0};
  open_task_[uav] = -1;
  plan_[uav].clear();
  planned_.reset();
}

void Execution::fire_out(int fire) {
  for (std::size_t i = 0; i < state_.uavs.size(); ++i) {
    UavState& u = state_.uavs[i];
    if (u.activity != UavActivity::quenching || u.fire != fire) continue;
    if (open_task_[i] >= 0) {
      ExecutedTask& task = tasks_[open_task_[i]];
      task.end_s = state_.t_s;
      task.quench_s = state_.t_s - task.start_s;
      open_task_[i] = -1;
    }
    u = {UavActivity::idle, u.x, u.y, -1, 0};
  }
  for (std::size_t i = 0; i < state_.uavs.size(); ++i)  // a flight to it has nowhere to go
    if (state_.uavs[i].activity == UavActivity::flying && state_.uavs[i].fire == fire)
      state_.uavs[i].activity = UavActivity::idle, state_.uavs[i].fire = -1;
  state_.fires[fire] = {FireStatus::out, 0};
  planned_.reset();
}

void Execution::uav_position(int uav, double x, double y) {
  state_.uavs[uav].x = x;
  state_.uavs[uav].y = y;
  planned_.reset();
}

void Execution::mark_escaped(const Scenario& world) {
  for (int j = 0; j < world.num_fires(); ++j) {
    FireState& f = state_.fires[j];
    if (f.status == FireStatus::burning && !(f.area_m2 < largest_critical_area(world, state_, j)))
      f.status = FireStatus::escaped;
  }
}

void Execution::close_flight(int uav, const Point& to, double t, bool diverted, bool lost) {
  Flight f = *open_flight_[uav];
  f.to = to;
  f.arrive_s = t;
  f.diverted = diverted;
  f.lost = lost;
  flights_.push_back(f);
  open_flight_[uav].reset();
}

void Execution::execute_until(const Scenario& world, const ScenarioSpec& online, double te) {
  // Right after a re-plan the state is the one it planned from, so its problem (n² distances)
  // is the one to execute rather than built again; any later state gets its own.
  const ReplanProblem p =
      planned_ ? std::move(*planned_) : make_replan_problem(online, state_, &world);
  planned_.reset();
  const Routes routes = p.from_mission(plan_);
  const Evaluation e = evaluate(p.scenario, routes, {InfeasiblePolicy::skip, 0.0});
  const bool supplied = p.scenario.has_supplies();
  std::vector<std::optional<Regrowth>> regrown(supplied ? world.num_fires() : 0);
  Routes remaining(state_.uavs.size());
  std::size_t next = 0, next_stop = 0;
  for (int k = 0; k < p.scenario.num_uavs(); ++k) {
    const std::size_t begin = next, first_stop = next_stop;
    while (next < e.schedule.size() && e.schedule[next].uav == k) ++next;
    while (next_stop < e.stops.size() && e.stops[next_stop].uav == k) ++next_stop;
    Route& rest = remaining[p.mission_uav[k]];
    if (supplied)
      execute_supplied_uav(world, p, k, routes[k], e, begin, first_stop, te, rest, regrown);
    else
      execute_uav(p, k, e, begin, next, te, rest);
  }
  plan_ = std::move(remaining);
  if (state_.crews) {
    settle_crew_fires(p, e, te);
    if (std::isfinite(te)) state_.t_s = te;
  } else if (std::isfinite(te)) {
    for (int j = 0; j < world.num_fires(); ++j) {
      FireState& f = state_.fires[j];
      if (f.status != FireStatus::burning) continue;
      // A fire a dry UAV left grows from its leaving, at the area it left (free growth).
      const bool left = supplied && regrown[j];
      f.area_m2 = left
                      ? world.fire_model(j).area_after(regrown[j]->area_m2, te - regrown[j]->from_s)
                      : world.fire_model(j).area_after(f.area_m2, te - state_.t_s);
    }
    state_.t_s = te;
  }
}

// A committed UAV (quenching, or refilling with supplies) at the state's time: true while it is
// still at it at te (its levels then drain as it sprays or hovers); otherwise its quench or
// refill ends by te, and a dry quench leaves its fire burning at the area its spray left.
bool Execution::end_commitment(const Scenario& world, int u, double te,
                               std::vector<std::optional<Regrowth>>& regrown) {
  UavState& us = state_.uavs[u];
  const bool quenching = us.activity == UavActivity::quenching;
  if (!quenching && us.activity != UavActivity::refilling) return false;
  if (!(us.until_s <= te)) {
    const double dt = te - state_.t_s;
    const bool in_the_air = quenching || us.point >= static_cast<int>(world.spec().bases.size());
    if (quenching && us.tank_s) us.tank_s = std::max(0.0, *us.tank_s - dt);
    if (in_the_air && us.battery_s) us.battery_s = std::max(0.0, *us.battery_s - dt);
    return true;
  }
  if (!quenching) return false;
  const ExecutedTask* task = open_task_[u] >= 0 ? &tasks_[open_task_[u]] : nullptr;
  if (task && task->tank_empty) {
    const double area =
        world.fire_model(task->fire)
            .area_under_mitigation(task->start_area_m2, world.quench_rate(u), task->quench_s);
    state_.fires[us.fire] = {FireStatus::burning, area};
    regrown[us.fire] = Regrowth{task->end_s, area};
  } else {
    state_.fires[us.fire].status = FireStatus::out;
  }
  open_task_[u] = -1;
  return false;
}

// Executes problem UAV k's route with supplies up to `te`, item by item along the evaluator's
// legs: its fires (a dry spray leaves the fire burning), its stops (flown to, then refilling)
// and its flight home; its levels at te are the evaluator's (Evaluation::levels). The items it
// has not started on go to `remaining`.
void Execution::execute_supplied_uav(const Scenario& world, const ReplanProblem& p, int k,
                                     const Route& route, const Evaluation& e,
                                     std::size_t first_task, std::size_t first_stop, double te,
                                     Route& remaining,
                                     std::vector<std::optional<Regrowth>>& regrown) {
  const int u = p.mission_uav[k];
  UavState& us = state_.uavs[u];
  const auto keep_rest = [&](std::size_t from) {
    for (std::size_t i = from; i < route.size(); ++i)
      remaining.push_back(is_stop(route[i]) ? route[i] : p.mission_fire[route[i]]);
  };
  if (end_commitment(world, u, te, regrown)) return keep_rest(0);
  const Point start = place_position(p.scenario, k, Place::start());
  us = {UavActivity::idle, start[0], start[1], -1, 0};
  const std::span<const Leg> legs = e.legs_of(k);
  std::size_t next_leg = 0, task = first_task, stop = first_stop, rest = route.size();
  bool landed = false;  // home, and refilled there, by te
  // Item i's leg, if it is flown (under `skip` a fire reached too late is not); i ==
  // route.size(): the flight home, if any.
  const auto leg_of = [&](std::size_t i) -> const Leg* {
    if (next_leg >= legs.size()) return nullptr;
    const Leg& leg = legs[next_leg];
    const bool flown = i == route.size()   ? leg.stop >= 0
                       : is_stop(route[i]) ? leg.stop == static_cast<int>(stop++)
                                           : leg.task == static_cast<int>(task++);
    if (!flown) return nullptr;
    ++next_leg;
    return &leg;
  };
  for (std::size_t i = 0; i <= route.size(); ++i) {
    const Leg* leg = leg_of(i);
    if (!leg) continue;
    const bool to_stop = leg->stop >= 0;
    const int fire = to_stop ? -1 : p.mission_fire[e.schedule[leg->task].fire];
    const int point = to_stop ? e.stops[leg->stop].point : -1;
    const Point from = place_position(p.scenario, k, leg->from),
                at = place_position(p.scenario, k, leg->to);
    // A visit with an empty tank sprays nothing: the UAV flies there (unless it is there) and
    // the fire's state is what it was, so it is no task of the mission.
    const bool sprays_none =
        !to_stop && e.schedule[leg->task].tank_empty && !(e.schedule[leg->task].quench_s > 0);
    if (open_flight_[u] && (open_flight_[u]->fire != fire || open_flight_[u]->point != point))
      close_flight(u, from, leg->depart_s, true, false);  // turned away where the re-plan found it
    if (!(leg->depart_s < te)) {                          // not left yet
      rest = i;
      break;
    }
    if (sprays_none && from == at && !open_flight_[u]) continue;
    if (!open_flight_[u])
      open_flight_[u] = Flight{u, fire, leg->depart_s, 0, from, {}, false, false, point};
    if (!(leg->arrive_s < te)) {  // under way at te
      const Point now = lerp(from, at, (te - leg->depart_s) / (leg->arrive_s - leg->depart_s));
      us = {UavActivity::flying, now[0], now[1], fire, 0};
      us.point = point;
      rest = i;
      break;
    }
    close_flight(u, at, leg->arrive_s, false, false);
    if (to_stop) {
      StopVisit v = e.stops[leg->stop];
      v.uav = u;  // the mission's index
      // A UAV that flies home after its last fire lands at the base and refills there, as at a
      // stop, so that it is ready for the next plan rather than idle with an empty tank.
      if (v.home) v.end_s = v.arrive_s + p.scenario.point(v.point).refill_s;
      landed = v.home && v.end_s <= te;
      stops_.push_back(v);
      us = {UavActivity::idle, at[0], at[1], -1, 0};
      if (!(v.end_s <= te)) {
        us = {UavActivity::refilling, at[0], at[1], -1, v.end_s};
        us.point = v.point;
        rest = i + 1;
        break;
      }
      continue;
    }
    us = {UavActivity::idle, at[0], at[1], -1, 0};
    if (sprays_none) continue;
    const Task& t = e.schedule[leg->task];
    record_task(u, fire, t, false);
    if (!(t.end_s <= te)) {
      us = {UavActivity::quenching, at[0], at[1], fire, t.end_s};
      state_.fires[fire].status = FireStatus::quenching;
      rest = i + 1;
      break;
    }
    open_task_[u] = -1;
    us = {UavActivity::idle, at[0], at[1], -1, 0};
    if (!t.tank_empty) {
      state_.fires[fire] = {FireStatus::out, 0};
      continue;
    }
    const double area = world.fire_model(fire).area_under_mitigation(
        t.start_area_m2, world.quench_rate(u), t.quench_s);
    state_.fires[fire] = {FireStatus::burning, area};
    regrown[fire] = Regrowth{t.end_s, area};
  }
  // A flight under way to a place the re-plan gave this UAV no leg for ends where it was found.
  if (legs.empty() && open_flight_[u]) close_flight(u, start, p.scenario.available(k), true, false);
  const std::array<double, 2> levels = levels_at(e, k, te);
  us.tank_s = state_level(levels[0]);
  us.battery_s = state_level(levels[1]);
  if (landed) {  // refilled at its base after its flight home: full
    const UavSpec& full = p.scenario.spec().uavs[k];
    us.tank_s = full.tank_s;
    us.battery_s = full.endurance_s;
  }
  keep_rest(rest);
}

// Executes problem UAV k's part of `e` (its tasks e.schedule[begin, end)) up to `te`, flight by
// flight along the evaluator's legs; the tasks it has not started on go to `remaining`.
void Execution::execute_uav(const ReplanProblem& p, int k, const Evaluation& e, std::size_t begin,
                            std::size_t end, double te, Route& remaining) {
  const int u = p.mission_uav[k];
  UavState& us = state_.uavs[u];
  const auto keep_rest = [&](std::size_t from) {
    for (std::size_t i = from; i < end; ++i)
      remaining.push_back(p.mission_fire[e.schedule[i].fire]);
  };
  // In a mission with crews a UAV spraying a fire is free at it now, and its plan may go on
  // with that spray (the first leg: from its start, the fire, to the fire, no flight).
  int continuing = -1;
  if (us.activity == UavActivity::quenching) {
    if (state_.crews) {
      if (!(te > state_.t_s)) return keep_rest(begin);  // no time passes: it sprays on
      continuing = us.fire;
    } else {
      if (!(us.until_s <= te)) return keep_rest(begin);  // still at it: nothing starts before te
      state_.fires[us.fire].status = FireStatus::out;
      open_task_[u] = -1;
    }
  }
  const Point start = place_position(p.scenario, k, Place::start());
  us = {UavActivity::idle, start[0], start[1], -1, 0};
  // Under `skip` the legs are the feasible tasks: one the UAV reaches too late is not flown
  // to, and its fire stays in the pool for the next re-plan.
  const std::span<const Leg> legs = e.legs_of(k);
  const bool stays = continuing >= 0 && !legs.empty() && legs[0].from.is_start() &&
                     p.mission_fire[e.schedule[legs[0].task].fire] == continuing;
  if (continuing >= 0 && !stays && open_task_[u] >= 0) {  // called away, or it gives up now
    ExecutedTask& task = tasks_[open_task_[u]];
    task.end_s = state_.t_s;
    task.quench_s = state_.t_s - task.start_s;
    task.completed = false;
    open_task_[u] = -1;
  }
  std::size_t rest = end;  // the first task not started on
  for (std::size_t n = 0; n < legs.size(); ++n) {
    const Leg& leg = legs[n];
    const bool spray_on = stays && n == 0;
    const Task& t = e.schedule[leg.task];
    const int fire = p.mission_fire[t.fire];
    const Point from = place_position(p.scenario, k, leg.from),
                at = place_position(p.scenario, k, leg.to);
    if (open_flight_[u] && open_flight_[u]->fire != fire)
      close_flight(u, from, leg.depart_s, true, false);  // turned away where the re-plan found it
    if (!(leg.depart_s < te)) {                          // not left yet
      rest = leg.task;
      break;
    }
    if (!spray_on && !open_flight_[u])
      open_flight_[u] = Flight{u, fire, leg.depart_s, 0, from, {}, false, false};
    if (!(leg.arrive_s < te)) {  // under way at te
      const Point now = lerp(from, at, (te - leg.depart_s) / (leg.arrive_s - leg.depart_s));
      us = {UavActivity::flying, now[0], now[1], fire, 0};
      rest = leg.task;
      break;
    }
    if (!spray_on) close_flight(u, at, leg.arrive_s, false, false);
    record_task(u, fire, t, spray_on && t.start_s == state_.t_s);
    if (!(t.end_s <= te)) {
      us = {UavActivity::quenching, at[0], at[1], fire, t.end_s};
      // With crews the fire's status is the whole crew's (settle_crew_fires), and the spray
      // stays in the plan, to be re-planned with the crew.
      if (!state_.crews) state_.fires[fire].status = FireStatus::quenching;
      rest = state_.crews ? leg.task : leg.task + 1;
      break;
    }
    if (!state_.crews) state_.fires[fire].status = FireStatus::out;
    open_task_[u] = -1;
    us = {UavActivity::idle, at[0], at[1], -1, 0};
  }
  // A flight under way to a fire the re-plan gave this UAV no leg for ends where it was found.
  if (legs.empty() && open_flight_[u]) close_flight(u, start, p.scenario.available(k), true, false);
  keep_rest(rest);
}

// One spray that began (or, `continued`, the one under way going on) as the evaluator schedules
// it; it stays open until it ends.
void Execution::record_task(int u, int fire, const Task& t, bool continued) {
  if (continued && open_task_[u] >= 0) {
    ExecutedTask& task = tasks_[open_task_[u]];
    task.end_s = t.end_s;
    task.quench_s = t.end_s - task.start_s;
    task.completed = t.feasible;
    return;
  }
  if (open_task_[u] >= 0) {  // a spray under way that does not go on ends where this one begins
    ExecutedTask& task = tasks_[open_task_[u]];
    task.end_s = state_.t_s;
    task.quench_s = state_.t_s - task.start_s;
    task.completed = false;
  }
  // Without crews every task flown to is a quench that ends with the fire out, unless its tank
  // runs dry (docs/dynamic.md#tank-and-battery-levels).
  tasks_.push_back({u, fire, t.start_s, t.start_area_m2, t.quench_s, t.end_s,
                    (!state_.crews || t.feasible) && !t.tank_empty, t.tank_empty});
  open_task_[u] = static_cast<int>(tasks_.size()) - 1;
}

namespace {

// Fire k's area at `te` under the plan evaluated in `e`: from the last change of its crew
// before te, the spray of its one UAV, or free growth from the problem's start at `t0`.
double planned_area(const ReplanProblem& p, const Evaluation& e, int k, double te, double t0) {
  const FireModel& model = p.scenario.fire_model(k);
  const std::vector<SprayChange>& changes = e.fires[k].spray_changes;
  const auto after = std::upper_bound(changes.begin(), changes.end(), te,
                                      [](double t, const SprayChange& c) { return t < c.t_s; });
  if (after != changes.begin()) {
    const SprayChange& c = *(after - 1);
    return model.area_under_spray(c.area_m2, c.rate, te - c.t_s);
  }
  if (changes.empty())
    for (const Task& t : e.schedule)
      if (t.fire == k && t.feasible && t.start_s <= te)
        return model.area_under_mitigation(t.start_area_m2, p.scenario.quench_rate(t.uav),
                                           te - t.start_s);
  return model.area_after(p.scenario.initial_area(k), te - t0);
}

}  // namespace

// With crews a fire's state is its crew's: out when the plan puts it out by te, quenching while
// some UAV sprays it, burning otherwise, its area from the evaluator's record of the sprays.
void Execution::settle_crew_fires(const ReplanProblem& p, const Evaluation& e, double te) {
  for (int k = 0; k < p.scenario.num_fires(); ++k) {
    const int fire = p.mission_fire[k];
    FireState& f = state_.fires[fire];
    if (e.fires[k].served && e.fires[k].out_s <= te) {
      f = {FireStatus::out, 0};
      continue;
    }
    const bool sprayed = std::any_of(state_.uavs.begin(), state_.uavs.end(), [&](const auto& u) {
      return u.activity == UavActivity::quenching && u.fire == fire;
    });
    f.status = sprayed ? FireStatus::quenching : FireStatus::burning;
    if (std::isfinite(te)) f.area_m2 = planned_area(p, e, k, te, state_.t_s);
  }
}

}  // namespace garst::mission
