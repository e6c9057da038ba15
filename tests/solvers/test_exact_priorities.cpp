// Solver "exact" with priorities (docs/exact.md#priorities) against the brute force that weighs
// them (solvers/brute_force.hpp: every assignment and order, scored by the evaluator), on tiny
// instances with random priorities: arbitrary millionths (their gcd is 1, so the weights are
// large integers) and a few round values (small integers after the gcd). Both combinations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "garst/model/generator.hpp"
#include "garst/solvers/exact.hpp"
#include "solvers/brute_force.hpp"

namespace garst::exact_priorities_test {
namespace {

// n ≤ 6 fires, m ≤ 3 UAVs, spread fast enough that on many of them not every fire is served.
Scenario weighted(std::uint64_t seed, bool round_values) {
  Rng rng(seed);
  GeneratorOptions o;
  o.fires = rng.uniform_int(2, 6);
  o.uavs = rng.uniform_int(1, 3);
  o.spread_rate = rng.uniform(0.07, 0.2);
  ScenarioSpec spec = generate_scenario(o, rng);
  const double choices[] = {0.5, 1, 1.9, 2, 2.1, 3, 8};
  for (FireSpec& f : spec.fires)
    f.priority = round_values ? choices[rng.uniform_int(0, 6)] : rng.uniform(0.05, 5.0);
  return Scenario(std::move(spec));
}

// The same fires, every priority 1.
Scenario unweighted(const Scenario& s) {
  ScenarioSpec spec = s.spec();
  for (FireSpec& f : spec.fires) f.priority.reset();
  return Scenario(std::move(spec));
}

TEST(ExactPriorities, MatchesTheWeightedBruteForce) {
  int instances = 0, priorities_matter = 0;
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    const Scenario s = weighted(seed, seed % 2 == 0);
    const Objective want = testing::brute_force_optimum(s);
    // The optimum of the count, scored with the priorities: where it is worse, a solver that
    // counted fires would fail here.
    Rng unit_rng(1);
    priorities_matter +=
        want < evaluate_objective(s, ExactSolver().solve(unweighted(s), unit_rng, {}).routes);
    for (const int combination : {0, 1}) {
      ExactLimits limits;
      limits.combination = combination;
      Rng rng(1);
      const SolveResult r = ExactSolver(limits).solve(s, rng, {});
      ASSERT_FALSE(validate_routes(s, r.routes).has_value());
      const Objective got = evaluate_objective(s, r.routes);
      const std::string what =
          "seed " + std::to_string(seed) + ", combination " + std::to_string(combination);
      EXPECT_EQ(got.unserved_weight, want.unserved_weight) << what;
      EXPECT_NEAR(got.total_quench, want.total_quench, 1e-9 * std::max(1.0, want.total_quench))
          << what;
      // What exact claims is what its routes evaluate to.
      EXPECT_TRUE(r.report.proven_optimal.value()) << what;
      EXPECT_EQ(r.report.extra.at("infeasible").get<int>(), got.infeasible) << what;
      // Given where some priority is not 1 (a draw of round values can make them all 1).
      EXPECT_DOUBLE_EQ(r.report.extra.value("unserved_priority", -1.0),
                       s.unit_priorities() ? -1.0 : weight_as_priority(got.unserved_weight))
          << what;
    }
    ++instances;
  }
  // The family tells weighing from counting.
  EXPECT_GE(priorities_matter, 10) << priorities_matter << " of " << instances;
  std::printf("priorities change the optimum on %d of %d\n", priorities_matter, instances);
}

}  // namespace
}  // namespace garst::exact_priorities_test
