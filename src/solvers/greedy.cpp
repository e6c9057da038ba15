#include "garst/solvers/greedy.hpp"

#include <limits>

#include "garst/solvers/warm_start.hpp"

namespace garst {

Routes greedy_routes(const Scenario& s) { return greedy_extend(s, Routes(s.num_uavs())); }

Routes greedy_extend(const Scenario& s, Routes routes) {
  const int m = s.num_uavs(), n = s.num_fires();
  std::vector<RouteState> state;  // where each UAV is and when it is free there
  std::vector<char> taken(n, 0);
  for (int i = 0; i < m; ++i) {
    state.push_back(route_start(s, i));
    for (const int f : routes[i]) {
      advance(s, i, state[i], f, InfeasiblePolicy::skip);
      taken[f] = 1;
    }
  }
  std::vector<char> active(m, 1);  // still able to take a fire

  for (;;) {
    int uav = -1;
    for (int i = 0; i < m; ++i)
      if (active[i] && (uav < 0 || state[i].free < state[uav].free)) uav = i;
    if (uav < 0) break;

    int best = -1;
    double best_q = std::numeric_limits<double>::infinity();
    for (int f = 0; f < n; ++f) {
      if (taken[f]) continue;
      const TaskStep task = next_task(s, uav, state[uav], f);
      if (!task.feasible) continue;
      if (task.quench < best_q ||
          (task.quench == best_q && s.deadline(uav, f) < s.deadline(uav, best))) {
        best = f;
        best_q = task.quench;
      }
    }
    if (best < 0) {
      active[uav] = 0;  // nothing left that this UAV can reach in time
      continue;
    }
    taken[best] = 1;
    routes[uav].push_back(best);
    advance(s, uav, state[uav], best, InfeasiblePolicy::skip);
  }
  return routes;
}

const OptionTable<GreedyParams>& GreedySolver::option_table() {
  static const OptionTable<GreedyParams> table;
  return table;
}

// A construction: a warm start is only the floor of its result.
SolveResult GreedySolver::solve(const Scenario& scenario, Rng&, const SolveOptions& options) const {
  SolveResult result;
  result.routes = greedy_routes(scenario);
  keep_initial_if_better(scenario, options, result);
  return result;
}

}  // namespace garst
