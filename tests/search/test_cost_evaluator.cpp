// The search's cost (search/cost_evaluator.hpp) against hand computations: the penalised sum, the
// lexicographic order an infinite penalty stands for, and a finite penalty trading a fire for
// quench time where the lexicographic order would not.
#include <gtest/gtest.h>

#include <cmath>

#include "garst/search/cost_evaluator.hpp"

namespace garst::search {
namespace {

constexpr std::int64_t kFire = kPriorityUnit;  // the weight of one fire of priority 1

TEST(CostEvaluator, AFireOfPriorityPWeighsPTimesThePenalty) {
  // Priority 2.5 unserved at a penalty of 40 s: 100 s, by hand.
  EXPECT_EQ(CostEvaluator(40.0).cost({priority_weight(2.5), 10.0}), 110.0);
  // Lexicographic: one fire of priority 3 weighs more than two of priority 1, whatever the
  // quench time.
  const CostEvaluator lex = CostEvaluator::lexicographic();
  EXPECT_TRUE(lex.at_least({priority_weight(3), 0.0}, {2 * kFire, 1e9}));
  EXPECT_FALSE(lex.at_least({2 * kFire, 1e9}, {priority_weight(3), 0.0}));
}

TEST(CostEvaluator, AFinitePenaltyAddsItsWeightPerInfeasibleFire) {
  const CostEvaluator cost(50.0);
  EXPECT_FALSE(cost.is_lexicographic());
  EXPECT_EQ(cost.infeasible_penalty(), 50.0);
  EXPECT_EQ(cost.cost({0, 160.0}), 160.0);
  EXPECT_EQ(cost.cost({2 * kFire, 100.0}), 200.0);            // 100 + 2 · 50
  EXPECT_EQ(CostEvaluator(0.0).cost({3 * kFire, 7.5}), 7.5);  // a zero weight: quench time only
}

TEST(CostEvaluator, AFinitePenaltyOrdersByThePenalisedSum) {
  // 1 infeasible fire and 120 s against every fire served in 160 s.
  const CostTerms drops_one{1 * kFire, 120.0}, serves_all{0, 160.0};
  // Penalty 50: 170 s against 160 s, serving all is cheaper.
  EXPECT_TRUE(CostEvaluator(50.0).at_least(drops_one, serves_all));
  EXPECT_FALSE(CostEvaluator(50.0).at_least(serves_all, drops_one));
  // Penalty 10: 130 s against 160 s, dropping the fire is cheaper (the exploring search may).
  EXPECT_FALSE(CostEvaluator(10.0).at_least(drops_one, serves_all));
  EXPECT_TRUE(CostEvaluator(10.0).at_least(serves_all, drops_one));
  // Penalty 40: 160 s both; "at least" holds both ways.
  EXPECT_TRUE(CostEvaluator(40.0).at_least(drops_one, serves_all));
  EXPECT_TRUE(CostEvaluator(40.0).at_least(serves_all, drops_one));
}

TEST(CostEvaluator, AnInfinitePenaltyIsTheLexicographicObjective) {
  const CostEvaluator cost = CostEvaluator::lexicographic();
  EXPECT_TRUE(cost.is_lexicographic());
  EXPECT_TRUE(std::isinf(cost.infeasible_penalty()));
  EXPECT_EQ(cost.cost({0, 42.0}), 42.0);
  EXPECT_TRUE(std::isinf(cost.cost({1 * kFire, 0.0})));
  // Fewer infeasible fires first, whatever the quench time.
  EXPECT_TRUE(cost.at_least({1 * kFire, 1.0}, {0, 1e9}));
  EXPECT_FALSE(cost.at_least({0, 1e9}, {1 * kFire, 1.0}));
  // As many: the quench time decides, equal counting as "at least".
  EXPECT_TRUE(cost.at_least({1 * kFire, 120.0}, {1 * kFire, 120.0}));
  EXPECT_FALSE(cost.at_least({1 * kFire, 119.0}, {1 * kFire, 120.0}));
  EXPECT_TRUE(cost.at_least({1 * kFire, 121.0}, {1 * kFire, 120.0}));
  // Limits may be below zero (the plan's limit minus a route's prefix): still the pair order.
  EXPECT_TRUE(cost.at_least({0, 0.0}, {-1 * kFire, 500.0}));
  EXPECT_FALSE(cost.at_least({-1 * kFire, 0.0}, {0, -5.0}));
}

TEST(CostEvaluator, TermsOfARouteAreItsUnservedWeightAndQuench) {
  RouteResult r;
  r.infeasible = 2;
  r.unserved_weight = 3 * kFire;  // a fire of priority 1 and one of priority 2
  r.total_quench = 321.5;
  r.completion = 999;
  const CostTerms t = cost_terms(r);
  EXPECT_EQ(t.unserved, 3 * kFire);
  EXPECT_EQ(t.quench, 321.5);
}

}  // namespace
}  // namespace garst::search
