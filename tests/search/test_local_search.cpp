// The local search never returns a worse plan (lexicographic objective, by the evaluator), keeps
// the plan valid, and leaves no skipped fire in a route; with a finite penalty it still keeps
// the penalised cost from rising.
#include <gtest/gtest.h>

#include <cmath>

#include "garst/model/generator.hpp"
#include "garst/search/local_search.hpp"
#include "garst/solvers/greedy.hpp"
#include "search/random_plans.hpp"

namespace garst::search {
namespace {

using testing::random_plan;
using testing::random_scenario;

double penalised(const Objective& o, double penalty) {
  return o.total_quench + penalty * o.infeasible;
}

TEST(LocalSearch, NeverWorsensAndKeepsPlansValid) {
  Rng rng(7);
  int improved = 0;
  for (int instance = 0; instance < 40; ++instance) {
    const Scenario s = random_scenario(rng, 2, 40, 6, 1000, 2500);
    const int n = s.num_fires(), m = s.num_uavs();
    const Neighbours nb = granular_neighbours(s, rng.uniform_int(1, 20), rng.uniform_int(1, 5));
    LocalSearch ls(s, nb, InfeasiblePolicy::skip);
    for (const double penalty : {double{INFINITY}, 50.0}) {
      Routes plan = rng.bernoulli(0.3) ? greedy_routes(s) : random_plan(rng, n, m);
      const Objective before = evaluate_objective(s, plan);
      ls.run(plan, rng, CostEvaluator(penalty));
      ASSERT_FALSE(validate_routes(s, plan).has_value()) << *validate_routes(s, plan);
      const Objective after = evaluate_objective(s, plan);
      if (std::isinf(penalty)) {
        EXPECT_FALSE(before < after) << "worse: " << after.infeasible << " " << after.total_quench;
      } else {
        EXPECT_LE(penalised(after, penalty), penalised(before, penalty) + 1e-6);
      }
      improved += after < before;
      // No skipped fire stays in a route: every routed task is served.
      for (int r = 0; r < m; ++r) EXPECT_EQ(evaluate_route(s, r, plan[r]).infeasible, 0);
    }
  }
  EXPECT_GT(improved, 20);  // the search does something
}

// An expired clock stops the descent within 256 fires of the first pass: the plan is still
// valid and no worse, and fewer moves were tried than by the full descent.
TEST(LocalSearch, StopsOnAnExpiredClockWithAValidPlanNoWorse) {
  GeneratorOptions g;
  g.fires = 600;
  g.uavs = 20;
  g.width = g.height = 5000;
  Rng rng(4);
  const Scenario s(generate_scenario(g, rng));
  const Neighbours nb = granular_neighbours(s, 10, 3);
  const Routes start = random_plan(rng, g.fires, g.uavs);
  const Objective before = evaluate_objective(s, start);

  LocalSearch full(s, nb, InfeasiblePolicy::skip), cut(s, nb, InfeasiblePolicy::skip);
  Routes full_plan = start, cut_plan = start;
  Rng a(9), b(9);
  full.run(full_plan, a, CostEvaluator::lexicographic());
  const Stopwatch expired(0.0);
  cut.run(cut_plan, b, CostEvaluator::lexicographic(), &expired);

  ASSERT_FALSE(validate_routes(s, cut_plan).has_value());
  EXPECT_FALSE(before < evaluate_objective(s, cut_plan));
  EXPECT_LT(cut.moves_evaluated(), full.moves_evaluated() / 4);
  EXPECT_LT(evaluate_objective(s, full_plan), evaluate_objective(s, cut_plan));
}

// Skipping pairs whose routes did not change since they were last tried must not change the
// descent: with and without it the same start and seed give the same plan (fewer moves
// evaluated with it), and at the end a full pass that skips nothing finds no improving move.
TEST(LocalSearch, SkippingUnchangedRoutesMissesNoImprovingMove) {
  Rng rng(21);
  std::uint64_t moves_skipping = 0, moves_full = 0;
  for (int instance = 0; instance < 30; ++instance) {
    const Scenario s = random_scenario(rng, 5, 80, 8, 1000, 3000);
    const Neighbours nb = granular_neighbours(s, rng.uniform_int(2, 12), rng.uniform_int(1, 4));
    for (const InfeasiblePolicy policy : {InfeasiblePolicy::skip, InfeasiblePolicy::visit}) {
      for (const double penalty : {double{INFINITY}, 40.0}) {
        LocalSearch skipping(s, nb, policy, {.skip_unchanged = true});
        LocalSearch full(s, nb, policy, {.skip_unchanged = false});
        Routes a = random_plan(rng, s.num_fires(), s.num_uavs()), b = a;
        const std::uint64_t seed = rng.below(1000000);
        Rng ra(seed), rb(seed);
        skipping.run(a, ra, CostEvaluator(penalty));
        full.run(b, rb, CostEvaluator(penalty));
        EXPECT_EQ(a, b) << "instance " << instance;
        moves_skipping += skipping.moves_evaluated();
        moves_full += full.moves_evaluated();

        LocalSearch check(s, nb, policy, {.skip_unchanged = false});
        Routes again = a;
        check.run(again, rng, CostEvaluator(penalty), nullptr, 1);
        EXPECT_EQ(again, a) << "a full pass improved the skipping search's result, instance "
                            << instance;
      }
    }
  }
  EXPECT_LT(moves_skipping, moves_full * 9 / 10);  // and it saves work
}

}  // namespace
}  // namespace garst::search
