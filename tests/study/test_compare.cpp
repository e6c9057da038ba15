// `garst compare`: the best known value of each instance is the brute-force optimum when exact
// runs, gaps and hits follow from it, every run's plan re-evaluates to its metrics, the rows are
// the means of their runs, and the CPU time is recorded.
#include <gtest/gtest.h>

#include <cmath>

#include "../solvers/brute_force.hpp"
#include "garst/schedule/evaluator.hpp"
#include "garst/solvers/solver.hpp"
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

// The solver seed of instance k, drawn the documented way (one child seed per instance from
// Rng(seed ^ 0x5eed5eed)), independently of compare's code.
std::vector<std::uint64_t> solver_seeds(const CompareOptions& o) {
  std::vector<std::uint64_t> seeds;
  Rng rng(o.seed ^ 0x5eed5eedULL);
  for (int k = 0; k < o.instances; ++k) seeds.push_back(rng.child_seed());
  return seeds;
}

// Streaming (instances built when their first run starts, dropped after their last) changes
// nothing a run computes: every run equals the same solver solving the same instance, drawn and
// solved here one at a time outside compare, with any number of threads per solve.
TEST(Compare, StreamedInstancesGiveTheRunsOfInstancesSolvedOneAtATime) {
  CompareOptions o = tiny_comparison();
  o.instances = 12;
  o.solvers = {"garst", "greedy", "random"};
  const std::vector<Scenario> scenarios = redraw_instances(o);
  const std::vector<std::uint64_t> seeds = solver_seeds(o);
  for (const int threads : {1, 3}) {
    o.solve.threads = threads;
    const CompareResult r = run_comparison(o);
    ASSERT_EQ(r.runs.size(), scenarios.size() * o.solvers.size());
    for (std::size_t i = 0; i < r.runs.size(); ++i) {
      const CompareRun& run = r.runs[i];
      const int k = static_cast<int>(i / o.solvers.size());
      ASSERT_EQ(run.instance, k);
      ASSERT_EQ(run.solver, o.solvers[i % o.solvers.size()]);
      EXPECT_EQ(run.seed, seeds[k]);
      Rng rng(seeds[k]);
      SolveOptions solve;
      solve.threads = threads;
      const SolveResult alone = make_solver(run.solver, {})->solve(scenarios[k], rng, solve);
      EXPECT_EQ(run.routes, alone.routes) << "instance " << k << ", " << run.solver;
      const Metrics m = evaluate(scenarios[k], alone.routes).metrics;
      EXPECT_EQ(run.metrics.infeasible, m.infeasible);
      EXPECT_EQ(run.metrics.total_quench_time_s, m.total_quench_time_s);
    }
    // One run at a time in this process: one instance held at a time, of the 12.
    EXPECT_EQ(r.instances_held_at_most, 1) << threads << " threads";
  }
}

// Memory follows the runs in progress, not the instances: 200 instances (dynamic ones, and
// given ones) are never held more than one at a time.
TEST(Compare, HoldsOneInstanceAtATimeWhateverTheirNumber) {
  CompareOptions o;
  o.generator.fires = 4;
  o.generator.uavs = 2;
  o.instances = 200;
  o.solvers = {"greedy", "random"};
  o.solver_options["random"] = {{"evaluations", 5}};
  EXPECT_EQ(run_comparison(o).instances_held_at_most, 1);
  o.dynamic = DynamicOptions{};
  EXPECT_EQ(run_comparison(o).instances_held_at_most, 1);
  o.dynamic.reset();
  for (const Scenario& s : redraw_instances(o)) o.scenarios.push_back({"given", s.spec()});
  const CompareResult given = run_comparison(o);
  EXPECT_EQ(given.runs.size(), 400U);
  EXPECT_EQ(given.instances_held_at_most, 1);
}

// A solver that refuses every instance leaves no run that ran: the best known is then more
// infeasible fires than the instance has (its fire count read without building it).
TEST(Compare, AnInstanceNoRunSolvedHasABestKnownBeyondItsFires) {
  CompareOptions o;
  o.generator.fires = 30;  // beyond exact's reach: it refuses
  o.generator.uavs = 2;
  o.instances = 3;
  o.solvers = {"exact"};
  const CompareResult r = run_comparison(o);
  ASSERT_EQ(r.best_known.size(), 3U);
  for (const Objective& best : r.best_known) EXPECT_EQ(best.infeasible, 31);
  for (const CompareRun& run : r.runs) EXPECT_FALSE(run.ran);
}

}  // namespace
}  // namespace garst
