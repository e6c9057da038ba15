// Incremental route evaluation against the one evaluator: for thousands of random routes and
// random changes from a random position, RouteCache must give exactly what evaluate_route()
// gives for the changed route, re-simulated from scratch; and its pruning may only reject a
// route whose full cost really reaches the limit.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "garst/model/generator.hpp"
#include "garst/model/physics.hpp"
#include "garst/schedule/evaluator.hpp"
#include "garst/search/route_cache.hpp"
#include "search/random_plans.hpp"

namespace garst::search {
namespace {

// A random scenario, half the time heterogeneous (own speeds, quench and spread rates), spread
// over an area large enough that some tasks are infeasible.
Scenario random_scenario(Rng& rng, int fires, int uavs) {
  GeneratorOptions g;
  g.fires = fires;
  g.uavs = uavs;
  g.width = g.height = rng.uniform(800, 3000);
  ScenarioSpec spec = generate_scenario(g, rng);
  if (rng.bernoulli(0.5)) {
    for (auto& u : spec.uavs) {
      u.speed = rng.uniform(10, 30);
      u.quench_rate = rng.uniform(15, 25);
    }
    for (auto& f : spec.fires) f.spread_rate = rng.uniform(0.04, 0.1);
  }
  return Scenario(spec);
}

// A random sequence of distinct fires of random length.
std::vector<int> random_route(Rng& rng, int fires, int max_length) {
  std::vector<int> all(fires);
  for (int f = 0; f < fires; ++f) all[f] = f;
  rng.shuffle(std::span<int>(all));
  all.resize(rng.uniform_int(0, std::min(fires, max_length)));
  return all;
}

bool at_or_above(const RouteResult& r, const CostLimit& limit) {
  const double penalty = limit.cost.infeasible_penalty();
  // Written out by hand: the unserved weight in units of one fire of priority 1.
  const double unserved = static_cast<double>(r.unserved_weight) / kPriorityUnit;
  const double limit_unserved = static_cast<double>(limit.at.unserved) / kPriorityUnit;
  if (std::isinf(penalty))
    return r.unserved_weight > limit.at.unserved ||
           (r.unserved_weight == limit.at.unserved && r.total_quench >= limit.at.quench);
  return r.total_quench + penalty * unserved >= limit.at.quench + penalty * limit_unserved;
}

TEST(RouteCache, EveryIncrementalValueEqualsAFullReevaluation) {
  Rng rng(2024);
  int cases = 0, pruned = 0, infeasible_seen = 0;
  for (int instance = 0; instance < 60; ++instance) {
    const int n = rng.uniform_int(1, 25), m = rng.uniform_int(1, 4);
    const Scenario s = random_scenario(rng, n, m);
    for (const InfeasiblePolicy policy : {InfeasiblePolicy::skip, InfeasiblePolicy::visit}) {
      for (int trial = 0; trial < 40; ++trial, ++cases) {
        const int uav = rng.uniform_int(0, m - 1);
        const std::vector<int> route = random_route(rng, n, 12);
        RouteCache cache;
        cache.rebuild(s, uav, route, policy);
        ASSERT_EQ(cache.size(), static_cast<int>(route.size()));
        testing::expect_same(cache.total(), evaluate_route(s, uav, route, policy));
        infeasible_seen += cache.total().infeasible > 0;

        // Every prefix total is the evaluation of the prefix.
        const int k = rng.uniform_int(0, cache.size());
        testing::expect_same(cache.result_before(k),
                             evaluate_route(s, uav, std::span<const int>(route).first(k), policy));

        // Replace positions [k, end) by a random tail (fires may repeat the prefix's: the
        // simulation does not care, and that makes more varied cases).
        const std::vector<int> tail = random_route(rng, n, 8);
        std::vector<int> changed(route.begin(), route.begin() + k);
        changed.insert(changed.end(), tail.begin(), tail.end());
        const RouteResult full = evaluate_route(s, uav, changed, policy);
        testing::expect_same(cache.with_tail(s, k, tail), full);

        // Pruned evaluation: a limit around the true cost, lexicographic or penalised.
        CostLimit limit;
        limit.cost = CostEvaluator(rng.bernoulli(0.5) ? INFINITY : rng.uniform(0.1, 1000));
        limit.at.unserved = full.unserved_weight + kPriorityUnit * rng.uniform_int(-1, 1);
        limit.at.quench = full.total_quench * rng.uniform(0.5, 1.5);
        const auto bounded = cache.with_tail(s, k, tail, limit);
        if (bounded) {
          testing::expect_same(*bounded, full);
          EXPECT_FALSE(at_or_above(full, limit));
        } else {
          ++pruned;
          EXPECT_TRUE(at_or_above(full, limit));
        }
      }
    }
  }
  // The cases really exercised both branches.
  EXPECT_GT(pruned, cases / 10);
  EXPECT_LT(pruned, cases * 9 / 10);
  EXPECT_GT(infeasible_seen, cases / 20);
}

// The step function against a hand computation from the physics formulas alone (not the
// scenario's precomputed constants): one UAV at the origin, fires at (400, 0) and (400, 300),
// v = 20 m/s, φq = 20 m²/s, φs = 0.07 m/s.
TEST(RouteCache, AdvanceMatchesTheDefinitionOnAHandCase) {
  ScenarioSpec spec;
  spec.uavs = {{0, 0, {}, {}}};
  spec.fires = {{400, 0, 100, {}, {}}, {400, 300, 50, {}, {}}};
  const Scenario s(spec);
  // First task: start 400/20 = 20 s; Q from the area then.
  const double start1 = 20.0;
  const double q1 = physics::quench_time(physics::area_at(100, 0.07, start1), 20, 0.07);
  // Second: leaves fire 0 when its quench ends, flies 300 m (15 s).
  const double start2 = start1 + q1 + 15.0;
  const double q2 = physics::quench_time(physics::area_at(50, 0.07, start2), 20, 0.07);

  RouteState state = route_start(s, 0);
  const TaskStep a = advance(s, 0, state, 0, InfeasiblePolicy::skip);
  EXPECT_TRUE(a.feasible);
  EXPECT_NEAR(a.start, start1, 1e-9);
  EXPECT_NEAR(a.quench, q1, 1e-9 * q1);
  const TaskStep b = advance(s, 0, state, 1, InfeasiblePolicy::skip);
  EXPECT_NEAR(b.start, start2, 1e-9);
  EXPECT_NEAR(b.quench, q2, 1e-9 * q2);
  EXPECT_NEAR(state.free, start2 + q2, 1e-9);
  EXPECT_EQ(state.at, garst::Place::at_fire(1));
}

// Skip vs visit: a task past its deadline leaves the state alone under skip, and moves the UAV
// there (free on arrival) under visit.
TEST(RouteCache, InfeasibleStepFollowsThePolicy) {
  ScenarioSpec spec;
  spec.uavs = {{0, 0, {}, {}}};
  // Far away: 100 km takes 5000 s, far past any deadline with φs = 0.07 (T_d ≈ 700 s here).
  spec.fires = {{100000, 0, 100, {}, {}}};
  const Scenario s(spec);
  ASSERT_LT(s.deadline(0, 0), 5000.0);
  RouteState skip_state = route_start(s, 0), visit_state = skip_state;
  EXPECT_FALSE(advance(s, 0, skip_state, 0, InfeasiblePolicy::skip).feasible);
  EXPECT_EQ(skip_state.at, garst::Place::start());
  EXPECT_EQ(skip_state.free, 0.0);
  const TaskStep v = advance(s, 0, visit_state, 0, InfeasiblePolicy::visit);
  EXPECT_FALSE(v.feasible);
  EXPECT_EQ(v.quench, 0.0);
  EXPECT_EQ(visit_state.at, garst::Place::at_fire(0));
  EXPECT_NEAR(visit_state.free, 5000.0, 1e-9);
}

}  // namespace
}  // namespace garst::search
