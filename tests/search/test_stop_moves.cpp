// memetic's stop moves (include/garst/search/stop_moves.hpp, docs/memetic.md#refill-stops) on
// hand-made plans where one move is the only way to a better plan; each premise is checked with
// the evaluator first, so a test fails if its scenario stops needing the move.
#include <gtest/gtest.h>

#include "garst/schedule/evaluator.hpp"
#include "garst/search/stop_moves.hpp"

namespace garst::stop_moves_test {  // named: the unity build batches search tests
namespace {

ScenarioSpec two_rates() {
  ScenarioSpec spec;
  spec.speed = 20;
  spec.quench_rate = 20;
  spec.spread_rate = 0.07;
  return spec;
}

Routes improved(const Scenario& s, Routes routes) {
  search::improve_stops(
      s, routes, InfeasiblePolicy::skip, [] { return false; }, 100'000);
  return routes;
}

bool all_served(const Scenario& s, const Routes& routes) {
  return evaluate_objective(s, routes).infeasible == 0;
}

// Fire a (180 m², about 11 s of spraying) only UAV 0's 12 s tank can put out; fire b (20 m²,
// about 1 s) either UAV can; a refill takes 10 minutes, too long to come back. From b on UAV 0
// and a in no route, adding a anywhere leaves a fire unserved, and moving b to UAV 1 alone gains
// nothing: only both at once (the ejection) serves both.
TEST(StopMoves, AFireTakesThePlaceOfOneThatGoesToAnotherUav) {
  ScenarioSpec spec = two_rates();
  spec.bases = {{"home", 0, 0, 600}};
  spec.uavs.resize(2);
  for (UavSpec& u : spec.uavs) u.base = "home";
  spec.uavs[0].tank_s = 12;
  spec.uavs[1].tank_s = 4;
  spec.fires.resize(2);
  spec.fires[0].x = 100, spec.fires[0].initial_area = 180;
  spec.fires[1].x = -100, spec.fires[1].initial_area = 20;
  const Scenario s(spec);
  constexpr int a = 0, b = 1;
  ASSERT_TRUE(all_served(s, {{a}, {b}}));
  ASSERT_FALSE(all_served(s, {{b, a}, {}}));
  ASSERT_FALSE(all_served(s, {{a, b}, {}}));
  ASSERT_FALSE(all_served(s, {{b}, {a}}));
  ASSERT_FALSE(all_served(s, {{b}, {a, stop_item(0), a}}));
  EXPECT_TRUE(all_served(s, improved(s, {{b}, {}})));
}

// Fire a needs about 20 s and the tank holds 12 s. The base beside it is nearest but refills in
// 10 minutes; the lake a little farther refills in 2 s: a return after the dry visit puts the
// fire out only through the lake.
TEST(StopMoves, AReturnRefillsWhereItIsQuickest) {
  ScenarioSpec spec = two_rates();
  spec.bases = {{"home", 90, 0, 600}};
  spec.water_points = {{"lake", 130, 0, 2}};
  spec.uavs.resize(1);
  spec.uavs[0].base = "home";
  spec.uavs[0].tank_s = 12;
  spec.fires.resize(1);
  spec.fires[0].x = 100, spec.fires[0].initial_area = 300;
  const Scenario s(spec);
  ASSERT_EQ(s.nearest_point(0), 0);  // the base
  ASSERT_FALSE(all_served(s, {{0}}));
  ASSERT_FALSE(all_served(s, {{0, stop_item(0), 0}}));
  ASSERT_TRUE(all_served(s, {{0, stop_item(1), 0}}));
  EXPECT_EQ(improved(s, {{0}}), (Routes{{0, stop_item(1), 0}}));
}

}  // namespace
}  // namespace garst::stop_moves_test
