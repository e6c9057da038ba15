// The Monte-Carlo study: the same result for any thread count, rows that are the means of their
// runs, and every run redoable alone from its seeds.
#include <gtest/gtest.h>

#include <set>

#include "garst/schedule/evaluator.hpp"
#include "garst/study/montecarlo.hpp"

namespace garst {
namespace {

MonteCarloOptions small_study(int threads) {
  MonteCarloOptions o;
  o.fires = {6, 9};
  o.generator.uavs = 3;
  o.runs = 5;
  o.seed = 11;
  o.solver = "garst";
  o.threads = threads;
  return o;
}

void expect_same_metrics(const Metrics& a, const Metrics& b, const std::string& where) {
  EXPECT_EQ(a.success, b.success) << where;
  EXPECT_EQ(a.infeasible, b.infeasible) << where;
  EXPECT_EQ(a.total_quench_time_s, b.total_quench_time_s) << where;
  EXPECT_EQ(a.completion_time_s, b.completion_time_s) << where;
  EXPECT_EQ(a.mean_fer, b.mean_fer) << where;
  EXPECT_EQ(a.J, b.J) << where;
}

TEST(MonteCarlo, SameResultForOneAndTwoThreads) {
  const MonteCarloResult one = run_montecarlo(small_study(1)), two = run_montecarlo(small_study(2));
  ASSERT_EQ(one.runs.size(), 10u);
  ASSERT_EQ(two.runs.size(), one.runs.size());
  for (std::size_t k = 0; k < one.runs.size(); ++k) {
    const MonteCarloRun &a = one.runs[k], &b = two.runs[k];
    const std::string where = "run index " + std::to_string(k);
    EXPECT_EQ(a.fires, b.fires) << where;
    EXPECT_EQ(a.run, b.run) << where;
    EXPECT_EQ(a.layout_seed, b.layout_seed) << where;
    EXPECT_EQ(a.scenario_seed, b.scenario_seed) << where;
    EXPECT_EQ(a.solver_seed, b.solver_seed) << where;
    expect_same_metrics(a.metrics, b.metrics, where);
    EXPECT_EQ(a.report, b.report) << where;
  }
  ASSERT_EQ(one.rows.size(), two.rows.size());
  for (std::size_t k = 0; k < one.rows.size(); ++k) {
    EXPECT_EQ(one.rows[k].mean_quench_min, two.rows[k].mean_quench_min);
    EXPECT_EQ(one.rows[k].table1, two.rows[k].table1);
  }
}

TEST(MonteCarlo, RunsAreOrderedAndSeedsDistinct) {
  const MonteCarloResult r = run_montecarlo(small_study(2));
  std::set<std::uint64_t> scenario_seeds, solver_seeds;
  for (std::size_t k = 0; k < r.runs.size(); ++k) {
    EXPECT_EQ(r.runs[k].fires, k < 5 ? 6 : 9);  // n-major
    EXPECT_EQ(r.runs[k].run, static_cast<int>(k % 5));
    EXPECT_EQ(r.runs[k].layout_seed, r.runs[k < 5 ? 0 : 5].layout_seed);  // one layout per n
    scenario_seeds.insert(r.runs[k].scenario_seed);
    solver_seeds.insert(r.runs[k].solver_seed);
  }
  EXPECT_NE(r.runs[0].layout_seed, r.runs[5].layout_seed);
  EXPECT_EQ(scenario_seeds.size(), 10u);
  EXPECT_EQ(solver_seeds.size(), 10u);
}

// Each row is the plain mean of its runs (success in %, times in minutes), summed here apart.
TEST(MonteCarlo, RowsAreTheMeansOfTheirRuns) {
  const MonteCarloResult r = run_montecarlo(small_study(1));
  ASSERT_EQ(r.rows.size(), 2u);
  for (const MonteCarloRow& row : r.rows) {
    double success = 0, completion_s = 0, quench_s = 0, fer = 0, infeasible = 0;
    int count = 0;
    for (const MonteCarloRun& run : r.runs) {
      if (run.fires != row.fires) continue;
      ++count;
      success += run.metrics.success ? 1 : 0;
      completion_s += run.metrics.completion_time_s;
      quench_s += run.metrics.total_quench_time_s;
      fer += run.metrics.mean_fer;
      infeasible += run.metrics.infeasible;
    }
    ASSERT_EQ(count, 5);
    EXPECT_EQ(row.runs, 5);
    EXPECT_EQ(row.uavs, 3);
    EXPECT_NEAR(row.success_rate, 100.0 * success / 5, 1e-9);
    EXPECT_NEAR(row.mean_completion_min, completion_s / 5 / 60, 1e-9);
    EXPECT_NEAR(row.mean_quench_min, quench_s / 5 / 60, 1e-9);
    EXPECT_NEAR(row.mean_fer, fer / 5, 1e-12);
    EXPECT_NEAR(row.mean_infeasible, infeasible / 5, 1e-12);
    EXPECT_GT(row.mean_quench_min, 0);
  }
}

// Table I comes from run 0 of each n: the garst solver's initial and final population J, in
// minutes.
TEST(MonteCarlo, TableOneIsRunZeroOfEachN) {
  const MonteCarloResult r = run_montecarlo(small_study(1));
  for (std::size_t k = 0; k < r.rows.size(); ++k) {
    const MonteCarloRun& run0 = r.runs[k * 5];
    ASSERT_EQ(run0.run, 0);
    const auto& t1 = r.rows[k].table1;
    ASSERT_TRUE(t1.has_value());
    EXPECT_DOUBLE_EQ(t1->J0_best_min, run0.report.initial_population->best_J / 60);
    EXPECT_DOUBLE_EQ(t1->JN_mean_min, run0.report.final_population->mean_J / 60);
    EXPECT_EQ(t1->final_feasible, run0.report.final_population->feasible);
    // The GA keeps its elites, so the final best is never worse than the initial best.
    EXPECT_LE(t1->JN_best_min, t1->J0_best_min);
  }
}

TEST(MonteCarlo, AnyRunCanBeRedoneAloneFromItsSeeds) {
  const MonteCarloOptions o = small_study(2);
  const MonteCarloResult r = run_montecarlo(o);
  for (std::size_t k : {std::size_t{0}, std::size_t{3}, std::size_t{7}}) {
    const MonteCarloRun& run = r.runs[k];
    const Scenario scenario(montecarlo_scenario(o, run.fires, run.layout_seed, run.scenario_seed));
    ASSERT_EQ(static_cast<int>(scenario.spec().fires.size()), run.fires);
    Rng rng(run.solver_seed);
    const SolveResult alone = make_solver(o.solver)->solve(scenario, rng, SolveOptions{});
    expect_same_metrics(evaluate(scenario, alone.routes).metrics, run.metrics,
                        "run index " + std::to_string(k));
  }
}

// The protocol: the fire locations stay, the radii and the UAV starts change from run to run.
TEST(MonteCarlo, RunsShareFireLocationsButNotRadiiOrStarts) {
  const MonteCarloOptions o = small_study(1);
  const MonteCarloResult r = run_montecarlo(o);
  const ScenarioSpec a = montecarlo_scenario(o, 9, r.runs[5].layout_seed, r.runs[5].scenario_seed);
  const ScenarioSpec b = montecarlo_scenario(o, 9, r.runs[6].layout_seed, r.runs[6].scenario_seed);
  ASSERT_EQ(a.fires.size(), 9u);
  bool radius_differs = false, start_differs = false;
  for (std::size_t j = 0; j < a.fires.size(); ++j) {
    EXPECT_EQ(a.fires[j].x, b.fires[j].x);
    EXPECT_EQ(a.fires[j].y, b.fires[j].y);
    EXPECT_EQ(a.fires[j].x, r.layouts[1].fires[j].x);
    radius_differs = radius_differs || a.fires[j].initial_area != b.fires[j].initial_area;
  }
  for (std::size_t i = 0; i < a.uavs.size(); ++i)
    start_differs = start_differs || a.uavs[i].x != b.uavs[i].x;
  EXPECT_TRUE(radius_differs);
  EXPECT_TRUE(start_differs);
}

}  // namespace
}  // namespace garst
