// Water and batteries (docs/model.md#water-and-batteries): a UAV's tank holds tank_s seconds of
// spraying and its battery endurance_s seconds away from a base; a route may stop at refill
// points, and may come back to a fire it left when its tank ran dry. A route is still simulated
// on its own (a fire in one route only), item by item, here; evaluate(), evaluate_route() and
// evaluate_objective() come here for every scenario with supplies (Scenario::has_supplies()) and
// nowhere else, so that a scenario without them is evaluated exactly as before.
#pragma once

#include <optional>
#include <span>
#include <string>

#include "garst/schedule/evaluator.hpp"

namespace garst {

// One UAV's route with its tank, battery and stops.
RouteResult supplied_route(const Scenario& s, int uav, std::span<const int> route,
                           InfeasiblePolicy policy = InfeasiblePolicy::skip);

// The objective of a plan, and its full evaluation.
Objective supplied_objective(const Scenario& s, const Routes& routes,
                             InfeasiblePolicy policy = InfeasiblePolicy::skip);
Evaluation evaluate_supplied(const Scenario& s, const Routes& routes,
                             const EvaluationOptions& options = {});

// Why `routes` cannot be evaluated with supplies, for validate_routes(): a fire in two routes
// (crews with tanks, batteries or stops are not modelled yet), or a fire named twice in one
// route with no stop between; nullopt when it can.
std::optional<std::string> supplied_routes_problem(const Scenario& s, const Routes& routes);

// The rule a careful pilot flies by, and greedy's (docs/model.md#the-refill-rule): before each
// fire, if the tank cannot put it out on arrival (as far as the UAV alone can tell), or the
// battery could not bring the UAV from that fire to a base, fly first to the nearest refill point
// that fixes it (a base when the battery is short). `route` holds fires only; the result holds
// the same fires, in the same order, with stops between.
Route with_refill_rule(const Scenario& s, int uav, std::span<const int> route);
Routes with_refill_rule(const Scenario& s, const Routes& routes);

// Greedy's rule as a construction (docs/model.md#the-refill-rule): the UAV free earliest takes,
// among the fires no UAV has taken, the one it can put out that adds the least quench time per
// unit of priority (the earlier deadline on a tie), flying straight there or, only where that
// would not put it out or would leave the battery short of a base, after a stop at the refill
// point nearest to it (the nearest base when that is the one that helps); it stops when no fire
// is left that it can put out.
Routes greedy_supplied_routes(const Scenario& s);

}  // namespace garst
