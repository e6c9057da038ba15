// The local search never returns a worse plan (lexicographic objective, by the evaluator), keeps
// the plan valid, and leaves no skipped fire in a route; with a finite penalty it still keeps
// the penalised cost from rising.
#include <gtest/gtest.h>

#include <cmath>

#include "garst/model/generator.hpp"
#include "garst/search/local_search.hpp"
#include "garst/solvers/greedy.hpp"

namespace garst::search {
namespace {

Routes random_plan(Rng& rng, int n, int m) {
  Routes routes(m);
  for (int f = 0; f < n; ++f)
    if (rng.bernoulli(0.9)) routes[rng.below(m)].push_back(f);  // some fires start unserved
  for (auto& r : routes) rng.shuffle(std::span<int>(r));
  return routes;
}

double penalised(const Objective& o, double penalty) { return o.total_quench + penalty * o.infeasible; }

TEST(LocalSearch, NeverWorsensAndKeepsPlansValid) {
  Rng rng(7);
  int improved = 0;
  for (int instance = 0; instance < 40; ++instance) {
    GeneratorOptions g;
    g.fires = rng.uniform_int(2, 40);
    g.uavs = rng.uniform_int(1, 6);
    g.width = g.height = rng.uniform(1000, 2500);
    const Scenario s(generate_scenario(g, rng));
    const Neighbours nb = granular_neighbours(s, rng.uniform_int(1, 20), rng.uniform_int(1, 5));
    LocalSearch ls(s, nb, InfeasiblePolicy::skip);
    for (const double penalty : {double{INFINITY}, 50.0}) {
      Routes plan = rng.bernoulli(0.3) ? greedy_routes(s) : random_plan(rng, g.fires, g.uavs);
      const Objective before = evaluate_objective(s, plan);
      ls.run(plan, rng, penalty);
      ASSERT_FALSE(validate_routes(s, plan).has_value()) << *validate_routes(s, plan);
      const Objective after = evaluate_objective(s, plan);
      if (std::isinf(penalty)) {
        EXPECT_FALSE(before < after) << "worse: " << after.infeasible << " " << after.total_quench;
      } else {
        EXPECT_LE(penalised(after, penalty), penalised(before, penalty) + 1e-6);
      }
      improved += after < before;
      // No skipped fire stays in a route: every routed task is served.
      for (int r = 0; r < g.uavs; ++r) EXPECT_EQ(evaluate_route(s, r, plan[r]).infeasible, 0);
    }
  }
  EXPECT_GT(improved, 20);  // the search does something
}

}  // namespace
}  // namespace garst::search
