// Solver "garst": reproducibility, never worse than its greedy seed, the optimum of tiny cases
// against brute force, the history's shape, the time limit, and a fixed-seed regression.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "garst/model/generator.hpp"
#include "garst/solvers/chromosome.hpp"
#include "garst/solvers/garst_ga.hpp"
#include "garst/solvers/greedy.hpp"
#include "solvers/brute_force.hpp"

namespace garst {
namespace {

using testing::brute_force_optimum;
using testing::generated;
using testing::same_objective;

SolveResult solve_garst(const Scenario& s, std::uint64_t seed, GarstParams params = {},
                        SolveOptions options = {}) {
  Rng rng(seed);
  return GarstSolver(params).solve(s, rng, options);
}

// Registered and listed; where in the list is no contract (the default solver is memetic).
TEST(GarstGa, IsRegistered) {
  const std::vector<std::string> names = solver_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "garst"), names.end());
  EXPECT_EQ(make_solver("garst")->name(), "garst");
}

TEST(GarstGa, SameSeedGivesTheSameResult) {
  const Scenario s = generated(20, 5, 0.1, 11);
  const SolveResult a = solve_garst(s, 5), b = solve_garst(s, 5);
  EXPECT_EQ(a.routes, b.routes);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t k = 0; k < a.history.size(); ++k) {
    EXPECT_EQ(a.history[k].best_J, b.history[k].best_J);
    EXPECT_EQ(a.history[k].mean_J, b.history[k].mean_J);
    EXPECT_EQ(a.history[k].feasible, b.history[k].feasible);
    EXPECT_EQ(a.history[k].population, b.history[k].population);
  }
  EXPECT_EQ(a.report, b.report);
}

// The greedy seed is in generation 0 and the best chromosome ever seen is returned, so garst
// can never lose to its seed. (It can, in principle, lose to greedy's own routes: when n >= m and
// greedy leaves a UAV idle, to_chromosome gives that UAV a fire, which may then be missed; in
// 2 of 2400 random instances the seed was worse than greedy, and the GA still beat greedy there.)
TEST(GarstGa, NeverWorseThanTheGreedySeed) {
  int cases = 0;
  for (int n : {3, 5, 8, 15, 25})
    for (int m : {1, 3, 5})
      for (double spread : {0.07, 0.12, 0.2}) {
        const Scenario s = generated(n, m, spread, 100 + cases);
        const Chromosome seed = to_chromosome(greedy_routes(s), n);
        const Objective seeded = evaluate_objective(s, seed.order, seed.counts);
        const SolveResult r = solve_garst(s, cases++);
        ASSERT_FALSE(validate_routes(s, r.routes));
        const Objective garst = evaluate_objective(s, r.routes);
        EXPECT_FALSE(seeded < garst) << "n=" << n << " m=" << m << " spread=" << spread;
      }
}

// Tiny instances (n ≤ 6, m ≤ 2) against brute force over every assignment and order. The GA
// only ever scores real plans, so it can never beat the optimum; 50 generations on spaces this
// small should find it nearly always. Spread rates up to 0.2 m/s make deadlines bind (at
// 0.15 m/s, T_d is about 40 s against flights of up to 70 s).
TEST(GarstGa, FindsTheBruteForceOptimumOnTinyInstances) {
  const int instances = 50;
  int optimal = 0;
  for (int k = 0; k < instances; ++k) {
    const int n = 1 + k % 6, m = 1 + (k / 6) % 2;
    const double spread = (k % 3 == 0) ? 0.07 : (k % 3 == 1 ? 0.12 : 0.2);
    const Scenario s = generated(n, m, spread, 1000 + k);
    const Objective best = brute_force_optimum(s);
    const Objective garst = evaluate_objective(s, solve_garst(s, k).routes);
    EXPECT_FALSE(garst < best && !same_objective(garst, best))
        << "beat brute force on instance " << k;
    optimal += same_objective(garst, best) ? 1 : 0;
  }
  EXPECT_GE(optimal, instances * 9 / 10);
}

TEST(GarstGa, HistoryHasOneRowPerGenerationAndBestJNeverRises) {
  const Scenario s = generated(25, 5, 0.07, 3);
  GarstParams params;
  const SolveResult r = solve_garst(s, 1, params);
  ASSERT_EQ(static_cast<int>(r.history.size()), params.generations + 1);
  EXPECT_EQ(r.history.front().population, params.population);
  for (std::size_t k = 0; k < r.history.size(); ++k) {
    EXPECT_EQ(r.history[k].generation, static_cast<int>(k));
    EXPECT_LE(r.history[k].best_J, r.history[k].mean_J);
    // At most the elites plus two children for each of the C(10, 2) pairs of parents.
    EXPECT_LE(r.history[k].population, params.elites + params.population * (params.population - 1));
    if (k > 0) {
      EXPECT_LE(r.history[k].best_J, r.history[k - 1].best_J) << k;
    }
  }
  EXPECT_EQ(r.report.iterations, params.generations);
  EXPECT_EQ(r.report.initial_population->best_J, r.history.front().best_J);
  EXPECT_EQ(r.report.final_population->mean_J, r.history.back().mean_J);
  // Every generation scores at least the parents' children that crossed: with 45 pairs crossing
  // at p = 0.8, far more than the 10 initial chromosomes.
  EXPECT_GT(r.report.evaluations.value(), params.population + params.generations);
  // The returned plan is at least as good as the last generation's best by J.
  EXPECT_LE(evaluate_objective(s, r.routes).J(1e6), r.history.back().best_J * (1 + 1e-12));
}

TEST(GarstGa, TimeLimitStopsBetweenGenerations) {
  const Scenario s = generated(15, 5, 0.07, 4);
  SolveOptions options;
  options.time_limit_s = 0;
  const SolveResult r = solve_garst(s, 1, {}, options);
  EXPECT_EQ(r.history.size(), 1u);  // generation 0 only
  EXPECT_EQ(r.report.iterations, 0);
  EXPECT_TRUE(r.report.stopped_by_time_limit);
  EXPECT_FALSE(validate_routes(s, r.routes));
}

TEST(GarstGa, HandlesFewerFiresThanUavsAndEmptyScenarios) {
  for (int n : {0, 1, 2, 4}) {
    const Scenario s = generated(n, 5, 0.07, 9);
    const SolveResult r = solve_garst(s, 2);
    EXPECT_FALSE(validate_routes(s, r.routes)) << n;
    EXPECT_TRUE(same_objective(evaluate_objective(s, r.routes), brute_force_optimum(s))) << n;
  }
}

// Under the visit policy a UAV still flies to a missed fire; the GA scores with the same policy,
// so its plan must be no worse than its seed under that policy too.
TEST(GarstGa, UsesTheRequestedInfeasiblePolicy) {
  const Scenario s = generated(20, 4, 0.15, 8);
  SolveOptions options;
  options.evaluation.policy = InfeasiblePolicy::visit;
  const SolveResult r = solve_garst(s, 1, {}, options);
  ASSERT_FALSE(validate_routes(s, r.routes));
  const Chromosome seed = to_chromosome(greedy_routes(s), 20);
  const Objective seeded = evaluate_objective(s, seed.order, seed.counts, InfeasiblePolicy::visit);
  EXPECT_FALSE(seeded < evaluate_objective(s, r.routes, InfeasiblePolicy::visit));
  // The history's J is the visit-policy J of the population's best.
  EXPECT_LE(evaluate_objective(s, r.routes, InfeasiblePolicy::visit).J(1e6),
            r.history.back().best_J * (1 + 1e-12));
}

TEST(GarstGa, WithoutSeedingStillReturnsValidPlans) {
  const Scenario s = generated(20, 4, 0.1, 21);
  GarstParams params;
  params.greedy_seed = false;
  const SolveResult r = solve_garst(s, 3, params);
  EXPECT_FALSE(validate_routes(s, r.routes));
  EXPECT_EQ(r.history.front().population, params.population);
}

// Regression pin (on top of the tests above, which do not depend on it): the generator's seed-7
// scenario with n = 15, m = 5, φs = 0.07 m/s, solved with seed 1. A change in the operators, the
// random stream or the evaluator shows up here first; update the figures only on purpose.
constexpr int kPinnedInfeasible = 0;
constexpr double kPinnedQuench = 731.76181608022773;  // s

TEST(GarstGa, FixedSeedRegression) {
  const Scenario s = generated(15, 5, 0.07, 7);
  const Objective o = evaluate_objective(s, solve_garst(s, 1).routes);
  EXPECT_EQ(o.infeasible, kPinnedInfeasible);
  EXPECT_NEAR(o.total_quench, kPinnedQuench, 1e-9 * kPinnedQuench);
}

}  // namespace
}  // namespace garst
