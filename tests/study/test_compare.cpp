// `garst compare`: the best known value of each instance is the brute-force optimum when exact
// runs, gaps and hits follow from it, every run's plan re-evaluates to its metrics, the rows are
// the means of their runs, and the CPU time is recorded.
#include <gtest/gtest.h>

#include <cmath>

#include "../solvers/brute_force.hpp"
#include "garst/schedule/evaluator.hpp"
#include "garst/study/compare.hpp"

namespace garst {
namespace {

CompareOptions tiny_comparison() {
  CompareOptions o;
  o.generator.fires = 6;
  o.generator.uavs = 2;
  o.instances = 4;
  o.seed = 7;
  o.solvers = {"exact", "greedy", "random"};
  return o;
}

// The instances compare generates, redrawn here the documented way (one child seed per
// instance from Rng(seed)), so the oracle does not reuse compare's own loading code.
std::vector<Scenario> redraw_instances(const CompareOptions& o) {
  std::vector<Scenario> out;
  Rng rng(o.seed);
  for (int k = 0; k < o.instances; ++k) {
    Rng instance_rng(rng.child_seed());
    out.emplace_back(generate_scenario(o.generator, instance_rng));
  }
  return out;
}

TEST(Compare, BestKnownIsTheBruteForceOptimumAndGapsFollow) {
  const CompareOptions o = tiny_comparison();
  const CompareResult r = run_comparison(o);
  const std::vector<Scenario> scenarios = redraw_instances(o);
  ASSERT_EQ(r.best_known.size(), scenarios.size());
  ASSERT_EQ(r.runs.size(), scenarios.size() * o.solvers.size());
  for (std::size_t k = 0; k < scenarios.size(); ++k) {
    const Objective optimum = testing::brute_force_optimum(scenarios[k]);
    EXPECT_EQ(r.best_known[k].infeasible, optimum.infeasible) << "instance " << k;
    EXPECT_NEAR(r.best_known[k].total_quench, optimum.total_quench,
                1e-9 * (1 + optimum.total_quench));
    EXPECT_TRUE(r.best_proven[k]);
  }
  for (const CompareRun& run : r.runs) {
    ASSERT_TRUE(run.ran);
    // The plan re-evaluates to the recorded metrics (independent of compare's bookkeeping).
    const Metrics m = evaluate(scenarios[run.instance], run.routes).metrics;
    EXPECT_EQ(m.infeasible, run.metrics.infeasible);
    EXPECT_EQ(m.total_quench_time_s, run.metrics.total_quench_time_s);
    EXPECT_GE(run.cpu_s, 0.0);
    const Objective best = r.best_known[run.instance];
    const double gap = gap_pct(run.objective(), best);
    if (run.objective().infeasible != best.infeasible)
      EXPECT_TRUE(std::isnan(gap));
    else
      EXPECT_GE(gap, -1e-7);  // nobody beats a proven optimum
  }
}

TEST(Compare, RowsAreTheMeansOfTheirRuns) {
  const CompareResult r = run_comparison(tiny_comparison());
  ASSERT_EQ(r.rows.size(), 3u);
  for (const CompareRow& row : r.rows) {
    int ran = 0, successes = 0, hits = 0;
    double infeasible = 0, quench = 0;
    for (const CompareRun& run : r.runs) {
      if (run.solver != row.solver) continue;
      ++ran;
      successes += run.metrics.success;
      infeasible += run.metrics.infeasible;
      quench += run.metrics.total_quench_time_s;
      const Objective best = r.best_known[run.instance];
      hits += run.objective().infeasible == best.infeasible &&
              run.objective().total_quench <= best.total_quench * (1 + 1e-9);
    }
    EXPECT_EQ(row.ran, ran) << row.solver;
    EXPECT_EQ(row.successes, successes) << row.solver;
    EXPECT_DOUBLE_EQ(row.mean_infeasible, infeasible / ran) << row.solver;
    EXPECT_DOUBLE_EQ(row.mean_quench_s, quench / ran) << row.solver;
    EXPECT_EQ(row.best_hits, hits) << row.solver;
    EXPECT_GE(row.median_cpu_s, 0.0);
  }
  EXPECT_EQ(r.rows[0].best_hits, 4);  // exact hits its own proven optimum everywhere
}

}  // namespace
}  // namespace garst
