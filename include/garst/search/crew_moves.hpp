// Crew moves (docs/memetic.md#crews): a local search over plans whose fires may have several
// UAVs, on top of a plan made without crews. Every candidate is scored whole by the one
// evaluator (evaluate_objective, which simulates the crews), since a crew couples its members'
// routes: no route cache, no per-route deltas.
#pragma once

#include <cstdint>
#include <functional>

#include "garst/schedule/evaluator.hpp"
#include "garst/search/move_stats.hpp"
#include "garst/util/random.hpp"

namespace garst::search {

using CrewSearchStats = MoveStats;

// Improves `routes` in place by first-improvement passes over three moves until a pass finds
// none or `stop()` says so (asked before every candidate):
//  - add: a UAV takes a fire it does not take yet, at any position of its route (a fire nobody
//    serves gets a first member, a served one a second);
//  - drop: a UAV leaves a fire's crew (a visit taken out of its route);
//  - move: a visit taken out of one route and put into another, at any position.
// A move is taken only when it makes the objective strictly better (by more than a rounding
// error), so the result is never worse than the plan given. The descent runs from the plan given,
// from a convoy (every UAV on the same route: the fires in the order the plan starts them, then
// those it leaves unserved that a team could take), and from `kicks` random kicks of the best
// plan so far (two visits dropped or added), keeping the best, until `max_evaluations` plans
// have been scored.
CrewSearchStats improve_with_crews(const Scenario& s, Routes& routes, InfeasiblePolicy policy,
                                   const std::function<bool()>& stop, Rng& rng, int kicks,
                                   std::int64_t max_evaluations);

}  // namespace garst::search
