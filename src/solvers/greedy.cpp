#include "garst/solvers/greedy.hpp"

#include <limits>

namespace garst {

Routes greedy_routes(const Scenario& s) {
  const int m = s.num_uavs(), n = s.num_fires();
  Routes routes(m);
  std::vector<int> at(m, -1);       // where each UAV is (-1: its start)
  std::vector<double> free(m, 0.0); // when it is free there
  std::vector<char> active(m, 1);   // still able to take a fire
  std::vector<char> taken(n, 0);

  for (;;) {
    int uav = -1;
    for (int i = 0; i < m; ++i)
      if (active[i] && (uav < 0 || free[i] < free[uav])) uav = i;
    if (uav < 0) break;

    int best = -1;
    double best_q = std::numeric_limits<double>::infinity(), best_start = 0;
    for (int f = 0; f < n; ++f) {
      if (taken[f]) continue;
      const double start = free[uav] + (at[uav] < 0 ? s.flight_time_from_start(uav, f)
                                                     : s.flight_time(uav, at[uav], f));
      const double q = s.quench_time_at(uav, f, start);
      if (!(q < std::numeric_limits<double>::infinity())) continue;
      if (q < best_q || (q == best_q && s.deadline(uav, f) < s.deadline(uav, best))) {
        best = f;
        best_q = q;
        best_start = start;
      }
    }
    if (best < 0) {
      active[uav] = 0;  // nothing left that this UAV can reach in time
      continue;
    }
    taken[best] = 1;
    routes[uav].push_back(best);
    at[uav] = best;
    free[uav] = best_start + best_q;
  }
  return routes;
}

SolveResult GreedySolver::solve(const Scenario& scenario, Rng&, const SolveOptions&) const {
  SolveResult result;
  result.routes = greedy_routes(scenario);
  return result;
}

}  // namespace garst
