// Crews (docs/model.md#crews): a fire in several routes is put out by the UAVs of those routes
// together, their quench rates adding. The routes are then no longer independent (a UAV waits
// at a fire for the rest of its crew, and leaves when the fire is out), so a plan with crews is
// simulated as a whole, in time order, here; a plan without is the per-route evaluation of
// evaluator.hpp, unchanged. evaluate() and evaluate_objective() choose between the two.
#pragma once

#include <optional>
#include <string>

#include "garst/schedule/evaluator.hpp"

namespace garst {

// Whether some fire is in two or more routes of `routes` (valid for `s`).
bool has_crews(const Scenario& s, const Routes& routes);

// The plan with crews simulated: schedule, legs, metrics and per-fire outcomes. Throws
// InputError when members wait on each other in a loop (crew_deadlock()).
Evaluation evaluate_crews(const Scenario& s, const Routes& routes,
                          const EvaluationOptions& options = {});

// The score of a plan whose members wait on each other: it has no schedule, and scores worse
// than any plan that has one (more than every fire unserved, infinite quench time).
inline Objective deadlocked_objective(const Scenario& s) {
  return {s.total_weight() + kPriorityUnit, s.num_fires() + 1, INFINITY};
}

// Its objective only, for the search (deadlocked_objective() for a deadlock).
Objective crew_objective(const Scenario& s, const Routes& routes,
                         InfeasiblePolicy policy = InfeasiblePolicy::skip);

// "uav-1 waits at fire-3 for uav-2, which waits at fire-5 for uav-1" when members of the plan's
// crews wait on each other in a loop (each holding a fire too large for the part of its crew
// present, and nobody else coming); nullopt when the plan runs to its end.
std::optional<std::string> crew_deadlock(const Scenario& s, const Routes& routes,
                                         InfeasiblePolicy policy = InfeasiblePolicy::skip);

// Completes e.fires for any plan: when it is empty (a plan of single-UAV tasks), the crew, first
// spray and out time of each fire from its one task; then, for every unserved fire, its smallest
// team and the reason.
void describe_fires(const Scenario& s, const Routes& routes, Evaluation& e);

}  // namespace garst
