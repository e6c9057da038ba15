// Every operator's move, once applied, is what it claimed: the new routes' results are
// evaluate_route()'s, the plan's objective changes by the move's delta (against
// evaluate_objective() of the plans before and after), the move improves, only its routes
// change, the plan stays valid and every fire's place is where it is.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "garst/search/operator.hpp"
#include "search/random_plans.hpp"

namespace garst::search {
namespace {

bool improves(const Move& m, double penalty) {
  if (std::isinf(penalty))
    return m.delta_unserved < 0 || (m.delta_unserved == 0 && m.delta_quench < 0);
  return m.delta_quench + penalty * static_cast<double>(m.delta_unserved) / kPriorityUnit < 0;
}

void expect_places_match(const SearchPlan& plan, int fires) {
  std::vector<Place> expected(fires);
  for (int r = 0; r < plan.num_routes(); ++r)
    for (int k = 0; k < static_cast<int>(plan.route(r).size()); ++k)
      expected[plan.route(r)[k]] = {r, k};
  for (int f = 0; f < fires; ++f) {
    EXPECT_EQ(plan.where(f).route, expected[f].route) << "fire " << f;
    EXPECT_EQ(plan.where(f).pos, expected[f].pos) << "fire " << f;
  }
}

// Applies one move of `op` and checks it against the evaluator.
void check_move(const Scenario& s, SearchPlan& plan, const Move& m, InfeasiblePolicy policy) {
  const Routes before = plan.routes();
  const Objective ob = evaluate_objective(s, before, policy);
  EXPECT_TRUE(improves(m, plan.cost().infeasible_penalty()));
  plan.apply(m);
  const Routes& after = plan.routes();
  ASSERT_FALSE(validate_routes(s, after).has_value()) << *validate_routes(s, after);
  for (int r = 0; r < plan.num_routes(); ++r) {
    if (r == m.r1 || r == m.r2) continue;
    EXPECT_EQ(after[r], before[r]) << "route " << r << " changed";
  }
  testing::expect_same(evaluate_route(s, m.r1, after[m.r1], policy), m.after1);
  if (m.r2 >= 0) testing::expect_same(evaluate_route(s, m.r2, after[m.r2], policy), m.after2);
  const Objective oa = evaluate_objective(s, after, policy);
  EXPECT_EQ(oa.unserved_weight - ob.unserved_weight, m.delta_unserved);
  EXPECT_NEAR(oa.total_quench - ob.total_quench, m.delta_quench,
              1e-9 * std::max(1.0, ob.total_quench));
  expect_places_match(plan, s.num_fires());
}

TEST(Operators, EveryMoveChangesTheObjectiveByItsDeltaAsTheEvaluatorRecomputes) {
  Rng rng(11);
  const auto ops = default_operators();
  std::map<std::string, int> applied;
  for (int instance = 0; instance < 40; ++instance) {
    const Scenario s = testing::random_scenario(rng, 3, 14, 4, 600, 2000);
    const int n = s.num_fires(), m = s.num_uavs();
    for (const InfeasiblePolicy policy : {InfeasiblePolicy::skip, InfeasiblePolicy::visit}) {
      for (const double penalty : {double{INFINITY}, 30.0}) {
        const Routes start = testing::random_plan(rng, n, m, 0.85);
        for (const auto& op : ops) {
          SearchPlan plan(s, policy);
          plan.load(start, CostEvaluator(penalty));
          const bool to_uav = op->handles(Relation::uav);
          const int targets = to_uav ? m : n;
          for (int u = 0; u < n; ++u) {
            for (int t = 0; t < targets; ++t) {
              if (!to_uav && (t == u || !op->handles(relation_to_fire(plan, u, t)))) continue;
              const auto move = op->evaluate(plan, u, t);
              if (!move) continue;
              SCOPED_TRACE(std::string(op->name()) + " u=" + std::to_string(u) +
                           " target=" + std::to_string(t));
              check_move(s, plan, *move, policy);
              ++applied[op->name()];
            }
          }
        }
      }
    }
  }
  for (const auto& op : ops) EXPECT_GE(applied[op->name()], 20) << op->name() << " seldom applied";
}

}  // namespace
}  // namespace garst::search
