// What a solve runs under: the stop object every solver asks (SolveBudget: the clock, the
// evaluation limit, the interrupt and the report's flags), the budget when the user sets no
// limit, and how a long solve says where it is (docs/solvers.md#default-budget): one rule for
// `garst solve` and Python's `garst.solve`.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "garst/model/scenario.hpp"
#include "garst/schedule/evaluator.hpp"
#include "garst/solvers/solver.hpp"
#include "garst/util/stopwatch.hpp"

namespace garst {

// The stop conditions of one solve, from its SolveOptions: the clock (the time limit and the
// interrupt) and the count of evaluations against the evaluation limit. Every solver makes one
// and asks it at its own check points (each solver's docs say where); a check that answers
// "stop" is remembered, and record() writes what cut the run into the report, the one place that
// sets stopped_by_time_limit, interrupted and stopped_by_evaluation_limit. A part that only
// reads the clock (the local search, the set DP, another thread) is given clock().
class SolveBudget {
 public:
  explicit SolveBudget(const SolveOptions& options)
      : clock_(options.time_limit_s, options.interrupt), limit_(options.evaluation_limit) {}

  // A check point of the clock: true once the time limit is reached or the interrupt raised.
  bool out_of_time() {
    cut_by_clock_ = cut_by_clock_ || clock_.expired();
    return cut_by_clock_;
  }
  // A part given only clock() stopped on it: as if out_of_time() had said so.
  void mark_out_of_time() { cut_by_clock_ = true; }
  // A check point of the evaluation limit: true when `next` more evaluations would pass it (never
  // without a limit, evaluation_limit 0).
  bool out_of_evaluations(std::int64_t next = 1) {
    cut_by_evaluations_ = cut_by_evaluations_ || (limit_ > 0 && evaluations_ + next > limit_);
    return cut_by_evaluations_;
  }

  void count(std::int64_t evaluations = 1) { evaluations_ += evaluations; }
  std::int64_t evaluations() const { return evaluations_; }
  // How many more evaluations the limit allows once `pending` more are counted (a very large
  // number without a limit).
  std::int64_t evaluations_left(std::int64_t pending = 0) const;

  const Stopwatch& clock() const { return clock_; }
  Stopwatch& clock() { return clock_; }  // for Stopwatch::report_due

  // Sets the report's stopped_by_time_limit, interrupted (a cut by the clock with the interrupt
  // raised) and stopped_by_evaluation_limit; `evaluations` stays the solver's to set, for not
  // every solver counts them.
  void record(SolveReport& report) const;

 private:
  Stopwatch clock_;
  std::int64_t limit_;
  std::int64_t evaluations_ = 0;
  bool cut_by_clock_ = false, cut_by_evaluations_ = false;
};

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
