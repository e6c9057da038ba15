// The problem's distances: a scenario made from a parent's fires (a re-plan problem) takes the
// parent's distances, and they are the ones it would compute itself.
#include <gtest/gtest.h>

#include <cmath>

#include "garst/model/scenario.hpp"

namespace garst {
namespace scenario_test {

ScenarioSpec fires_at(const std::vector<std::pair<double, double>>& places) {
  ScenarioSpec s;
  s.speed = 10;
  s.quench_rate = 20;
  s.spread_rate = 0.07;
  s.uavs.push_back({0, 0, {}, {}});
  for (const auto& [x, y] : places) {
    FireSpec f;
    f.x = x;
    f.y = y;
    f.initial_area = 10;
    s.fires.push_back(f);
  }
  return s;
}

TEST(Scenario, AProblemOfAParentsFiresHasTheDistancesItWouldComputeItself) {
  const Scenario parent(fires_at({{0, 0}, {3, 4}, {100, 0}, {0.1, 1e-3}}));
  // Fires 3, 1 and 2 of the parent, and one moved from where fire 0 was: its own distances.
  const ScenarioSpec child_spec = fires_at({{0.1, 1e-3}, {3, 4}, {100, 0}, {6, 8}});
  const Scenario child(child_spec, parent, {3, 1, 2, 0});
  const Scenario alone(child_spec);
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) EXPECT_EQ(child.distance(a, b), alone.distance(a, b)) << a << b;
  EXPECT_DOUBLE_EQ(child.distance(1, 3), 5);  // (3, 4) to (6, 8), by hand
  EXPECT_DOUBLE_EQ(child.distance(2, 3), std::hypot(94, 8));
  EXPECT_DOUBLE_EQ(child.distance(1, 2), std::hypot(97, 4));
}

}  // namespace scenario_test
}  // namespace garst
