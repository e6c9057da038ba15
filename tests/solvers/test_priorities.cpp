// The solvers with priorities (docs/model.md#priorities, docs/solvers.md#priorities): the
// brute-force optimum under the weighted objective is the oracle; the instances are made so
// that on several of them the weighted optimum leaves more fires unserved than the unweighted
// one, so a solver that counted fires would fail. exact refuses, and the bound says it covers
// unit priorities only.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "garst/solvers/bound.hpp"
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

TEST(PrioritySolvers, ExactRefusesAndTheBoundSaysWhatItCovers) {
  const Scenario s = town_or_two(3);
  Rng rng(1);
  try {
    make_solver("exact")->solve(s, rng, {});
    ADD_FAILURE() << "exact solved a scenario with priorities";
  } catch (const RefusedError& e) {
    EXPECT_NE(std::string(e.what()).find("priority 1"), std::string::npos) << e.what();
  }
  const PlanCertificate c = certify(s, plan_lower_bound(s), evaluate_objective(s, {{0}}));
  EXPECT_EQ(c.method.rfind("none", 0), 0u) << c.method;
  EXPECT_EQ(c.unserved_at_least, 0);
  EXPECT_EQ(c.quench_time_s_at_least, 0);
  // With every priority 1 exact still proves the optimum, the brute force's.
  const Scenario unit = town_or_two(1);
  const Objective proven =
      evaluate_objective(unit, make_solver("exact")->solve(unit, rng, {}).routes);
  EXPECT_TRUE(testing::same_objective(proven, testing::brute_force_optimum(unit)));
}

}  // namespace
}  // namespace garst::priorities_solvers_test
