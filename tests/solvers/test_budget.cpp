// The stop object of every solve (SolveBudget: each check and the report flag it sets), the
// default budget of `solve` and the progress line (docs/solvers.md#default-budget): the
// budget's values by hand, the solvers it does not apply to, and progress lines whose gap is
// recomputed here from the bound, not taken from certify().
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "garst/solvers/bound.hpp"
#include "garst/solvers/budget.hpp"
#include "garst/solvers/garst_ga.hpp"
#include "garst/solvers/memetic.hpp"
#include "solvers/brute_force.hpp"

namespace garst {
namespace {

SolveReport recorded(const SolveBudget& budget) {
  SolveReport report;
  budget.record(report);
  return report;
}

TEST(SolveBudget, WithoutLimitsNothingStopsTheRun) {
  SolveBudget budget{SolveOptions{}};
  budget.count(1'000'000);
  EXPECT_FALSE(budget.out_of_time());
  EXPECT_FALSE(budget.out_of_evaluations());
  EXPECT_FALSE(budget.out_of_evaluations(std::numeric_limits<std::int32_t>::max()));
  EXPECT_EQ(budget.evaluations(), 1'000'000);
  EXPECT_EQ(budget.evaluations_left(), std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(recorded(budget), SolveReport{});
}

TEST(SolveBudget, TheTimeLimitSetsStoppedByTimeLimitOnceACheckSaysSo) {
  SolveOptions options;
  options.time_limit_s = 0;
  SolveBudget budget(options);
  EXPECT_TRUE(budget.clock().expired());
  // Reading the clock is not a check point: no flag until a check says stop.
  EXPECT_EQ(recorded(budget), SolveReport{});
  EXPECT_TRUE(budget.out_of_time());
  const SolveReport report = recorded(budget);
  EXPECT_TRUE(report.stopped_by_time_limit);
  EXPECT_FALSE(report.interrupted);
  EXPECT_FALSE(report.stopped_by_evaluation_limit);
}

TEST(SolveBudget, TheInterruptSetsInterruptedAndNotTheTimeLimit) {
  const std::atomic<bool> raised{true};
  SolveOptions options;
  options.interrupt = &raised;
  SolveBudget budget(options);
  EXPECT_TRUE(budget.out_of_time());
  const SolveReport report = recorded(budget);
  EXPECT_TRUE(report.interrupted);
  EXPECT_FALSE(report.stopped_by_time_limit);
  EXPECT_FALSE(report.stopped_by_evaluation_limit);
  // A lowered flag and no limit: the clock never expires.
  const std::atomic<bool> lowered{false};
  options.interrupt = &lowered;
  SolveBudget calm(options);
  EXPECT_FALSE(calm.out_of_time());
  EXPECT_EQ(recorded(calm), SolveReport{});
}

TEST(SolveBudget, AClockCutSeenByAnotherPartIsRecordedAsOne) {
  SolveBudget budget{SolveOptions{}};
  budget.mark_out_of_time();  // e.g. the set DP threw on budget.clock()
  EXPECT_TRUE(recorded(budget).stopped_by_time_limit);
}

TEST(SolveBudget, TheEvaluationLimitStopsWhenTheNextEvaluationsWouldPassIt) {
  SolveOptions options;
  options.evaluation_limit = 10;
  SolveBudget budget(options);
  budget.count(7);
  EXPECT_EQ(budget.evaluations_left(), 3);
  EXPECT_EQ(budget.evaluations_left(2), 1);
  EXPECT_EQ(budget.evaluations_left(5), 0);    // never below zero
  EXPECT_FALSE(budget.out_of_evaluations(3));  // 7 + 3 = 10: at the limit, not past it
  EXPECT_EQ(recorded(budget), SolveReport{});
  budget.count(2);
  EXPECT_FALSE(budget.out_of_evaluations());  // 9 + 1
  budget.count();
  EXPECT_EQ(budget.evaluations_left(), 0);
  EXPECT_TRUE(budget.out_of_evaluations());  // 10 + 1
  const SolveReport report = recorded(budget);
  EXPECT_TRUE(report.stopped_by_evaluation_limit);
  EXPECT_FALSE(report.stopped_by_time_limit);
  EXPECT_FALSE(report.interrupted);
  EXPECT_FALSE(report.evaluations.has_value());  // the count is the solver's to report
}

TEST(SolveBudget, ARoundThatWouldPassTheLimitIsRefusedBeforeItsStart) {
  SolveOptions options;
  options.evaluation_limit = 12;
  SolveBudget budget(options);  // cbba: 5 bundle builds a round
  EXPECT_FALSE(budget.out_of_evaluations(5));
  budget.count(5);
  EXPECT_FALSE(budget.out_of_evaluations(5));
  budget.count(5);
  EXPECT_TRUE(budget.out_of_evaluations(5));  // 10 + 5 > 12
  EXPECT_TRUE(recorded(budget).stopped_by_evaluation_limit);
}

TEST(DefaultBudget, IsSixtySecondsOrATwentiethOfASecondPerFire) {
  EXPECT_EQ(default_time_limit_s(testing::generated(25, 5, 0.07, 1)), 60.0);
  EXPECT_EQ(default_time_limit_s(testing::generated(1200, 240, 0.07, 1)), 60.0);
  EXPECT_EQ(default_time_limit_s(testing::generated(2000, 400, 0.07, 1)), 100.0);
}

TEST(DefaultBudget, SearchingSolversTakeItExactAndEvaluationLimitsDoNot) {
  const Scenario s = testing::generated(10, 2, 0.07, 1);
  for (const char* name : {"memetic", "garst", "cbba", "random", "greedy"})
    EXPECT_EQ(default_budget_s(*make_solver(name), s, {}), 60.0) << name;
  EXPECT_EQ(default_budget_s(*make_solver("exact"), s, {}), std::nullopt);
  SolveOptions counted;
  counted.evaluation_limit = 1000;
  EXPECT_EQ(default_budget_s(*make_solver("memetic"), s, counted), std::nullopt);
}

struct ProgressPoint {
  double elapsed_s = 0, quench = 0, gap_pct = 0;
  int unserved = 0;
};

ProgressPoint parse_line(const std::string& line, const char* solver) {
  ProgressPoint p;
  const std::string format =
      std::string(solver) + ": %lf s, best %d unserved, %lf s quench, gap %lf %% to the bound";
  EXPECT_EQ(
      std::sscanf(line.c_str(), format.c_str(), &p.elapsed_s, &p.unserved, &p.quench, &p.gap_pct),
      4)
      << line;
  return p;
}

// The gap as docs/bound.md defines it, from the bound's table: (plan − bound) / plan.
double gap_by_hand_pct(const Scenario& s, const PlanBound& bound, int unserved, double quench) {
  return 100 * (quench - bound.quench_for(s.num_fires() - unserved)) / quench;
}

TEST(ProgressLine, GivesTheBestPlanAndItsGapToTheBound) {
  const Scenario s = testing::generated(12, 2, 0.09, 3);
  const PlanBound bound = plan_lower_bound(s);
  SolveOptions options;
  options.bound = &bound;
  const int unserved = bound.unserved_at_least;
  const double quench = 2 * bound.quench_for(s.num_fires() - unserved);  // a plan twice the bound
  const ProgressPoint p =
      parse_line(progress_line("memetic", 3.25, s, {unserved * kPriorityUnit, unserved, quench},
                               options, "iteration 7"),
                 "memetic");
  EXPECT_NEAR(p.elapsed_s, 3.25, 0.05);
  EXPECT_EQ(p.unserved, unserved);
  EXPECT_NEAR(p.quench, quench, 0.05);
  EXPECT_NEAR(p.gap_pct, 50.0, 0.005);
  // Without a bound the line has no gap.
  const std::string plain = progress_line("memetic", 1, s, {0, 10}, {}, "x");
  EXPECT_EQ(plain.find("gap"), std::string::npos) << plain;
}

// Long runs print such lines as they go: each one's gap is the bound's for the plan it names,
// the best only gets better, and the plan returned is at least as good as the last line's.
template <class SolverT, class Params>
void check_progress_lines(const char* solver, Params params, const Scenario& s) {
  const PlanBound bound = plan_lower_bound(s);
  std::vector<std::string> lines;
  SolveOptions options;
  options.bound = &bound;
  options.progress = [&](const std::string& line) { lines.push_back(line); };
  Rng rng(5);
  const SolveResult r = SolverT(params).solve(s, rng, options);
  ASSERT_GE(lines.size(), 2u) << solver;
  ProgressPoint previous{0, 1e300, 0, s.num_fires()};
  for (const std::string& line : lines) {
    const ProgressPoint p = parse_line(line, solver);
    EXPECT_NEAR(p.gap_pct, gap_by_hand_pct(s, bound, p.unserved, p.quench), 0.01) << line;
    EXPECT_GE(p.elapsed_s, previous.elapsed_s) << line;
    EXPECT_TRUE(p.unserved < previous.unserved ||
                (p.unserved == previous.unserved && p.quench <= previous.quench + 0.05))
        << line;
    previous = p;
  }
  const Objective final = evaluate_objective(s, r.routes);
  EXPECT_TRUE(
      final.infeasible < previous.unserved ||
      (final.infeasible == previous.unserved && final.total_quench <= previous.quench + 0.05))
      << solver;
}

TEST(ProgressLine, MemeticAndTheGaReportElapsedTimeBestAndGap) {
  const Scenario s = testing::generated(20, 3, 0.07, 2);
  MemeticParams memetic;
  memetic.progress_every_s = 0;  // a line at every report point
  memetic.max_iterations = 200;
  check_progress_lines<MemeticSolver>("memetic", memetic, s);
  GarstParams ga;
  ga.generations = 20;
  ga.progress_every_s = 0;
  check_progress_lines<GarstSolver>("garst", ga, s);
}

}  // namespace
}  // namespace garst
