// Route-group re-optimisation (memetic's exact neighbourhood over a few routes): a group that
// holds the whole mission reaches the brute-force optimum; with smaller groups the plan never
// gets worse and every group ends optimal for its own fires and the unserved ones;
// groups are the nearest UAVs whose routes fit; a DP over its label limit changes nothing.
// The oracle is brute_force.hpp's enumeration of every assignment and order, not the set DP.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <span>

#include "garst/model/generator.hpp"
#include "garst/solvers/memetic_regroup.hpp"
#include "solvers/brute_force.hpp"

namespace garst {
namespace {

using testing::brute_force_optimum;
using testing::same_objective;

// From the paper's spread rate to tight deadlines by default; faster still when asked, so that
// good plans leave fires unserved.
Scenario small_scenario(Rng& rng, int fires_low, int fires_high, int uavs_high,
                        double spread_high = 0.12) {
  GeneratorOptions g;
  g.fires = rng.uniform_int(fires_low, fires_high);
  g.uavs = rng.uniform_int(1, uavs_high);
  g.spread_rate = rng.uniform(0.05, spread_high);
  return Scenario(generate_scenario(g, rng));
}

// Each fire to none with probability `left_out`, else to a random UAV, in a random order.
Routes random_plan(const Scenario& s, Rng& rng, double left_out = 0.3) {
  Routes routes(s.num_uavs());
  for (int f = 0; f < s.num_fires(); ++f)
    if (!rng.bernoulli(left_out)) routes[rng.uniform_int(0, s.num_uavs() - 1)].push_back(f);
  for (Route& r : routes) rng.shuffle(std::span<int>(r));
  return routes;
}

// Every fire near every UAV and every other fire: the group's candidates are then all the
// fires in no route that one of its UAVs can reach in time.
search::Neighbours all_near(const Scenario& s) {
  return search::granular_neighbours(s, s.num_fires() - 1, s.num_uavs());
}

// A fire in no route that some UAV of `group` can reach in time from its start: what makes a
// group worth re-optimising (the repair aims at the count).
bool has_reachable_unrouted(const Scenario& s, const Routes& routes,
                            const std::vector<int>& group) {
  for (int f = 0; f < s.num_fires(); ++f) {
    bool routed = false;
    for (const Route& r : routes) routed = routed || std::count(r.begin(), r.end(), f) > 0;
    if (routed) continue;
    for (const int u : group)
      if (next_task(s, u, route_start(s, u), f).feasible) return true;
  }
  return false;
}

TEST(RouteGroups, AGroupOfTheWholeMissionFindsTheBruteForceOptimum) {
  Rng rng(7);
  int with_unserved = 0, from_random = 0;
  for (int i = 0; i < 60; ++i) {
    const Scenario s = small_scenario(rng, 3, 7, 3);
    const search::Neighbours near = all_near(s);
    const Objective optimum = brute_force_optimum(s);
    with_unserved += optimum.infeasible > 0;
    std::vector<int> everyone(s.num_uavs());
    std::iota(everyone.begin(), everyone.end(), 0);
    // From nothing served and from a random plan: the DP does not depend on where it starts. A
    // plan with no reachable fire outside its routes is left as it is.
    for (Routes routes : {Routes(s.num_uavs()), random_plan(s, rng)}) {
      const Routes before = routes;
      const RouteGroups groups(s, near, {s.num_uavs(), s.num_fires(), 1'000'000});
      groups.improve(routes, InfeasiblePolicy::skip, Stopwatch{});
      ASSERT_FALSE(validate_routes(s, routes).has_value());
      if (has_reachable_unrouted(s, before, everyone)) {
        EXPECT_TRUE(same_objective(evaluate_objective(s, routes), optimum)) << "instance " << i;
        from_random += !before[0].empty() || s.num_uavs() > 1;
      } else {
        EXPECT_EQ(routes, before) << "instance " << i;
      }
    }
  }
  EXPECT_GT(with_unserved, 5);  // the set has optima that leave fires unserved
  EXPECT_GT(from_random, 30);
}

// The brute-force optimum of UAVs `group` serving `fires` alone (a scenario with only those).
Objective sub_problem_optimum(const Scenario& s, const std::vector<int>& group,
                              const std::vector<int>& fires) {
  ScenarioSpec spec = s.spec();
  spec.uavs.clear();
  for (const int u : group) spec.uavs.push_back(s.spec().uavs[u]);
  spec.fires.clear();
  for (const int f : fires) spec.fires.push_back(s.spec().fires[f]);
  return brute_force_optimum(Scenario(spec));
}

// What the routes of `group` do with `fires` (their own and others): infeasible counts every
// fire of `fires` they do not serve.
Objective group_value(const Scenario& s, const Routes& routes, const std::vector<int>& group,
                      int fires) {
  Objective value{0, fires, 0};
  for (const int u : group) {
    const RouteResult r = evaluate_route(s, u, routes[u]);
    value.infeasible -= static_cast<int>(routes[u].size()) - r.infeasible;
    value.total_quench += r.total_quench;
  }
  value.unserved_weight = value.infeasible * kPriorityUnit;  // these scenarios weigh fires 1
  return value;
}

// Groups of `size`, with room for every fire: improve() ends when no group improves, so every
// group of the final plan with an unserved fire in reach serves its routes' fires and the
// unserved ones as well as a brute force over them.
void expect_every_group_optimal(int size, std::uint64_t seed) {
  Rng rng(seed);
  int improved = 0, groups_checked = 0;
  for (int i = 0; i < 100; ++i) {
    const Scenario s = small_scenario(rng, 6, 8, 3, 0.3);
    Routes routes = random_plan(s, rng, 0.6);
    const Objective before = evaluate_objective(s, routes);
    const search::Neighbours near = all_near(s);
    const RouteGroups groups(s, near, {size, s.num_fires(), 1'000'000});
    groups.improve(routes, InfeasiblePolicy::skip, Stopwatch{});
    ASSERT_FALSE(validate_routes(s, routes).has_value());
    const Objective after = evaluate_objective(s, routes);
    EXPECT_FALSE(before < after) << "instance " << i;
    improved += after < before;
    std::vector<char> routed(s.num_fires(), 0);
    for (const Route& r : routes)
      for (const int f : r) routed[f] = 1;
    for (int u = 0; u < s.num_uavs(); ++u) {
      const std::vector<int> group = groups.group_of(routes, u);
      EXPECT_EQ(static_cast<int>(group.size()), std::min(size, s.num_uavs()));
      std::vector<int> fires;
      for (const int g : group) fires.insert(fires.end(), routes[g].begin(), routes[g].end());
      for (int f = 0; f < s.num_fires(); ++f)
        if (!routed[f]) fires.push_back(f);
      if (!has_reachable_unrouted(s, routes, group)) continue;  // skipped by rule
      const Objective value = group_value(s, routes, group, static_cast<int>(fires.size()));
      EXPECT_TRUE(same_objective(value, sub_problem_optimum(s, group, fires)))
          << "instance " << i << ", group of UAV " << u;
      ++groups_checked;
    }
  }
  EXPECT_GT(improved, 50);  // random plans are far from optimal: most get better
  EXPECT_GT(groups_checked, 40);
}

TEST(RouteGroups, EveryPairOfTheResultIsOptimalForItsFiresAndTheUnservedOnes) {
  expect_every_group_optimal(2, 11);
}

TEST(RouteGroups, EveryRouteOfTheResultIsOptimalForItsFiresAndTheUnservedOnes) {
  expect_every_group_optimal(1, 5);
}

// Four UAVs on a line at x = 0, 100, 1000, 1100: a group is the UAV and the nearest others whose
// routes fit within max_fires.
TEST(RouteGroups, AGroupIsTheNearestUavsWhoseRoutesFit) {
  ScenarioSpec spec;
  for (const double x : {0.0, 100.0, 1000.0, 1100.0}) {
    UavSpec uav;
    uav.x = x;
    spec.uavs.push_back(uav);
  }
  for (int f = 0; f < 8; ++f) {
    FireSpec fire;
    fire.x = 50.0 * f;
    fire.y = 500;
    fire.initial_area = 50;
    spec.fires.push_back(fire);
  }
  const Scenario s(spec);
  const search::Neighbours near = all_near(s);
  const RouteGroups groups(s, near, {2, 4, 1'000'000});
  const Routes routes{{0}, {1, 2, 3, 4}, {5, 6}, {7}};
  EXPECT_EQ(groups.group_of(routes, 3), (std::vector<int>{2, 3}));  // UAV 2 is nearest
  // UAV 1 is nearest to UAV 0 but 1 + 4 fires do not fit; UAV 2 is next.
  EXPECT_EQ(groups.group_of(routes, 0), (std::vector<int>{0, 2}));
  EXPECT_EQ(groups.group_of(routes, 1), (std::vector<int>{1}));  // nothing fits beside its 4
  const RouteGroups triples(s, near, {3, 8, 1'000'000});
  EXPECT_EQ(triples.group_of(routes, 2), (std::vector<int>{1, 2, 3}));  // 3 then 1, 7 fires
}

// A group's DP that needs more labels than allowed is dropped: the plan stays as it was.
TEST(RouteGroups, ADpOverItsLabelLimitChangesNothing) {
  Rng rng(3);
  const Scenario s = small_scenario(rng, 6, 6, 2);
  const Routes before(s.num_uavs());  // nothing served: any DP result would be better
  Routes after = before;
  const search::Neighbours near = all_near(s);
  EXPECT_EQ(RouteGroups(s, near, {2, 6, 1}).improve(after, InfeasiblePolicy::skip, Stopwatch{}), 0);
  EXPECT_EQ(after, before);
  EXPECT_GT(
      RouteGroups(s, near, {2, 6, 1'000'000}).improve(after, InfeasiblePolicy::skip, Stopwatch{}),
      0);
}

}  // namespace
}  // namespace garst
