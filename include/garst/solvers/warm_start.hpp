// What every solver shares about a warm start (SolveOptions::initial_routes) and the evaluation
// budget (SolveOptions::evaluation_limit): where the initial plan enters, checked; where it
// leaves, as the floor of the result; and when the budget is spent. One place, not six copies.
#pragma once

#include <cstdint>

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

// True once `evaluations` plans have spent the budget; never without a limit (0).
inline bool evaluation_budget_spent(const SolveOptions& options, std::int64_t evaluations) {
  return options.evaluation_limit > 0 && evaluations >= options.evaluation_limit;
}

// How many more plans the budget allows (a very large number without a limit).
std::int64_t evaluations_left(const SolveOptions& options, std::int64_t evaluations);

}  // namespace garst
