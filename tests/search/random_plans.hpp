// Random instances and plans for the local-search tests, and their comparison of route results.
#pragma once

#include <gtest/gtest.h>

#include <span>

#include "garst/model/generator.hpp"
#include "garst/model/scenario.hpp"
#include "garst/schedule/evaluator.hpp"

namespace garst::search::testing {

// A generated instance with fires in [min_fires, max_fires], UAVs in [1, max_uavs] and a square
// area of side in [min_side, max_side] m.
inline Scenario random_scenario(Rng& rng, int min_fires, int max_fires, int max_uavs,
                                double min_side, double max_side) {
  GeneratorOptions g;
  g.fires = rng.uniform_int(min_fires, max_fires);
  g.uavs = rng.uniform_int(1, max_uavs);
  g.width = g.height = rng.uniform(min_side, max_side);
  return Scenario(generate_scenario(g, rng));
}

// Each fire in a random route with probability `routed` (the others start unserved), each
// route in random order.
inline Routes random_plan(Rng& rng, int n, int m, double routed = 0.9) {
  Routes routes(m);
  for (int f = 0; f < n; ++f)
    if (rng.bernoulli(routed)) routes[rng.below(m)].push_back(f);
  for (auto& r : routes) rng.shuffle(std::span<int>(r));
  return routes;
}

// The same result, bit for bit: the same steps in the same order.
inline void expect_same(const RouteResult& a, const RouteResult& b) {
  EXPECT_EQ(a.infeasible, b.infeasible);
  EXPECT_EQ(a.unserved_weight, b.unserved_weight);
  EXPECT_EQ(a.total_quench, b.total_quench);
  EXPECT_EQ(a.completion, b.completion);
}

}  // namespace garst::search::testing
