// memetic with crews (docs/memetic.md#crews) against the brute-force optimum over crews and
// orders: never worse than without crews, and optimal on nearly every tiny instance whose fires
// are partly too large for one UAV.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "garst/model/generator.hpp"
#include "garst/schedule/crews.hpp"
#include "garst/solvers/solver.hpp"
#include "solvers/brute_force.hpp"

namespace garst::memetic_crews_test {
namespace {

bool same(const Objective& a, const Objective& b) {
  return a.infeasible == b.infeasible &&
         std::abs(a.total_quench - b.total_quench) <= 1e-6 * (1 + b.total_quench);
}

// n fires, m UAVs; radii up to 70 m, past one UAV's critical radius (45.5 m) for some.
Scenario instance(int n, int m, std::uint64_t seed) { return testing::crew_instance(n, m, seed); }

Objective solve(const Scenario& s, bool crews, std::uint64_t seed,
                const std::string& solver = "memetic") {
  Rng rng(seed);
  const SolveResult r = make_solver(solver, {{"crews", crews}})->solve(s, rng, {});
  EXPECT_FALSE(validate_routes(s, r.routes).has_value());
  EXPECT_FALSE(crew_deadlock(s, r.routes).has_value());
  return evaluate_objective(s, r.routes);
}

struct Tally {
  int instances = 0, optimal = 0, crews_help = 0, greedy_optimal = 0;
};

Tally run(int n, int m, int count) {
  Tally t;
  for (int k = 0; k < count; ++k) {
    const Scenario s = instance(n, m, 100 + static_cast<std::uint64_t>(k));
    const Objective best = testing::brute_force_crew_optimum(s);
    const Objective single = testing::brute_force_optimum(s);
    EXPECT_FALSE(single < best) << "crews can only add plans, seed " << 100 + k;
    const Objective with = solve(s, true, 1), without = solve(s, false, 1);
    EXPECT_FALSE(without < with) << "crews made it worse, seed " << 100 + k;
    EXPECT_FALSE(with < best) << "better than the optimum, seed " << 100 + k;
    // greedy with crews: never worse than greedy without, never better than the optimum.
    const Objective greedy = solve(s, true, 1, "greedy");
    EXPECT_FALSE(solve(s, false, 1, "greedy") < greedy) << "seed " << 100 + k;
    EXPECT_FALSE(greedy < best) << "seed " << 100 + k;
    t.greedy_optimal += same(greedy, best);
    ++t.instances;
    t.optimal += same(with, best);
    t.crews_help += best < single;
  }
  return t;
}

TEST(MemeticCrews, OptimalOnTinyInstancesAgainstBruteForce) {
  const Tally two = run(4, 2, 20), three = run(3, 3, 6);
  std::printf(
      "memetic with crews: optimal on %d of %d (n = 4, m = 2) and %d of %d (n = 3, m = 3); "
      "crews beat every single-UAV plan on %d and %d; greedy with crews optimal on %d and %d\n",
      two.optimal, two.instances, three.optimal, three.instances, two.crews_help, three.crews_help,
      two.greedy_optimal, three.greedy_optimal);
  EXPECT_GE(two.crews_help, 5);  // the set has instances where crews matter
  EXPECT_GE(two.optimal, 18);
  EXPECT_GE(three.optimal, 6);
}

}  // namespace
}  // namespace garst::memetic_crews_test
