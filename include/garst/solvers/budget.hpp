// What a solve runs under when the user sets no limit, and how a long solve says where it is
// (docs/solvers.md#default-budget): one rule for `garst solve` and Python's `garst.solve`.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "garst/model/scenario.hpp"
#include "garst/schedule/evaluator.hpp"
#include "garst/solvers/solver.hpp"

namespace garst {

// The default budget: 60 s, or n/20 s past 1 200 fires. Small instances stop on their own long
// before it (memetic stops after a run of iterations without a better plan); at n = 2 000 it is
// 100 s, by when memetic is within a fraction of a percent of where an unlimited run ends.
double default_time_limit_s(const Scenario& scenario);

// The time limit a solve takes when the user gives none: the default budget, unless the solver
// takes none (exact) or an evaluation limit is set (a run meant to be reproducible: a clock would
// make its end depend on the machine). nullopt = no limit.
std::optional<double> default_budget_s(const Solver& solver, const Scenario& scenario,
                                       const SolveOptions& options);

// One progress line: "memetic: 12.0 s, best 0 unserved, 1234.5 s quench, gap 3.10 % to the
// bound; <detail>" — the gap only when options.bound is set.
std::string progress_line(std::string_view solver, double elapsed_s, const Scenario& scenario,
                          const Objective& best, const SolveOptions& options,
                          std::string_view detail = {});

}  // namespace garst
