// Solver memetic against a brute-force optimum on tiny instances, plus its guarantees: never
// worse than greedy, the same result for any thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <numeric>

#include "garst/model/generator.hpp"
#include "garst/solvers/greedy.hpp"
#include "garst/solvers/memetic.hpp"
#include "solvers/brute_force.hpp"

namespace garst {
namespace {

using testing::brute_force_optimum;
using testing::same_objective;

Scenario tiny_scenario(Rng& rng) {
  GeneratorOptions g;
  g.fires = rng.uniform_int(3, 7);
  g.uavs = rng.uniform_int(1, 3);
  // Larger areas than the paper's now and then, so that some optima leave fires unserved.
  g.width = g.height = rng.bernoulli(0.5) ? 1000.0 : rng.uniform(1500, 4000);
  return Scenario(generate_scenario(g, rng));
}

TEST(Memetic, FindsTheBruteForceOptimumOnTinyInstances) {
  Rng rng(99);
  const int instances = 100;
  int optimal = 0, with_unserved = 0;
  for (int i = 0; i < instances; ++i) {
    const Scenario s = tiny_scenario(rng);
    const Objective optimum = brute_force_optimum(s);
    Rng solver_rng(static_cast<std::uint64_t>(i) + 1);
    const SolveResult r = make_solver("memetic")->solve(s, solver_rng, {});
    ASSERT_FALSE(validate_routes(s, r.routes).has_value());
    const Objective got = evaluate_objective(s, r.routes);
    // Better than the optimum would be a bug in the solver, the evaluator or this test.
    ASSERT_FALSE(got < optimum && !same_objective(got, optimum))
        << "instance " << i << ": " << got.total_quench << " < optimum " << optimum.total_quench;
    if (!same_objective(got, optimum))
      std::printf("instance %d: n=%d m=%d got (%d, %.4f) optimum (%d, %.4f)\n", i, s.num_fires(),
                  s.num_uavs(), got.infeasible, got.total_quench, optimum.infeasible,
                  optimum.total_quench);
    optimal += same_objective(got, optimum);
    with_unserved += optimum.infeasible > 0;
  }
  EXPECT_GE(optimal, instances * 98 / 100);
  EXPECT_GT(with_unserved, 5);  // the set includes missions that cannot be fully served
}

MemeticParams quick_params() {
  MemeticParams p;
  p.initial = 12;
  p.population = 10;
  p.generation = 10;
  p.max_iterations = 120;
  p.restart_after = 60;
  p.parallel_from_fires = 1;  // really use the threads
  return p;
}

TEST(Memetic, SameSeedSameResultForOneAndTwoThreads) {
  const Scenario s = testing::generated(30, 5, 0.07, 5);
  SolveOptions one, two;
  two.threads = 2;
  Rng a(42), b(42);
  const SolveResult ra = solve_memetic(s, a, one, quick_params());
  const SolveResult rb = solve_memetic(s, b, two, quick_params());
  EXPECT_EQ(ra.routes, rb.routes);
  EXPECT_EQ(ra.report, rb.report);
  EXPECT_EQ(a.next_u64(), b.next_u64());  // both drew the same numbers from the run's Rng
}

TEST(Memetic, NeverWorseThanGreedy) {
  Rng gen(11);
  for (int i = 0; i < 8; ++i) {
    GeneratorOptions g;
    g.fires = gen.uniform_int(5, 30);
    g.uavs = gen.uniform_int(1, 6);
    g.width = g.height = gen.uniform(1000, 2000);
    const Scenario s(generate_scenario(g, gen));
    const Objective greedy = evaluate_objective(s, greedy_routes(s));
    for (const double limit : {0.0, 1e6, double{INFINITY}}) {  // even with no time at all
      SolveOptions options;
      options.time_limit_s = limit;
      Rng rng(static_cast<std::uint64_t>(i));
      const SolveResult r = solve_memetic(s, rng, options, quick_params());
      EXPECT_FALSE(greedy < evaluate_objective(s, r.routes))
          << "instance " << i << " limit " << limit;
      EXPECT_EQ(r.report.stopped_by_time_limit, limit == 0.0);
    }
  }
}

}  // namespace
}  // namespace garst
