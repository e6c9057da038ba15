// memetic with water and batteries (docs/memetic.md#refill-stops) against exact's optimum with
// supplies (docs/exact.md#tanks-batteries-and-stops: plans that may come back to a fire after a
// refill) and a brute force over every plan without revisits on tiny instances: each fire
// unassigned or given to a UAV, every order of each route, and before each fire no stop or a
// stop at either refill point. memetic never beats exact, and may beat the brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "garst/schedule/evaluator.hpp"
#include "garst/schedule/supplies.hpp"
#include "garst/solvers/solver.hpp"
#include "solvers/random_instance.hpp"

namespace garst::memetic_supplies_test {  // named: the unity build batches solver tests
namespace {

Scenario tiny_supplied_instance(std::uint64_t seed) {
  return testing::random_supplied_instance(seed, 4, 2);
}

bool same_objective(const Objective& a, const Objective& b) {
  return a.battery_excess == b.battery_excess && a.unserved_weight == b.unserved_weight &&
         std::abs(a.total_quench - b.total_quench) <= 1e-9 * std::max(1.0, b.total_quench);
}

bool at_least_as_good(const Objective& got, const Objective& oracle) {
  return !(oracle < got) || (got.battery_excess == oracle.battery_excess &&
                             got.unserved_weight == oracle.unserved_weight &&
                             got.total_quench <= oracle.total_quench * (1 + 1e-9));
}

// The best plan without revisits, by enumeration.
Objective brute_force(const Scenario& s) {
  const int n = s.num_fires(), m = s.num_uavs(), items = s.num_points() + 1;
  Objective best = evaluate_objective(s, Routes(m));
  // Every stop choice for one UAV's order: item 0 none, k + 1 point k, before each fire.
  auto plans_of = [&](const std::vector<int>& order, std::vector<Route>& out) {
    const int len = static_cast<int>(order.size());
    int combos = 1;
    for (int k = 0; k < len; ++k) combos *= items;
    for (int c = 0; c < combos; ++c) {
      Route r;
      for (int k = 0, code = c; k < len; ++k, code /= items) {
        if (code % items > 0) r.push_back(stop_item(code % items - 1));
        r.push_back(order[k]);
      }
      out.push_back(std::move(r));
    }
  };
  int assignments = 1;
  for (int j = 0; j < n; ++j) assignments *= m + 1;
  for (int a = 0; a < assignments; ++a) {
    std::vector<std::vector<int>> fires(m);
    for (int j = 0, code = a; j < n; ++j, code /= m + 1)
      if (code % (m + 1) > 0) fires[code % (m + 1) - 1].push_back(j);
    // Every route of each UAV: its orders, each with every choice of stops.
    std::vector<std::vector<Route>> options(m);
    for (int i = 0; i < m; ++i) {
      std::sort(fires[i].begin(), fires[i].end());
      do plans_of(fires[i], options[i]);
      while (std::next_permutation(fires[i].begin(), fires[i].end()));
    }
    // Routes are independent: the best plan takes each UAV's best route.
    Routes plan(m);
    for (int i = 0; i < m; ++i) {
      Objective best_route;
      bool first = true;
      for (const Route& r : options[i]) {
        Routes one(m);
        one[i] = r;
        const Objective o = evaluate_objective(s, one);
        if (first || o < best_route) best_route = o, plan[i] = r, first = false;
      }
    }
    best = std::min(best, evaluate_objective(s, plan));
  }
  return best;
}

// The figure (docs/memetic.md#refill-stops): memetic against exact's optimum over plans
// that may come back to a fire (docs/exact.md#tanks-batteries-and-stops), on 100 tiny instances.
TEST(MemeticSupplies, OptimalOnAlmostEveryTinyInstance) {
  constexpr int kInstances = 100;
  int optimal = 0, at_or_below_brute = 0;
  for (std::uint64_t seed = 1; seed <= kInstances; ++seed) {
    const Scenario s = tiny_supplied_instance(seed);
    Rng exact_rng(1);
    const Routes exact_plan = make_solver("exact")->solve(s, exact_rng, {}).routes;
    const Objective best = evaluate_objective(s, exact_plan);
    SolveOptions options;
    options.evaluation_limit = 20'000;
    Rng rng(seed);
    const Routes plan = make_solver("memetic")->solve(s, rng, options).routes;
    ASSERT_FALSE(validate_routes(s, plan)) << seed;
    const Objective got = evaluate_objective(s, plan);
    EXPECT_FALSE(got < best && !same_objective(got, best)) << seed;  // exact's is the optimum
    at_or_below_brute += at_least_as_good(got, brute_force(s));
    const bool ok = same_objective(got, best);
    optimal += ok;
    if (!ok)
      std::printf("seed %d: memetic %.3f s, %d unserved, excess %.1f; exact %.3f, %d, %.1f\n",
                  static_cast<int>(seed), got.total_quench, got.infeasible, got.battery_excess,
                  best.total_quench, best.infeasible, best.battery_excess);
  }
  std::printf(
      "memetic optimal on %d of %d instances, at or below the best plan without "
      "revisits on %d\n",
      optimal, kInstances, at_or_below_brute);
  EXPECT_GE(optimal, 95);
  EXPECT_GE(at_or_below_brute, 90);
}

// docs/memetic.md#refill-stops: memetic's plan is never worse than greedy's rule (greedy's fires
// with the refill rule's stops), whatever the instance.
TEST(MemeticSupplies, NeverWorseThanGreedysRule) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Scenario plain = testing::random_small_instance(seed, 12, 3, seed % 2 == 0, true);
    ScenarioSpec spec = plain.spec();
    spec.bases = {{"base", 500, 500, 60}};
    spec.water_points = {{"lake", 100, 900, 20}};
    for (UavSpec& u : spec.uavs) {
      u.tank_s = 20 + 5.0 * static_cast<double>(seed % 5);
      if (seed % 3 == 0) u.endurance_s = 900;
    }
    const Scenario s(spec);
    SolveOptions options;
    options.evaluation_limit = 5'000;
    Rng a(seed), b(seed);
    const Routes memetic = make_solver("memetic")->solve(s, a, options).routes;
    const Routes greedy = make_solver("greedy")->solve(s, b, options).routes;
    EXPECT_FALSE(evaluate_objective(s, greedy) < evaluate_objective(s, memetic)) << seed;
  }
}

// A fire no plan can put out costs a plan nothing to visit, but the visit spends the water and
// battery the UAV carries (docs/memetic.md#refill-stops): no solver sends a UAV to it. Fire a
// needs about 20 s of spraying, the tank holds 5 s, and the only refill (600 s at the base) lets
// it pass its critical area; fire b needs under 2 s.
TEST(SuppliedSolvers, NoSolverSpraysAFireItCannotPutOut) {
  ScenarioSpec spec;
  spec.bases = {{"home", 0, 0, 600}};
  spec.uavs.resize(1);
  spec.uavs[0].base = "home";
  spec.uavs[0].tank_s = 5;
  spec.fires.resize(2);
  spec.fires[0].x = 100;
  spec.fires[0].initial_area = 300;
  spec.fires[1].x = 200;
  spec.fires[1].initial_area = 20;
  const Scenario s(spec);
  // What makes a hopeless: alone it runs the tank dry, and coming back after the refill is late.
  const Evaluation alone = evaluate(s, {{0, stop_item(0), 0}});
  ASSERT_TRUE(alone.schedule[0].tank_empty);
  ASSERT_FALSE(alone.fires[0].served);
  for (const std::string& solver : solver_names()) {
    SolveOptions options;
    options.evaluation_limit = 5'000;
    Rng rng(1);
    const Routes routes = make_solver(solver)->solve(s, rng, options).routes;
    EXPECT_EQ(routes, (Routes{{1}})) << solver;
  }
}

}  // namespace
}  // namespace garst::memetic_supplies_test
