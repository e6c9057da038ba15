// Memetic against the exact solver on tight deadlines (issue 11, item 1): fast-spreading fires
// (0.08-0.12 m/s), where serving one more fire often means a long quench close to its
// deadline and chains of moves through plans that serve no more (docs/memetic.md#ejection-
// chains-for-the-count), or rebuilding several routes at once (docs/memetic.md#route-group-
// re-optimisation). Figures: docs/solvers.md, "Tight deadlines".
#include <gtest/gtest.h>

#include <cstdio>

#include "garst/solvers/memetic.hpp"
#include "solvers/brute_force.hpp"

namespace garst {
namespace {

using testing::generated;
using testing::same_objective;

struct TightInstance {
  int fires = 0, uavs = 0;
  double spread_rate = 0;
  std::uint64_t seed = 0;
};

// n = fires_low .. fires_low + 4, m 2-5, spread rate in 5 steps over 0.08-0.12 m/s; the same
// instance for a given i on every machine.
TightInstance tight_instance(int i, int fires_low, std::uint64_t first_seed) {
  return {fires_low + i % 5, 2 + (i / 5) % 4, 0.08 + 0.01 * ((i * 3) % 5),
          first_seed + static_cast<std::uint64_t>(i)};
}

struct Rates {
  int instances = 0, right_count = 0, optimal = 0, with_unserved = 0;
};

Rates memetic_against_exact(int instances, int fires_low, std::uint64_t first_seed,
                            const OptionMap& memetic_options) {
  Rates rates;
  SolveOptions options;
  options.evaluation_limit = 3000;  // a bound on the work, reached by few solves
  for (int i = 0; i < instances; ++i) {
    const TightInstance t = tight_instance(i, fires_low, first_seed);
    const Scenario s = generated(t.fires, t.uavs, t.spread_rate, t.seed);
    Rng exact_rng(1), memetic_rng(1);
    const Objective optimum =
        evaluate_objective(s, make_solver("exact")->solve(s, exact_rng, {}).routes);
    const SolveResult r = make_solver("memetic", memetic_options)->solve(s, memetic_rng, options);
    EXPECT_FALSE(validate_routes(s, r.routes).has_value());
    const Objective got = evaluate_objective(s, r.routes);
    // Better than the optimum would be a bug in a solver, the evaluator or this test.
    EXPECT_FALSE(got < optimum && !same_objective(got, optimum, 1e-6)) << "instance " << i;
    if (!same_objective(got, optimum, 1e-6))
      std::printf("instance %d: n=%d m=%d rate=%.2f got (%d, %.2f) optimum (%d, %.2f)\n", i,
                  t.fires, t.uavs, t.spread_rate, got.infeasible, got.total_quench,
                  optimum.infeasible, optimum.total_quench);
    ++rates.instances;
    rates.right_count += got.infeasible == optimum.infeasible;
    rates.optimal += same_objective(got, optimum, 1e-6);
    rates.with_unserved += optimum.infeasible > 0;
  }
  return rates;
}

void print(const Rates& rates) {
  std::printf("right count %d/%d, optimal %d/%d, optimum with unserved fires %d\n",
              rates.right_count, rates.instances, rates.optimal, rates.instances,
              rates.with_unserved);
}

TEST(MemeticTight, ServesAsManyFiresAsTheOptimumOnTightDeadlines) {
  const Rates rates = memetic_against_exact(60, 10, 2000, {});
  print(rates);
  EXPECT_GT(rates.with_unserved, rates.instances / 3);  // deadlines are tight
  EXPECT_GE(rates.right_count, rates.instances);
  EXPECT_GE(rates.optimal, rates.instances - 1);  // the 98 %
}

// n = 19-23: more fires than a route group holds (regroup_fires = 18), so no group is the
// whole mission and the route-group re-optimisation works as a neighbourhood
// (docs/memetic.md#route-group-re-optimisation). Measured: the count right on 39/40 and the
// optimum on 38/40; without the groups (`{{"regroup_uavs", 0}}`) 39/40 and 36/40, which fails.
TEST(MemeticTight, RouteGroupsServeAsManyFiresAsTheOptimumWhenNoGroupIsTheMission) {
  const Rates rates = memetic_against_exact(40, 19, 3000, {});
  print(rates);
  EXPECT_GT(rates.with_unserved, rates.instances / 2);  // deadlines are tight
  EXPECT_GE(rates.right_count, 39);
  EXPECT_GE(rates.optimal, 38);
}

}  // namespace
}  // namespace garst
