// The solvers with priorities (docs/model.md#priorities, docs/solvers.md#priorities): the
// brute-force optimum under the weighted objective is the oracle; the instances are made so
// that on several of them the weighted optimum leaves more fires unserved than the unweighted
// one, so a solver that counted fires would fail. exact proves the weighted optimum (more in
// test_exact_priorities.cpp), and the bound says it covers unit priorities only.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "garst/solvers/bound.hpp"
#include "garst/solvers/exact.hpp"
#include "garst/solvers/solver.hpp"
#include "garst/util/error.hpp"
#include "solvers/brute_force.hpp"
#include "support/town_or_two.hpp"

namespace garst::priorities_solvers_test {  // named: the unity build batches solver tests
namespace {

using test::town_or_two;  // support/town_or_two.hpp: one UAV, the town or fires a and b

Routes solve(const Scenario& s, const std::string& solver, std::uint64_t seed = 1) {
  Rng rng(seed);
  SolveOptions options;
  options.evaluation_limit = 20'000;  // a budget that does not depend on the machine
  const SolveResult r = make_solver(solver)->solve(s, rng, options);
  EXPECT_FALSE(validate_routes(s, r.routes).has_value());
  return r.routes;
}

// The fires a plan serves, sorted.
std::vector<int> served(const Scenario& s, const Routes& routes) {
  std::vector<int> out;
  for (const Task& t : evaluate(s, routes).schedule)
    if (t.feasible) out.push_back(t.fire);
  std::sort(out.begin(), out.end());
  return out;
}

TEST(PrioritySolvers, EverySearchingSolverTakesTheTownOnlyWhenItWeighsMoreThanTwoFires) {
  for (const std::string solver : {"memetic", "garst", "random", "greedy"}) {
    EXPECT_EQ(served(town_or_two(1.9), solve(town_or_two(1.9), solver)), (std::vector<int>{1, 2}))
        << solver;
    if (solver == "greedy") continue;  // its rule looks one fire ahead (below)
    EXPECT_EQ(served(town_or_two(2.1), solve(town_or_two(2.1), solver)), (std::vector<int>{0}))
        << solver;
  }
}

TEST(PrioritySolvers, GreedyTakesTheLeastQuenchTimePerUnitOfPriority) {
  // From the start, the town's quench time over its priority against a's: by hand from the
  // evaluator's own task times, the rule's choice is the smaller.
  for (const double p : {1.0, 3.0, 10.0}) {
    const Scenario s = town_or_two(p);
    const double town = evaluate(s, {{0}}).schedule[0].quench_s / p;
    const double a = evaluate(s, {{1}}).schedule[0].quench_s;
    const Routes r = solve(s, "greedy");
    ASSERT_FALSE(r[0].empty());
    EXPECT_EQ(r[0][0], town < a ? 0 : 1) << p;
  }
}

// n = 6 fires, m = 2 UAVs, tight (fast spread); priorities 0.5 to 8, by the seed.
Scenario weighted_instance(std::uint64_t seed) {
  const Scenario base = testing::generated(6, 2, 0.11, seed);
  ScenarioSpec spec = base.spec();
  Rng rng(seed * 7 + 1);
  const double choices[] = {0.5, 1, 1, 2, 3, 8};
  for (FireSpec& f : spec.fires) f.priority = choices[rng.uniform_int(0, 5)];
  return Scenario(spec);
}

TEST(PrioritySolvers, MemeticFindsTheWeightedBruteForceOptimum) {
  int instances = 0, optimal = 0, priorities_matter = 0, with_unserved = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Scenario s = weighted_instance(seed);
    const Objective best = testing::brute_force_optimum(s);
    // The plan memetic makes with every priority 1, scored with the priorities: where it is
    // worse than the optimum, a solver that counted fires would fail.
    ScenarioSpec unit_spec = s.spec();
    for (FireSpec& f : unit_spec.fires) f.priority.reset();
    const Routes counted = solve(Scenario(unit_spec), "memetic", seed);
    with_unserved += best.infeasible > 0;
    priorities_matter += best < evaluate_objective(s, counted);
    const Objective o = evaluate_objective(s, solve(s, "memetic", seed));
    EXPECT_FALSE(o < best) << "better than the optimum, seed " << seed;
    ++instances;
    optimal += testing::same_objective(o, best, 1e-6);
  }
  // The set can tell a solver that counts fires from one that weighs them.
  EXPECT_GE(priorities_matter, 3);
  EXPECT_GE(with_unserved, 15);
  EXPECT_GE(optimal, instances - 1) << optimal << " of " << instances;
  std::printf("memetic optimal on %d of %d; priorities change the optimum on %d\n", optimal,
              instances, priorities_matter);
}

TEST(PrioritySolvers, ExactWeighsTheTownAndTheBoundSaysWhatItCovers) {
  // docs/model.md#priorities by hand: at 1.9 a and b (unserved 1.9 < 2), at 2.1 the town
  // (unserved 2 < 2.1), on both combinations (integer program, if built, and dense tables).
  for (const int combination : {0, 1}) {
    ExactLimits limits;
    limits.combination = combination;
    Rng rng(1);
    const Scenario light = town_or_two(1.9), heavy = town_or_two(2.1);
    const SolveResult a = ExactSolver(limits).solve(light, rng, {});
    EXPECT_EQ(served(light, a.routes), (std::vector<int>{1, 2})) << combination;
    EXPECT_TRUE(a.report.proven_optimal.value());
    EXPECT_DOUBLE_EQ(a.report.extra.at("unserved_priority").get<double>(), 1.9);
    const SolveResult b = ExactSolver(limits).solve(heavy, rng, {});
    EXPECT_EQ(served(heavy, b.routes), (std::vector<int>{0})) << combination;
    EXPECT_DOUBLE_EQ(b.report.extra.at("unserved_priority").get<double>(), 2.0);
    // At 2 the weights tie: the quench time decides, as between the two plans by hand.
    const Scenario tie = town_or_two(2.0);
    const Objective town = evaluate_objective(tie, {{0}}), two = evaluate_objective(tie, {{1, 2}});
    ASSERT_EQ(town.unserved_weight, two.unserved_weight);
    const Objective got = evaluate_objective(tie, ExactSolver(limits).solve(tie, rng, {}).routes);
    EXPECT_TRUE(testing::same_objective(got, std::min(town, two))) << combination;
    EXPECT_TRUE(testing::same_objective(got, testing::brute_force_optimum(tie))) << combination;
  }
  const Scenario s = town_or_two(3);
  const PlanCertificate c = certify(s, plan_lower_bound(s), evaluate_objective(s, {{0}}));
  EXPECT_EQ(c.method.rfind("none", 0), 0u) << c.method;
  EXPECT_EQ(c.unserved_at_least, 0);
  EXPECT_EQ(c.quench_time_s_at_least, 0);
}

}  // namespace
}  // namespace garst::priorities_solvers_test
