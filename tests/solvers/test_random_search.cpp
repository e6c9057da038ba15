// Solver "random": the GA's nominal budget, reproducibility, validity, and brute force on tiny
// cases.
#include <gtest/gtest.h>

#include <cmath>

#include "garst/model/generator.hpp"
#include "garst/solvers/random_search.hpp"
#include "solvers/brute_force.hpp"

namespace garst {
namespace {

using testing::brute_force_optimum;
using testing::generated;
using testing::same_objective;

TEST(RandomSearch, IsRegistered) { EXPECT_EQ(make_solver("random")->name(), "random"); }

// The budget is the GA's nominal one at the paper's settings: 10 initial chromosomes and 50
// generations of at most 2·C(10, 2) = 90 offspring: 10 + 50·90 = 4510.
TEST(RandomSearch, SpendsTheGaNominalBudget) {
  EXPECT_EQ(nominal_evaluations(GarstParams{}), 4510);
  const Scenario s = generated(15, 5, 0.07, 1);
  Rng rng(1);
  const SolveResult r = RandomSearchSolver().solve(s, rng, {});
  EXPECT_EQ(r.report.evaluations, 4510);
  EXPECT_FALSE(r.report.stopped_by_time_limit);
  EXPECT_FALSE(validate_routes(s, r.routes));
}

TEST(RandomSearch, SameSeedGivesTheSameRoutes) {
  const Scenario s = generated(20, 5, 0.1, 2);
  Rng a(9), b(9);
  EXPECT_EQ(RandomSearchSolver().solve(s, a, {}).routes,
            RandomSearchSolver().solve(s, b, {}).routes);
}

// With 3 fires and 1 UAV there are 6 plans; 4510 uniform draws miss one with probability
// (5/6)^4510, nil. So random search must hit the brute-force optimum exactly.
TEST(RandomSearch, FindsTheOptimumWhenTheSpaceIsTiny) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Scenario s = generated(3, 1, 0.15, seed);
    Rng rng(seed);
    const Objective o = evaluate_objective(s, RandomSearchSolver().solve(s, rng, {}).routes);
    const Objective best = brute_force_optimum(s);
    EXPECT_EQ(o.infeasible, best.infeasible) << seed;
    EXPECT_NEAR(o.total_quench, best.total_quench, 1e-9 * std::max(1.0, best.total_quench)) << seed;
  }
}

// A larger budget cannot do worse on the same stream: the first draws are the same, and the
// best of a longer run includes them.
TEST(RandomSearch, MoreEvaluationsNeverHurt) {
  const Scenario s = generated(12, 3, 0.12, 5);
  Rng a(4), b(4);
  const Objective small = evaluate_objective(s, RandomSearchSolver({100}).solve(s, a, {}).routes);
  const Objective large = evaluate_objective(s, RandomSearchSolver({5000}).solve(s, b, {}).routes);
  EXPECT_FALSE(small < large);
}

TEST(RandomSearch, TimeLimitStopsEarly) {
  const Scenario s = generated(15, 5, 0.07, 3);
  SolveOptions options;
  options.time_limit_s = 0;
  Rng rng(1);
  const SolveResult r = RandomSearchSolver().solve(s, rng, options);
  EXPECT_LT(r.report.evaluations.value(), 4510);
  EXPECT_GE(r.report.evaluations.value(), 1);
  EXPECT_TRUE(r.report.stopped_by_time_limit);
  EXPECT_FALSE(validate_routes(s, r.routes));
}

}  // namespace
}  // namespace garst
