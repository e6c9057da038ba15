// Test oracle shared by the solver tests: the lexicographic optimum of a tiny instance by
// enumerating every assignment of fires to UAVs (or to no UAV) and every visit order of each
// route, each scored by the one evaluator. For a fixed assignment the UAVs' routes do not
// interact and (unserved weight, quench) pairs add component-wise, which keeps the lexicographic
// order; so the best plan of an assignment is the sum of each UAV's best order of its set,
// tabulated per (UAV, subset).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "garst/model/generator.hpp"
#include "garst/schedule/evaluator.hpp"

namespace garst::testing {

// Per UAV and set of fires (bit j = fire j), the least total quench time over the orders of
// the set that serve every fire of it in time, +inf when none does (a route with a late task is,
// for the objective, the route without it).
inline std::vector<std::vector<double>> least_quench_per_uav_set(const Scenario& s) {
  const int n = s.num_fires(), m = s.num_uavs();
  std::vector<std::vector<double>> best(
      m, std::vector<double>(1u << n, std::numeric_limits<double>::infinity()));
  for (int i = 0; i < m; ++i)
    for (unsigned set = 0; set < (1u << n); ++set) {
      std::vector<int> route;
      for (int j = 0; j < n; ++j)
        if (set >> j & 1u) route.push_back(j);
      do {
        const RouteResult r = evaluate_route(s, i, route);
        if (r.infeasible == 0) best[i][set] = std::min(best[i][set], r.total_quench);
      } while (std::next_permutation(route.begin(), route.end()));
    }
  return best;
}

// `every_uav_busy`: only assignments that give each UAV at least one fire (the space the
// paper's chromosome can express when n >= m).
inline Objective brute_force_optimum(const Scenario& s, bool every_uav_busy = false) {
  const int n = s.num_fires(), m = s.num_uavs();
  const Objective worst{std::numeric_limits<std::int64_t>::max(), n + 1, 0};
  std::vector<std::vector<Objective>> best_route(m, std::vector<Objective>(1u << n));
  for (int i = 0; i < m; ++i) {
    for (unsigned set = 0; set < (1u << n); ++set) {
      std::vector<int> route;
      for (int j = 0; j < n; ++j)
        if (set >> j & 1u) route.push_back(j);
      Objective best = worst;
      do {  // route starts sorted, so this visits every order once
        const RouteResult r = evaluate_route(s, i, route);
        best = std::min(best, Objective{r.unserved_weight, r.infeasible, r.total_quench});
      } while (std::next_permutation(route.begin(), route.end()));
      best_route[i][set] = best;
    }
  }
  Objective best = worst;
  std::vector<int> owner(n, 0);  // owner[j] in 0..m: a UAV, or m for "unserved"
  for (;;) {
    std::vector<unsigned> sets(m, 0);
    Objective total{0, 0, 0};
    for (int j = 0; j < n; ++j) {
      if (owner[j] == m)
        ++total.infeasible, total.unserved_weight += s.weight(j);
      else
        sets[owner[j]] |= 1u << j;
    }
    bool allowed = true;
    for (int i = 0; i < m; ++i) {
      allowed = allowed && !(every_uav_busy && sets[i] == 0);
      total.unserved_weight += best_route[i][sets[i]].unserved_weight;
      total.infeasible += best_route[i][sets[i]].infeasible;
      total.total_quench += best_route[i][sets[i]].total_quench;
    }
    if (allowed) best = std::min(best, total);
    int j = 0;  // next assignment, counting in base m + 1
    while (j < n && ++owner[j] > m) owner[j++] = 0;
    if (j == n) break;
  }
  return best;
}

// Equal unserved weights and counts, and quench times equal to `relative` (sums in another
// order round differently).
inline bool same_objective(const Objective& a, const Objective& b, double relative = 1e-9) {
  return a.unserved_weight == b.unserved_weight && a.infeasible == b.infeasible &&
         std::abs(a.total_quench - b.total_quench) <=
             relative * std::max(1.0, std::abs(b.total_quench));
}

// The crew tests' instances (test_memetic_crews.cpp, test_exact_crews.cpp): n fires, m UAVs,
// radii 10–70 m, past one UAV's critical radius (45.5 m) for some; with `priorities`, each fire
// a priority in [0.5, 4] drawn after the scenario.
inline Scenario crew_instance(int n, int m, std::uint64_t seed, bool priorities = false) {
  GeneratorOptions g;
  g.fires = n;
  g.uavs = m;
  g.radius_min = 10;
  g.radius_max = 70;
  Rng rng(seed);
  ScenarioSpec spec = generate_scenario(g, rng);
  if (priorities)
    for (FireSpec& f : spec.fires) f.priority = rng.uniform(0.5, 4.0);
  return Scenario(std::move(spec));
}

// A paper-style generated scenario.
inline Scenario generated(int fires, int uavs, double spread_rate, std::uint64_t seed) {
  GeneratorOptions g;
  g.fires = fires;
  g.uavs = uavs;
  g.spread_rate = spread_rate;
  Rng rng(seed);
  return Scenario(generate_scenario(g, rng));
}

// The lexicographic optimum with crews (docs/model.md#crews): every route of every UAV (each an
// ordered selection of distinct fires), every combination of them, each plan scored whole by the
// one evaluator, since crews couple the routes. A plan whose crews wait on each other scores
// below every other (evaluate_objective). Tiny instances only: n = 4, m = 2 is 65² plans.
inline Objective brute_force_crew_optimum(const Scenario& s) {
  const int n = s.num_fires(), m = s.num_uavs();
  std::vector<Route> routes{{}};  // every ordered selection of distinct fires
  for (std::size_t k = 0; k < routes.size(); ++k)
    for (int j = 0; j < n; ++j)
      if (std::find(routes[k].begin(), routes[k].end(), j) == routes[k].end()) {
        Route longer = routes[k];
        longer.push_back(j);
        routes.push_back(longer);
      }
  Objective best{std::numeric_limits<std::int64_t>::max(), n + 2, 0};
  std::vector<std::size_t> pick(m, 0);
  Routes plan(m);
  for (;;) {
    for (int i = 0; i < m; ++i) plan[i] = routes[pick[i]];
    best = std::min(best, evaluate_objective(s, plan));
    int i = 0;
    while (i < m && ++pick[i] == routes.size()) pick[i++] = 0;
    if (i == m) break;
  }
  return best;
}

}  // namespace garst::testing
