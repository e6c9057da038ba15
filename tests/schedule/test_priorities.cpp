// Priorities (docs/model.md#priorities), checked by hand: a fire's weight is its priority in
// whole millionths, a plan's unserved weight is the sum over its unserved fires (in a route or
// not, alone or with a crew), and the objective trades fires by weight, not by count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "garst/schedule/crews.hpp"
#include "garst/schedule/evaluator.hpp"
#include "support/town_or_two.hpp"

namespace garst::priorities_test {  // named: the unity build batches schedule tests together
namespace {

constexpr double kPi = std::numbers::pi;

using test::round_fire;
using test::town_or_two;

TEST(Priorities, AWeightIsThePriorityInWholeMillionths) {
  EXPECT_EQ(priority_weight(1), kPriorityUnit);
  EXPECT_EQ(priority_weight(2.5), 2'500'000);
  EXPECT_EQ(priority_weight(1.0000004), 1'000'000);  // kept to six decimals
  EXPECT_EQ(priority_weight(kMinPriority), 1);
  // 0.1 + 0.2 is not 0.3 in doubles; their weights add exactly, in any order.
  EXPECT_NE(0.1 + 0.2, 0.3);
  EXPECT_EQ(priority_weight(0.1) + priority_weight(0.2), priority_weight(0.3));
  EXPECT_EQ(weight_as_priority(3 * kPriorityUnit), 3.0);
}

TEST(Priorities, TheScenarioWeighsEachFireAndSumsThem) {
  const Scenario unit = town_or_two(std::nullopt);
  EXPECT_TRUE(unit.unit_priorities());
  EXPECT_EQ(unit.total_weight(), 3 * kPriorityUnit);
  const Scenario weighted = town_or_two(2.5);
  EXPECT_FALSE(weighted.unit_priorities());
  EXPECT_EQ(weighted.weight(0), 2'500'000);
  EXPECT_EQ(weighted.weight(1), kPriorityUnit);
  EXPECT_EQ(weighted.total_weight(), 4'500'000);
  // A priority written as 1 is the default: the scenario still weighs every fire 1.
  EXPECT_TRUE(town_or_two(1.0).unit_priorities());
}

// support/town_or_two.hpp's scenario is what its comment says.
TEST(Priorities, TheTownOrTwoFiresAsTheCommentSays) {
  const Scenario s = town_or_two(std::nullopt);
  EXPECT_NEAR(s.deadline(0, 0), (20 / (2 * kPi * 0.07) - 35) / 0.07, 1e-6);
  const Evaluation town = evaluate(s, {{0}});
  EXPECT_TRUE(town.schedule[0].feasible);
  const Evaluation two = evaluate(s, {{1, 2}});
  EXPECT_TRUE(two.schedule[0].feasible && two.schedule[1].feasible);
  const Evaluation all = evaluate(s, {{1, 2, 0}});
  EXPECT_FALSE(all.schedule[2].feasible);
  EXPECT_FALSE(evaluate(s, {{0, 1, 2}}).metrics.success);
}

TEST(Priorities, UnservedWeightSumsTheUnservedFiresPrioritiesInRouteOrNot) {
  const Scenario s = town_or_two(1.9);
  // a and b served, the town in no route: 1.9 unserved.
  const Evaluation two = evaluate(s, {{1, 2}});
  EXPECT_EQ(two.metrics.infeasible, 1);
  EXPECT_EQ(two.metrics.unserved_weight, 1'900'000);
  // J = Q + κ·1.9, by hand.
  EXPECT_DOUBLE_EQ(two.metrics.J, two.metrics.total_quench_time_s + 1e6 * 1.9);
  // The town skipped in the route (too late after a and b) weighs the same as left out.
  const Evaluation late = evaluate(s, {{1, 2, 0}});
  EXPECT_EQ(late.metrics.unserved_weight, 1'900'000);
  // The town served, a and b left out: 2 unserved, weight 2.
  const Evaluation town = evaluate(s, {{0}});
  EXPECT_EQ(town.metrics.unserved_weight, 2 * kPriorityUnit);
  // The empty plan: every fire, 3.9.
  EXPECT_EQ(evaluate(s, {{}}).metrics.unserved_weight, 3'900'000);
  // The fast path agrees with the full evaluation.
  EXPECT_EQ(evaluate_objective(s, {{1, 2}}).unserved_weight, 1'900'000);
  const std::vector<int> order{1, 2}, counts{2};
  EXPECT_EQ(evaluate_objective(s, order, counts).unserved_weight, 1'900'000);
}

TEST(Priorities, TheObjectiveTradesTwoFiresForOneThatWeighsMore) {
  // Unserved weight: town served leaves 2, a and b served leave the town's priority.
  for (const double p : {1.0, 1.9}) {
    const Scenario s = town_or_two(p);
    EXPECT_TRUE(evaluate_objective(s, {{1, 2}}) < evaluate_objective(s, {{0}})) << p;
  }
  for (const double p : {2.1, 5.0}) {
    const Scenario s = town_or_two(p);
    EXPECT_TRUE(evaluate_objective(s, {{0}}) < evaluate_objective(s, {{1, 2}})) << p;
  }
  // At 2 exactly the weights tie and the quench time decides: a and b quench faster than the
  // larger town (r = 20 m against 35 m, each reached 50 s out).
  const Scenario tie = town_or_two(2.0);
  const Objective town = evaluate_objective(tie, {{0}}), two = evaluate_objective(tie, {{1, 2}});
  EXPECT_EQ(town.unserved_weight, two.unserved_weight);
  EXPECT_EQ(two < town, two.total_quench < town.total_quench);
}

TEST(Priorities, ACrewPlanWeighsItsUnservedFiresToo) {
  // Two UAVs on one fire (a crew, docs/model.md#crews) and a fire nobody is sent to.
  ScenarioSpec spec;
  spec.speed = 10;
  spec.quench_rate = 20;
  spec.spread_rate = 0.07;
  spec.uavs = {{0, 0, {}, {}}, {-600, 0, {}, {}}};
  FireSpec big = round_fire(200, 0, 60);
  big.priority = 4;
  FireSpec small = round_fire(0, 300, 5);
  small.priority = 0.25;
  spec.fires = {big, small};
  const Scenario s(spec);
  const Evaluation e = evaluate(s, {{0}, {0}});
  ASSERT_TRUE(e.crews);
  EXPECT_TRUE(e.fires[0].served);
  EXPECT_EQ(e.metrics.unserved_weight, 250'000);
  EXPECT_EQ(crew_objective(s, {{0}, {0}}, InfeasiblePolicy::skip).unserved_weight, 250'000);
  // Crews waiting on each other score below every plan with a schedule, weights included.
  EXPECT_GT(deadlocked_objective(s).unserved_weight, s.total_weight());
}

}  // namespace
}  // namespace garst::priorities_test
