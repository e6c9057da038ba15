// The route bound of docs/bound.md#the-route-bound against independent derivations: a brute force
// over every plan (with heterogeneous UAVs and fires, and priorities), exact's proven optimum,
// and a hand computation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "garst/model/generator.hpp"
#include "garst/model/physics.hpp"
#include "garst/solvers/bound.hpp"
#include "garst/solvers/exact.hpp"
#include "garst/solvers/greedy.hpp"
#include "garst/solvers/route_bound.hpp"
#include "garst/solvers/solver.hpp"
#include "solvers/brute_force.hpp"
#include "solvers/random_instance.hpp"

namespace garst::route_bound_test {  // named: the unity build batches solver tests
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using testing::random_small_instance;  // solvers/random_instance.hpp

// Every plan of single-UAV routes by brute force, as (served weight, least quench) pairs: per UAV
// and set, the least quench over the orders that serve every fire of the set in time (a plan
// with a late task is the plan without it); then every assignment of fires to UAVs or nobody.
struct PlanValue {
  std::int64_t served_weight = 0;
  double quench = 0;
};
std::vector<PlanValue> every_plan(const Scenario& s) {
  const int n = s.num_fires(), m = s.num_uavs();
  const std::vector<std::vector<double>> best = testing::least_quench_per_uav_set(s);
  std::vector<PlanValue> plans;
  std::vector<int> owner(n, 0);
  for (;;) {
    std::vector<unsigned> sets(m, 0);
    PlanValue p;
    for (int j = 0; j < n; ++j)
      if (owner[j] < m) sets[owner[j]] |= 1u << j, p.served_weight += s.weight(j);
    for (int i = 0; i < m; ++i) p.quench += best[i][sets[i]];
    if (p.quench < kInf) plans.push_back(p);
    int j = 0;
    while (j < n && ++owner[j] > m) owner[j++] = 0;
    if (j == n) break;
  }
  return plans;
}

double least_quench_serving_at_least(const std::vector<PlanValue>& plans, std::int64_t weight) {
  double least = kInf;
  for (const PlanValue& p : plans)
    if (p.served_weight >= weight) least = std::min(least, p.quench);
  return least;
}

// A plan to certify: greedy's, or every route cut short (so that the certified served weight
// varies, and the master starts from columns that are far from the optimum).
Routes plan_for(const Scenario& s, std::uint64_t seed) {
  Routes routes = greedy_routes(s);
  if (seed % 3 == 0)
    for (Route& r : routes)
      if (r.size() > 1) r.resize(r.size() / 2);
  return routes;
}

TEST(RouteBound, NeverAboveTheBruteForceOptimumWithHeterogeneousRatesAndPriorities) {
  if (!route_bound_available()) GTEST_SKIP() << "built without CLP";
  int converged = 0, closer_than_slots = 0;
  for (std::uint64_t seed = 1; seed <= 160; ++seed) {
    const Scenario s = random_small_instance(seed, 6, 3, seed % 2 == 0, seed % 4 < 2, seed % 5 < 2);
    const std::vector<PlanValue> plans = every_plan(s);
    const Routes routes = plan_for(s, seed);
    const Objective plan = evaluate_objective(s, routes);
    const std::int64_t weight = s.total_weight() - plan.unserved_weight;
    const double least = least_quench_serving_at_least(plans, weight);
    ASSERT_LT(least, kInf) << "seed " << seed;  // the plan itself is one
    for (const int ng : {1, 3, 12}) {
      RouteBoundLimits limits;
      limits.ng_size = ng;
      const RouteBound b = route_lower_bound(s, routes, weight, limits);
      ASSERT_TRUE(b.available) << "seed " << seed;
      EXPECT_LE(b.quench_at_least, least * (1 + 1e-12)) << "seed " << seed << " ng " << ng;
      EXPECT_GE(b.quench_at_least, 0.0);
      converged += b.converged;
      if (ng == 12 && s.unit_priorities())
        closer_than_slots +=
            b.quench_at_least > plan_lower_bound(s).quench_for(s.num_fires() - plan.infeasible);
    }
  }
  EXPECT_GT(converged, 400);         // of 480: the LP is solved, not stopped
  EXPECT_GT(closer_than_slots, 20);  // a regression to a weak bound fails here
}

// The count stage never says fewer fires can be served than some plan serves, and on tight
// instances it often proves the plan's count (here: the brute-force optimum's) optimal.
TEST(RouteBound, CountStageNeverBelowTheMostFiresAnyPlanServes) {
  if (!route_bound_available()) GTEST_SKIP() << "built without CLP";
  int proved = 0, with_unserved = 0;
  for (std::uint64_t seed = 2000; seed < 2120; ++seed) {
    const Scenario s = random_small_instance(seed, 6, 3, true, seed % 2 == 0);
    int most = 0;
    for (const PlanValue& p : every_plan(s))
      most = std::max(most, static_cast<int>(p.served_weight / kPriorityUnit));
    const Routes routes = plan_for(s, seed);
    const Objective plan = evaluate_objective(s, routes);
    const RouteBound b = route_count_bound(s, routes, s.num_fires() - plan.infeasible);
    ASSERT_TRUE(b.available) << "seed " << seed;
    EXPECT_GE(b.served_at_most, most) << "seed " << seed;
    EXPECT_LE(b.served_at_most, s.num_fires()) << "seed " << seed;
    with_unserved += most < s.num_fires();
    proved += most < s.num_fires() && b.served_at_most == most;
  }
  EXPECT_GT(with_unserved, 20);  // the tight family really leaves fires out
  EXPECT_GT(proved, with_unserved / 2);
}

// With elementary pricing (every neighbourhood all fires) the LP over routes is at least the LP
// over exact's sets, and exact's plan is integral: the bound sits just below the optimum.
TEST(RouteBound, NeverAboveExactsOptimumAndCloseToIt) {
  if (!route_bound_available()) GTEST_SKIP() << "built without CLP";
  std::vector<double> ratio;
  for (std::uint64_t seed = 300; seed < 340; ++seed) {
    Rng draw(seed);
    GeneratorOptions o;
    o.fires = draw.uniform_int(8, 12);
    o.uavs = draw.uniform_int(2, 4);
    o.spread_rate = seed % 2 ? 0.07 : 0.1;
    const Scenario s(generate_scenario(o, draw));
    Rng rng(1);
    const Routes opt = ExactSolver().solve(s, rng, {}).routes;
    const Objective value = evaluate_objective(s, opt);
    // Certifying the optimum itself: the bound is over plans serving as many fires.
    const RouteBound b =
        route_lower_bound(s, opt, s.total_weight() - value.unserved_weight, RouteBoundLimits{});
    ASSERT_TRUE(b.available);
    EXPECT_TRUE(b.converged) << "seed " << seed;
    EXPECT_LE(b.quench_at_least, value.total_quench * (1 + 1e-12)) << "seed " << seed;
    if (value.total_quench > 0) ratio.push_back(b.quench_at_least / value.total_quench);
  }
  std::sort(ratio.begin(), ratio.end());
  ASSERT_FALSE(ratio.empty());
  EXPECT_GT(ratio[ratio.size() / 2], 0.97);  // the median gap is below 3 %
}

// Hand computation. One UAV at the origin (20 m/s), fire 0 at (100, 0), fire 1 at (200, 0).
// Serving both takes one route with both (the UAV row ≤ 1 and the count row ≥ 2 force
// x_01 + x_10 = 1 in the LP), so the LP value is the better order, here 0 → 1:
// Q0(5) + Q1(10 + Q0(5)). Serving one: the cheaper single fire, Q0(5).
TEST(RouteBound, EqualsAHandComputationOnTwoFires) {
  if (!route_bound_available()) GTEST_SKIP() << "built without CLP";
  ScenarioSpec spec;
  spec.spread_rate = 0.01;
  spec.uavs = {{0, 0, {}, {}}};
  spec.fires = {{100, 0, 100, {}, {}}, {200, 0, 100, {}, {}}};
  const Scenario s(spec);
  const auto quench = [&](int fire, double t) {
    return physics::quench_time(s.area_at(fire, t), s.quench_rate(0), s.spread_rate(fire));
  };
  const double both = quench(0, 5.0) + quench(1, 10.0 + quench(0, 5.0));
  const RouteBound b2 = route_lower_bound(s, {{1, 0}}, 2 * kPriorityUnit);
  ASSERT_TRUE(b2.converged);
  EXPECT_NEAR(b2.quench_at_least, both, 1e-8 * both);
  const RouteBound b1 = route_lower_bound(s, {{1}}, kPriorityUnit);
  EXPECT_NEAR(b1.quench_at_least, quench(0, 5.0), 1e-8 * both);
}

// The certificate: "routes" where it is stronger, the slot bound's where no time is left, and
// "none" for a plan with crews.
TEST(RouteBound, CertifyPlanNamesItsMethod) {
  if (!route_bound_available()) GTEST_SKIP() << "built without CLP";
  Rng rng(11);
  GeneratorOptions o;
  o.fires = 12;
  o.uavs = 3;
  const Scenario s(generate_scenario(o, rng));
  const PlanBound slots = plan_lower_bound(s);
  const Routes routes = greedy_routes(s);
  const Objective plan = evaluate_objective(s, routes);
  const PlanCertificate c = certify_plan(s, slots, routes, plan, false, RouteBoundLimits{});
  EXPECT_EQ(c.method, "routes");
  EXPECT_GT(c.quench_time_s_at_least, certify(s, slots, plan).quench_time_s_at_least);
  EXPECT_NEAR(c.gap, (plan.total_quench - c.quench_time_s_at_least) / plan.total_quench, 1e-12);
  RouteBoundLimits none;
  none.time_limit_s = 0;
  const PlanCertificate short_budget = certify_plan(s, slots, routes, plan, false, none);
  EXPECT_EQ(short_budget.method, slots.method + " (no time left for the route bound)");
  EXPECT_EQ(short_budget.quench_time_s_at_least, certify(s, slots, plan).quench_time_s_at_least);
  const PlanCertificate crews = certify_plan(s, slots, routes, plan, true, RouteBoundLimits{});
  EXPECT_EQ(crews.method.rfind("none", 0), 0u);
}

}  // namespace
}  // namespace garst::route_bound_test
