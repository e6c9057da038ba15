// Stop moves (docs/memetic.md#refill-stops): a local search over where a plan's UAVs stop to
// refill, on top of a plan of fires (docs/model.md#water-and-batteries). Routes are still
// independent with supplies (a fire in one route only), so a candidate is scored by re-running
// only the routes it changes, with the one evaluator (supplied_route).
#pragma once

#include <cstdint>
#include <functional>

#include "garst/schedule/evaluator.hpp"
#include "garst/search/move_stats.hpp"

namespace garst::search {

using StopSearchStats = MoveStats;

// Improves `routes` in place by first-improvement passes until a pass finds none, `stop()` says
// so (asked before every candidate) or `max_evaluations` routes have been scored:
//  - insert: a stop at any refill point, at any position of a route;
//  - remove: a stop taken out;
//  - move: a stop taken out and put at another position of its route, or made another point;
//  - return: after a fire's last visit in its route, a stop at the nearest refill point or the
//    one quickest to refill at from the fire, and the fire again (finished after the refill);
//  - trip swap: two UAVs exchange whole trips (the fires between two of their stops);
//  - add a fire: a fire no route names, put at any position of a route, alone, after a stop
//    at one of those two points, or twice around the quickest refill;
//  - move an unserved fire: one a route names but nobody puts out, out of its route and into
//    any route (its own included) at any position, alone or after such a stop;
//  - eject: a fire no route names in the place of a fire a route names once, which goes to any
//    position of another route (on small plans only: a pass scores at most 20 000 route pairs).
// A move is taken only when it makes the objective strictly better, so the result is never
// worse than the plan given.
StopSearchStats improve_stops(const Scenario& s, Routes& routes, InfeasiblePolicy policy,
                              const std::function<bool()>& stop, std::int64_t max_evaluations);

}  // namespace garst::search
