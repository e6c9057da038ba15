// What every solver shares about a warm start (SolveOptions::initial_routes): where the initial
// plan enters, checked; and where it leaves, as the floor of the result. One place, not six
// copies. (The evaluation budget is SolveBudget's, solvers/budget.hpp.)
#pragma once

#include "garst/solvers/solver.hpp"

namespace garst {

// The initial plan of `options` after checking it against `scenario` (validate_routes); nullptr
// for a cold start. An invalid plan is a programming error, not bad input (the CLI checks a
// user's file itself, with a message naming it): std::invalid_argument.
const Routes* checked_initial_routes(const Scenario& scenario, const SolveOptions& options);

// Replaces `result.routes` by the initial plan when that is strictly better by Objective (under
// options.evaluation.policy), so that no solver returns a plan worse than its warm start. Does
// nothing on a cold start. Checks the initial plan as checked_initial_routes does.
void keep_initial_if_better(const Scenario& scenario, const SolveOptions& options,
                            SolveResult& result);

}  // namespace garst
