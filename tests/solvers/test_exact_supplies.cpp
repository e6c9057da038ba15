// Solver "exact" with tanks, batteries and stops (docs/exact.md#tanks-batteries-and-stops)
// against a brute force over a larger family than its own: every route of up to kItems items
// over the fires and the refill points, each fire at most twice, stops anywhere (several in a
// row, at the end, ones that refill nothing), visits with an empty tank or to a fire already
// out; for each split of the fires among the UAVs, the plan of each UAV's best route over its
// fires, scored whole by the evaluator. exact's plan must be at least as good as every such plan
// (its family, its cuts and its combination lose nothing), and be what it claims.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "garst/schedule/evaluator.hpp"
#include "garst/schedule/supplies.hpp"
#include "garst/solvers/exact.hpp"
#include "garst/solvers/solver.hpp"
#include "garst/util/error.hpp"
#include "solvers/random_instance.hpp"
#include "support/run.hpp"

namespace garst::exact_supplies_test {  // named: the unity build batches solver tests
namespace {

constexpr int kItems = 7;

// Each UAV's best route naming exactly each set of fires (nullopt: none), by enumeration.
std::vector<std::optional<Route>> best_routes(const Scenario& s, int uav) {
  const int n = s.num_fires(), symbols = n + s.num_points();
  std::vector<std::optional<Route>> best(std::size_t{1} << n);
  std::vector<Objective> value(best.size());
  Route route;
  std::vector<int> visits(n, 0);
  const auto consider = [&] {
    unsigned named = 0;
    for (const int item : route)
      if (!is_stop(item)) named |= 1u << item;
    Routes one(s.num_uavs());
    one[uav] = route;
    const Objective o = evaluate_objective(s, one);
    if (!best[named] || o < value[named]) best[named] = route, value[named] = o;
  };
  // Depth first; a fire named again needs a stop since its last visit (the evaluator's rule).
  const auto grow = [&](const auto& self) -> void {
    consider();
    if (static_cast<int>(route.size()) == kItems) return;
    for (int k = 0; k < symbols; ++k) {
      const int item = k < n ? k : stop_item(k - n);
      if (!is_stop(item)) {
        if (visits[item] == 2) continue;
        bool stop_since = false;
        for (auto it = route.rbegin(); it != route.rend() && *it != item; ++it)
          stop_since |= is_stop(*it);
        if (visits[item] == 1 && !stop_since) continue;
        ++visits[item];
      }
      route.push_back(item);
      self(self);
      route.pop_back();
      if (!is_stop(item)) --visits[item];
    }
  };
  grow(grow);
  return best;
}

Objective brute_force(const Scenario& s) {
  const int n = s.num_fires(), m = s.num_uavs();
  std::vector<std::vector<std::optional<Route>>> best(m);
  for (int i = 0; i < m; ++i) best[i] = best_routes(s, i);
  Objective out = evaluate_objective(s, Routes(m));
  int splits = 1;
  for (int j = 0; j < n; ++j) splits *= m + 1;  // each fire: no UAV, or one of them
  for (int code = 0; code < splits; ++code) {
    std::vector<unsigned> sets(m, 0);
    for (int j = 0, c = code; j < n; ++j, c /= m + 1)
      if (c % (m + 1) > 0) sets[c % (m + 1) - 1] |= 1u << j;
    Routes plan(m);
    bool reached = true;
    for (int i = 0; i < m && reached; ++i) {
      reached = best[i][sets[i]].has_value();
      if (reached) plan[i] = *best[i][sets[i]];
    }
    if (reached) out = std::min(out, evaluate_objective(s, plan));
  }
  return out;
}

bool at_least_as_good(const Objective& got, const Objective& oracle) {
  return !(oracle < got) || (got.battery_excess == oracle.battery_excess &&
                             got.unserved_weight == oracle.unserved_weight &&
                             got.total_quench <= oracle.total_quench * (1 + 1e-9));
}

TEST(ExactSupplies, NoPlanOfTheBruteForceBeatsIt) {
  int stops = 0, revisits = 0;
  std::int64_t cut = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Scenario s = testing::random_supplied_instance(seed, 3, 2);
    Rng rng(1);
    const SolveResult r = make_solver("exact")->solve(s, rng, {});
    ASSERT_FALSE(validate_routes(s, r.routes).has_value()) << seed;
    EXPECT_TRUE(r.report.proven_optimal.value()) << seed;
    const Objective got = evaluate_objective(s, r.routes), oracle = brute_force(s);
    EXPECT_TRUE(at_least_as_good(got, oracle))
        << "seed " << seed << ": exact " << got.total_quench << " s, " << got.infeasible
        << " unserved, excess " << got.battery_excess << "; brute force " << oracle.total_quench
        << ", " << oracle.infeasible << ", " << oracle.battery_excess;
    // What it claims is what its routes evaluate to.
    EXPECT_EQ(r.report.extra.at("infeasible").get<int>(), got.infeasible) << seed;
    EXPECT_DOUBLE_EQ(r.report.extra.at("total_quench_s").get<double>(), got.total_quench);
    // Never worse than greedy's rule, its incumbent.
    Rng g(1);
    EXPECT_FALSE(evaluate_objective(s, make_solver("greedy")->solve(s, g, {}).routes) < got);
    cut += r.report.extra.at("pruned").get<std::int64_t>();
    // Stops in the routes (the evaluation's also hold the flights home).
    bool stopped = false;
    for (const Route& route : r.routes)
      for (const int item : route) stopped |= is_stop(item);
    stops += stopped;
    for (const Route& route : r.routes)
      for (std::size_t k = 0; k < route.size(); ++k)
        for (std::size_t l = k + 1; l < route.size(); ++l)
          revisits += !is_stop(route[k]) && route[k] == route[l];
  }
  std::printf("exact's plans: %d with stops, %d revisits; %lld routes cut by the battery\n", stops,
              revisits, static_cast<long long>(cut));
  EXPECT_GT(stops, 0);  // the instances make stops worth their time
  EXPECT_GT(revisits, 0);
  EXPECT_GT(cut, 0);  // and the cut was tried
}

// A fire needs about 20 s of spraying and the tank holds 12 s: the optimum runs dry, refills at
// the water point beside the fire (2 s) and comes back; no plan without a revisit puts it out.
Scenario one_fire_two_visits() {
  ScenarioSpec spec;
  spec.bases = {{"home", 0, 0, 30}};
  spec.water_points = {{"lake", 120, 0, 2}};
  spec.uavs.resize(1);
  spec.uavs[0].base = "home";
  spec.uavs[0].tank_s = 12;
  spec.fires.resize(1);
  spec.fires[0].x = 100;
  spec.fires[0].initial_area = 300;
  return Scenario(spec);
}

TEST(ExactSupplies, ComesBackToAFireAfterARefill) {
  const Scenario s = one_fire_two_visits();
  ASSERT_GT(evaluate(s, {{0}}).schedule[0].quench_s, 11.9);  // runs dry without a stop
  ASSERT_FALSE(evaluate(s, {{0}}).fires[0].served);
  Rng rng(1);
  const SolveResult r = make_solver("exact")->solve(s, rng, {});
  EXPECT_EQ(r.routes, (Routes{{0, stop_item(1), 0}}));
  EXPECT_TRUE(evaluate(s, r.routes).fires[0].served);
  // One visit per fire is a smaller family: the fire is then lost.
  ExactLimits once;
  once.max_visits = 1;
  Rng rng1(1);
  EXPECT_FALSE(evaluate(s, ExactSolver(once).solve(s, rng1, {}).routes).fires[0].served);
}

// A UAV on the ground at base A, 2 km from base B, with a 2-minute battery; the fire is 100 m
// past B. Straight there it flies past its battery; a stop at B renews it on the way. (The walk
// once took every base stop of a UAV on the ground for one that refills nothing, and proved the
// empty plan optimal.)
TEST(ExactSupplies, AStopAtAnotherBaseRenewsTheBattery) {
  ScenarioSpec spec;
  spec.speed = 20;
  spec.bases = {{"A", 0, 0, 30}, {"B", 2000, 0, 30}};
  spec.uavs.resize(1);
  spec.uavs[0].base = "A";
  spec.uavs[0].endurance_s = 120;
  spec.fires.resize(1);
  spec.fires[0].x = 2100;
  spec.fires[0].initial_area = 180;
  const Scenario s(spec);
  ASSERT_GT(evaluate_objective(s, {{0}}).battery_excess, 0);
  const Objective via_b = evaluate_objective(s, {{stop_item(1), 0}});
  ASSERT_EQ(via_b.battery_excess, 0);
  ASSERT_EQ(via_b.infeasible, 0);
  Rng rng(1);
  const SolveResult r = make_solver("exact")->solve(s, rng, {});
  EXPECT_EQ(r.routes, (Routes{{stop_item(1), 0}}));
  EXPECT_TRUE(r.report.proven_optimal.value());
}

// The refusal counts only the stops that can refill something: a UAV with a battery and no tank
// gets nothing from a water point, so five of them add nothing to its routes.
TEST(ExactSupplies, CountsOnlyTheStopsThatRefillSomething) {
  ScenarioSpec spec;
  spec.bases = {{"home", 0, 0, 30}};
  for (int k = 0; k < 5; ++k)
    spec.water_points.push_back({"lake" + std::to_string(k), 100.0 * k, 300, 10});
  spec.uavs.resize(1);
  spec.uavs[0].base = "home";
  spec.uavs[0].endurance_s = 3600;
  spec.fires.resize(6);
  for (int j = 0; j < 6; ++j) spec.fires[j].x = 50 + 40.0 * j;
  const Scenario s(spec);
  // Σ_k 6!/(6−k)!·2^k over k = 1..6: straight or after the base, before each fire.
  constexpr std::int64_t kRoutes = 12 + 120 + 960 + 5760 + 23040 + 46080;
  ExactLimits limits;
  limits.max_supplied_routes = kRoutes - 1;
  Rng rng(1);
  try {
    ExactSolver(limits).solve(s, rng, {});
    ADD_FAILURE() << "not refused";
  } catch (const RefusedError& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(kRoutes) + " routes with one visit"),
              std::string::npos)
        << e.what();
  }
  limits.max_supplied_routes = kRoutes;
  EXPECT_TRUE(ExactSolver(limits).solve(s, rng, {}).report.proven_optimal.value());
}

TEST(ExactSupplies, RefusesWhatIsOutOfReachAndStopsWithoutAClaim) {
  // Its routes with one visit per fire: straight, or after a stop at either point: 3.
  const Scenario s = one_fire_two_visits();
  ExactLimits tiny;
  tiny.max_supplied_routes = 2;
  Rng rng(1);
  EXPECT_THROW(ExactSolver(tiny).solve(s, rng, {}), RefusedError);
  SolveOptions limited;
  limited.time_limit_s = 60;  // a limit: it walks until the route limit, then answers
  const SolveResult r = ExactSolver(tiny).solve(s, rng, limited);
  EXPECT_FALSE(r.report.proven_optimal.value());
  EXPECT_EQ(r.report.extra.at("reason"), "route limit reached");
  EXPECT_FALSE(validate_routes(s, r.routes).has_value());
  ExactLimits crews;
  crews.crews = true;
  EXPECT_THROW(ExactSolver(crews).solve(s, rng, {}), RefusedError);
  // Past 16 fires, even with a time limit: its tables hold 2^n sets.
  ScenarioSpec many = s.spec();
  many.fires.resize(17, many.fires[0]);
  for (int j = 0; j < 17; ++j) many.fires[j].x = 100 + 10.0 * j;
  EXPECT_THROW(ExactSolver().solve(Scenario(many), rng, limited), RefusedError);
}

}  // namespace
}  // namespace garst::exact_supplies_test
