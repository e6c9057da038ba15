// Test oracle: the lexicographic optimum of a tiny instance by enumerating every assignment of
// fires to UAVs (or to no UAV) and every visit order of each route. Given an assignment, the UAVs'
// routes do not interact, and (infeasible, quench) pairs add component-wise, which keeps the
// lexicographic order; so the best plan for an assignment takes each UAV's best order.
#pragma once

#include <algorithm>
#include <vector>

#include "garst/schedule/evaluator.hpp"

namespace garst::testing {

// `every_uav_busy`: only assignments that give each UAV at least one fire (the space the
// paper's chromosome can express when n >= m).
inline Objective brute_force_optimum(const Scenario& s, bool every_uav_busy = false) {
  const int n = s.num_fires(), m = s.num_uavs();
  std::vector<int> owner(n, 0);  // 0..m-1 a UAV, m: no UAV
  Objective best{n + 1, 0};
  for (;;) {
    Objective plan;
    bool allowed = true;
    for (int i = 0; i < m && allowed; ++i) {
      std::vector<int> route;
      for (int f = 0; f < n; ++f)
        if (owner[f] == i) route.push_back(f);
      if (every_uav_busy && route.empty()) allowed = false;
      Objective best_order{n + 1, 0};
      do {  // route is sorted, so this visits every order once
        const RouteResult r = evaluate_route(s, i, route);
        const Objective o{r.infeasible, r.total_quench};
        if (o < best_order) best_order = o;
      } while (std::next_permutation(route.begin(), route.end()));
      plan.infeasible += best_order.infeasible;
      plan.total_quench += best_order.total_quench;
    }
    for (int f = 0; f < n; ++f) plan.infeasible += owner[f] == m ? 1 : 0;
    if (allowed && plan < best) best = plan;
    // Next assignment, as an n-digit number in base m + 1.
    int f = 0;
    while (f < n && ++owner[f] > m) owner[f++] = 0;
    if (f == n) break;
  }
  return best;
}

}  // namespace garst::testing
