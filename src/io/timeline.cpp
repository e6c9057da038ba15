#include "garst/io/timeline.hpp"

namespace garst::io {

namespace {

PlanePoint plane(const std::array<double, 2>& p) { return {p[0], p[1]}; }

PlanePoint base_of(const Scenario& s, int uav) {
  return {s.spec().uavs[uav].x, s.spec().uavs[uav].y};
}

// UAV `uav` of `s`'s legs in `evaluation`, each with its task: fires named by `fire_of`.
template <class FireOf>
std::vector<TimelineStep> steps_of(const Scenario& s, const Evaluation& evaluation, int uav,
                                   FireOf fire_of) {
  std::vector<TimelineStep> steps;
  for (const Leg& leg : evaluation.legs_of(uav)) {
    TimelineStep step;
    step.from = plane(place_position(s, uav, leg.from));
    step.to = plane(place_position(s, uav, leg.to));
    step.depart_s = leg.depart_s;
    step.arrive_s = leg.arrive_s;
    if (leg.to.is_point()) {  // a stop: no fire, no quench
      step.point = leg.to.index;
      const StopVisit& stop = evaluation.stops[leg.stop];
      step.refill_s = stop.end_s - stop.arrive_s;
      steps.push_back(step);
      continue;
    }
    const Task& task = evaluation.schedule[leg.task];
    step.fire = fire_of(task.fire);
    // A crew member that gives up has sprayed too (quench_s > 0 on an unserved task).
    step.quench = task.quench_s > 0;
    step.start_s = task.start_s;
    step.quench_s = task.quench_s;
    steps.push_back(step);
  }
  return steps;
}

}  // namespace

std::vector<UavTimeline> plan_timelines(const Scenario& s, const Evaluation& evaluation) {
  std::vector<UavTimeline> out;
  for (int i = 0; i < s.num_uavs(); ++i)
    out.push_back({i, base_of(s, i), steps_of(s, evaluation, i, [](int fire) { return fire; })});
  return out;
}

std::vector<UavTimeline> mission_timelines(const Scenario& mission,
                                           const mission::MissionResult& result) {
  std::vector<UavTimeline> out;
  for (int i = 0; i < mission.num_uavs(); ++i) out.push_back({i, base_of(mission, i), {}});
  // Both lists are in time order per UAV, and a flight that reaches its fire is followed by that
  // fire's task (mission/simulator.cpp): the k-th such flight of a UAV is its k-th task's.
  std::vector<std::size_t> next_task(mission.num_uavs(), 0);
  std::vector<std::vector<const mission::ExecutedTask*>> tasks(mission.num_uavs());
  for (const mission::ExecutedTask& t : result.tasks) tasks[t.uav].push_back(&t);
  // Likewise the k-th flight of a UAV that reaches a refill point is its k-th stop's.
  std::vector<std::size_t> next_stop(mission.num_uavs(), 0);
  std::vector<std::vector<const StopVisit*>> stops(mission.num_uavs());
  for (const StopVisit& v : result.stops) stops[v.uav].push_back(&v);
  for (const mission::Flight& f : result.flights) {
    TimelineStep step;
    step.from = {f.from[0], f.from[1]};
    step.to = {f.to[0], f.to[1]};
    step.depart_s = f.depart_s;
    step.arrive_s = f.arrive_s;
    step.lost = f.lost;
    if (!f.diverted && !f.lost && f.point >= 0) {
      step.point = f.point;  // a stop: no fire, no quench
      std::size_t& k = next_stop[f.uav];
      if (k < stops[f.uav].size())
        step.refill_s = stops[f.uav][k]->end_s - stops[f.uav][k]->arrive_s;
      ++k;
    } else if (!f.diverted && !f.lost) {
      step.fire = f.fire;
      std::size_t& k = next_task[f.uav];
      if (k < tasks[f.uav].size() && tasks[f.uav][k]->fire == f.fire) {
        step.quench = true;
        step.start_s = tasks[f.uav][k]->start_s;
        step.quench_s = tasks[f.uav][k]->quench_s;
        ++k;
      }
    }
    out[f.uav].steps.push_back(step);
  }
  return out;
}

std::vector<UavTimeline> replan_timelines(const Scenario& mission,
                                          const mission::ReplanResult& plan) {
  std::vector<UavTimeline> out;
  for (int i = 0; i < mission.num_uavs(); ++i) out.push_back({i, base_of(mission, i), {}});
  const mission::ReplanProblem& p = plan.problem;
  for (int k = 0; k < p.scenario.num_uavs(); ++k)
    out[p.mission_uav[k]].steps =
        steps_of(p.scenario, plan.evaluation, k, [&p](int fire) { return p.mission_fire[fire]; });
  return out;
}

Evaluation executed_evaluation(const Scenario& mission, const mission::MissionResult& result) {
  Evaluation e;
  for (int i = 0; i < mission.num_uavs(); ++i)
    for (const mission::ExecutedTask& t : result.tasks)
      if (t.uav == i && t.completed)
        e.schedule.push_back(
            {t.uav, t.fire, t.start_s, t.start_area_m2, t.quench_s, t.end_s, true, t.start_s});
  e.metrics = result.metrics;
  return e;
}

}  // namespace garst::io
