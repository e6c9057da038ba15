// What each UAV does, flight by flight, for the files a flight stack or a map viewer loads
// (docs/qgc.md): read from the evaluator's legs and schedule (a plan: `solve`, `replan`) or from a
// mission's executed flights and tasks (`simulate`), never recomputed.
#pragma once

#include <vector>

#include "garst/io/projection.hpp"
#include "garst/mission/simulator.hpp"
#include "garst/model/scenario.hpp"
#include "garst/schedule/evaluator.hpp"

namespace garst::io {

// One flight and what the UAV does where it ends.
struct TimelineStep {
  PlanePoint from, to;  // the scenario's plane, m
  double depart_s = 0, arrive_s = 0;
  // The fire at `to`; -1 where the UAV turned away (a mission's diverted flight) or was lost.
  int fire = -1;
  int point = -1;       // the refill point at `to`, for a stop (docs/model.md#water-and-batteries)
  double refill_s = 0;  // a stop: how long the UAV refills there (0: a plan's flight home)
  bool lost = false;    // the UAV was lost at `to` (a mission)
  // The UAV's quench there: it starts at start_s (≥ arrive_s: a UAV that reaches a fire before
  // its report waits) and lasts quench_s (the schedule's, to the bit). No quench: quench_s 0.
  bool quench = false;
  double start_s = 0, quench_s = 0;
};

struct UavTimeline {
  int uav = 0;      // index in the scenario whose ids and speeds the files name
  PlanePoint home;  // where the UAV took off from: its base
  std::vector<TimelineStep> steps;
};

// A plan's timelines, one per UAV of `s` in order: a step per leg of the evaluation (so under
// `skip` no step for a task reached too late), each with its task's start and quench time (a
// crew member's own spray, from its own task). home = the UAV's start position.
std::vector<UavTimeline> plan_timelines(const Scenario& s, const Evaluation& evaluation);

// What a mission's UAVs did (`garst simulate`): a step per executed flight, with the quench that
// followed it (a quench a loss cut short counts the time spent); a diverted flight ends at the
// point where the UAV turned, a lost one where it was lost. One per UAV of `mission`.
std::vector<UavTimeline> mission_timelines(const Scenario& mission,
                                           const mission::MissionResult& result);

// The plan made from a mission state (`garst replan`), in the mission's indices: each UAV not lost
// flies from where it is now (the first step's `from`); home is its base in `mission`. Lost UAVs
// have no steps.
std::vector<UavTimeline> replan_timelines(const Scenario& mission,
                                          const mission::ReplanResult& plan);

// The executed mission as a schedule for the map writers (plan_to_geojson): per UAV in order, the
// quenches it completed, as served tasks, and the mission's metrics. Its legs are empty: a
// mission's flights (diverted, lost) are not legs between places; mission_timelines has them.
Evaluation executed_evaluation(const Scenario& mission, const mission::MissionResult& result);

}  // namespace garst::io
