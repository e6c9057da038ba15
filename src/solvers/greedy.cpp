#include "garst/solvers/greedy.hpp"

#include <algorithm>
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

    // The least quench time per unit of priority (with every priority 1: the least quench
    // time; docs/solvers.md#priorities), the earlier deadline on a tie.
    int best = -1;
    double best_q = std::numeric_limits<double>::infinity();
    for (int f = 0; f < n; ++f) {
      if (taken[f]) continue;
      const TaskStep task = next_task(s, uav, state[uav], f);
      if (!task.feasible) continue;
      const double q = task.quench / weight_as_priority(s.weight(f));
      if (q < best_q || (q == best_q && s.deadline(uav, f) < s.deadline(uav, best))) {
        best = f;
        best_q = q;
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

namespace {

// Where and when each UAV is free under `routes`: the last fire it flew to and the end of its
// task there, else its start and release.
struct FreeAt {
  int fire = -1;  // -1: its start
  double t = 0;
};
std::vector<FreeAt> free_times(const Scenario& s, const Routes& routes, InfeasiblePolicy policy) {
  EvaluationOptions options{policy};
  options.fire_outcomes = false;
  const Evaluation e = evaluate(s, routes, options);
  std::vector<FreeAt> free(s.num_uavs());
  for (int u = 0; u < s.num_uavs(); ++u) {
    free[u] = {-1, s.available(u)};
    for (const Leg& leg : e.legs_of(u)) free[u] = {leg.to.index, e.schedule[leg.task].end_s};
  }
  return free;
}

// When UAV `uav`, free at `at`, reaches `fire` flying straight there.
double reaches(const Scenario& s, int uav, const FreeAt& at, int fire) {
  return at.t +
         (at.fire < 0 ? s.flight_time_from_start(uav, fire) : s.flight_time(uav, at.fire, fire));
}

// Whether `fire` is in some route of `routes`.
bool sent(const Routes& routes, int fire) {
  for (const Route& r : routes)
    if (std::find(r.begin(), r.end(), fire) != r.end()) return true;
  return false;
}

// The best of `routes` with one more visit by the UAV free earliest (the first of `by_free`):
// each fire nobody takes, by the smallest team that puts it out (itself, then the other active
// UAVs by when they would reach it), the one that adds the least UAV time (its quench time
// times the team's size: a crew is not spent on a fire one UAV could take); failing that, a place
// in a crew already sent. Empty when no visit helps.
Routes next_visits(const Scenario& s, const Routes& routes, const std::vector<int>& by_free,
                   const std::vector<FreeAt>& free, const Objective& now, InfeasiblePolicy policy) {
  const int uav = by_free.front();
  Routes chosen;
  Objective chosen_objective = now;
  auto consider = [&](Routes candidate) {
    const Objective o = evaluate_objective(s, candidate, policy);
    const bool better = o < chosen_objective;
    if (better) chosen_objective = o, chosen = std::move(candidate);
    return better;
  };
  double least_uav_time = INFINITY;
  for (int f = 0; f < s.num_fires(); ++f) {
    if (sent(routes, f)) continue;
    // The UAV free earliest, then the others by when they would reach the fire.
    std::vector<int> members(by_free.begin() + 1, by_free.end());
    std::stable_sort(members.begin(), members.end(), [&](int a, int b) {
      return reaches(s, a, free[a], f) < reaches(s, b, free[b], f);
    });
    members.insert(members.begin(), uav);
    Routes team = routes;
    for (std::size_t size = 1; size <= members.size(); ++size) {  // the smallest team that can
      team[members[size - 1]].push_back(f);
      const Objective o = evaluate_objective(s, team, policy);
      if (!(o.unserved_weight < now.unserved_weight)) continue;
      const double uav_time = (o.total_quench - now.total_quench) * static_cast<double>(size);
      if (uav_time < least_uav_time) least_uav_time = uav_time, chosen = team;
      break;
    }
  }
  if (!chosen.empty()) return chosen;
  for (int f = 0; f < s.num_fires(); ++f) {
    if (!sent(routes, f) ||
        std::find(routes[uav].begin(), routes[uav].end(), f) != routes[uav].end())
      continue;
    Routes joined = routes;
    joined[uav].push_back(f);
    consider(joined);
  }
  return chosen;
}

}  // namespace

Routes greedy_crew_routes(const Scenario& s, InfeasiblePolicy policy) {
  Routes routes(s.num_uavs());
  Objective now = evaluate_objective(s, routes, policy);
  std::vector<char> active(s.num_uavs(), 1);
  for (;;) {
    const std::vector<FreeAt> free = free_times(s, routes, policy);
    std::vector<int> by_free;
    for (int u = 0; u < s.num_uavs(); ++u)
      if (active[u]) by_free.push_back(u);
    if (by_free.empty()) break;
    std::stable_sort(by_free.begin(), by_free.end(),
                     [&](int a, int b) { return free[a].t < free[b].t; });
    Routes next = next_visits(s, routes, by_free, free, now, policy);
    if (next.empty()) {
      active[by_free.front()] = 0;  // nothing it can start, help start or join helps the plan
      continue;
    }
    routes = std::move(next);
    now = evaluate_objective(s, routes, policy);
  }
  // The plan without crews is the floor: the rule above builds another plan, not an extension.
  Routes single = greedy_routes(s);
  if (evaluate_objective(s, single, policy) < now) return single;
  return routes;
}

const OptionTable<GreedyParams>& GreedySolver::option_table() {
  using P = GreedyParams;
  static const auto table = OptionTable<P>().add(
      "crews", &P::crews, 0, 1, "plan crews: the earliest-free UAV may join or start a crew");
  return table;
}

// A construction: a warm start is only the floor of its result.
SolveResult GreedySolver::solve(const Scenario& scenario, Rng&, const SolveOptions& options) const {
  SolveResult result;
  result.routes = params_.crews ? greedy_crew_routes(scenario, options.evaluation.policy)
                                : greedy_routes(scenario);
  keep_initial_if_better(scenario, options, result);
  return result;
}

}  // namespace garst
