#include "garst/mission/execution.hpp"

#include <cmath>
#include <span>

namespace garst::mission {

namespace {

Point lerp(const Point& a, const Point& b, double f) {
  return {a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f};
}

}  // namespace

EvaluationOptions mission_evaluation(double kappa) { return {InfeasiblePolicy::skip, kappa}; }

Execution::Execution(const ScenarioSpec& mission) {
  const std::size_t m = mission.uavs.size();
  state_.uavs.resize(m);
  for (std::size_t i = 0; i < m; ++i)
    state_.uavs[i] = {UavActivity::idle, mission.uavs[i].x, mission.uavs[i].y, -1, 0};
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
    // The fire grows back from what the quench has left (docs/model.md#area-under-mitigation).
    ExecutedTask& task = tasks_[open_task_[uav]];
    task.quench_s = t - task.start_s;
    task.end_s = t;
    task.completed = false;
    const double area = world.fire_model(task.fire).area_under_mitigation(
        task.start_area_m2, world.quench_rate(uav), task.quench_s);
    state_.fires[task.fire] = {FireStatus::burning, area};
  } else if (open_flight_[uav]) {
    close_flight(uav, {u.x, u.y}, t, false, true);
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
  const Evaluation e = evaluate(p.scenario, p.from_mission(plan_), {InfeasiblePolicy::skip, 0.0});
  Routes remaining(state_.uavs.size());
  std::size_t next = 0;
  for (int k = 0; k < p.scenario.num_uavs(); ++k) {
    const std::size_t begin = next;
    while (next < e.schedule.size() && e.schedule[next].uav == k) ++next;
    execute_uav(p, k, e, begin, next, te, remaining[p.mission_uav[k]]);
  }
  plan_ = std::move(remaining);
  if (std::isfinite(te)) {
    for (int j = 0; j < world.num_fires(); ++j) {
      FireState& f = state_.fires[j];
      if (f.status == FireStatus::burning)
        f.area_m2 = world.fire_model(j).area_after(f.area_m2, te - state_.t_s);
    }
    state_.t_s = te;
  }
}

// Executes problem UAV k's part of `e` (its tasks e.schedule[begin, end)) up to `te`, flight by
// flight along the evaluator's legs; the tasks it has not started on go to `remaining`.
void Execution::execute_uav(const ReplanProblem& p, int k, const Evaluation& e, std::size_t begin,
                            std::size_t end, double te, Route& remaining) {
  const int u = p.mission_uav[k];
  UavState& us = state_.uavs[u];
  if (us.activity == UavActivity::quenching) {
    if (!(us.until_s <= te)) {  // still at it: nothing of its route starts before te
      for (std::size_t i = begin; i < end; ++i)
        remaining.push_back(p.mission_fire[e.schedule[i].fire]);
      return;
    }
    state_.fires[us.fire].status = FireStatus::out;
    open_task_[u] = -1;
  }
  const Point start = place_position(p.scenario, k, Place::start());
  us = {UavActivity::idle, start[0], start[1], -1, 0};
  // Under `skip` the legs are the feasible tasks: one the UAV reaches too late is not flown
  // to, and its fire stays in the pool for the next re-plan.
  const std::span<const Leg> legs = e.legs_of(k);
  std::size_t rest = end;  // the first task not started on
  for (const Leg& leg : legs) {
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
    if (!open_flight_[u])
      open_flight_[u] = Flight{u, fire, leg.depart_s, 0, from, {}, false, false};
    if (!(leg.arrive_s < te)) {  // under way at te
      const Point now = lerp(from, at, (te - leg.depart_s) / (leg.arrive_s - leg.depart_s));
      us = {UavActivity::flying, now[0], now[1], fire, 0};
      rest = leg.task;
      break;
    }
    close_flight(u, at, leg.arrive_s, false, false);
    tasks_.push_back({u, fire, t.start_s, t.start_area_m2, t.quench_s, t.end_s, true});
    if (!(t.end_s <= te)) {
      us = {UavActivity::quenching, at[0], at[1], fire, t.end_s};
      state_.fires[fire].status = FireStatus::quenching;
      open_task_[u] = static_cast<int>(tasks_.size()) - 1;
      rest = leg.task + 1;
      break;
    }
    state_.fires[fire].status = FireStatus::out;
    us = {UavActivity::idle, at[0], at[1], -1, 0};
  }
  // A flight under way to a fire the re-plan gave this UAV no leg for ends where it was found.
  if (legs.empty() && open_flight_[u]) close_flight(u, start, p.scenario.available(k), true, false);
  for (std::size_t i = rest; i < end; ++i) remaining.push_back(p.mission_fire[e.schedule[i].fire]);
}

}  // namespace garst::mission
