// Route-group re-optimisation (memetic_regroup.hpp, docs/memetic.md#route-group-re-optimisation).
#include "garst/solvers/memetic_regroup.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "set_dp.hpp"

namespace garst {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The other UAVs, nearest start first (ties by index).
std::vector<int> nearest_uavs(const Scenario& s, int uav, int keep) {
  const auto& uavs = s.spec().uavs;
  std::vector<std::pair<double, int>> others;
  for (int j = 0; j < s.num_uavs(); ++j)
    if (j != uav)
      others.emplace_back(std::hypot(uavs[j].x - uavs[uav].x, uavs[j].y - uavs[uav].y), j);
  const auto kept = std::min<std::size_t>(others.size(), keep);
  std::partial_sort(others.begin(), others.begin() + static_cast<std::ptrdiff_t>(kept),
                    others.end());
  std::vector<int> out;
  for (std::size_t r = 0; r < kept; ++r) out.push_back(others[r].second);
  return out;
}

// The fires in no route that are granular neighbours of the group (one of its UAVs among their
// nearest starts, or one of its routes' fires among their nearest fires) and that a UAV of the
// group can reach in time from its start, nearest first (in the flight time of the group's UAV
// that gets there soonest, from its start or from one of its route's fires).
std::vector<int> nearest_unserved(const Scenario& s, const search::Neighbours& neighbours,
                                  const Routes& routes, const std::vector<int>& group) {
  std::vector<char> routed(s.num_fires(), 0), in_group(s.num_fires(), 0);
  for (const Route& r : routes)
    for (const int f : r) routed[f] = 1;
  for (const int u : group)
    for (const int f : routes[u]) in_group[f] = 1;
  const auto near_group = [&](int f) {
    for (const int u : neighbours.uavs[f])
      if (std::find(group.begin(), group.end(), u) != group.end()) return true;
    for (const int g : neighbours.fires[f])
      if (in_group[g]) return true;
    return false;
  };
  std::vector<std::pair<double, int>> near;
  for (int f = 0; f < s.num_fires(); ++f) {
    if (routed[f] || !near_group(f)) continue;
    double best = kInf;
    bool reachable = false;
    for (const int u : group) {
      reachable = reachable || next_task(s, u, route_start(s, u), f).feasible;
      best = std::min(best, s.flight_time_from_start(u, f));
      for (const int g : routes[u]) best = std::min(best, s.flight_time(u, g, f));
    }
    if (reachable) near.emplace_back(best, f);
  }
  std::sort(near.begin(), near.end());
  std::vector<int> out;
  for (const auto& [gap, f] : near) out.push_back(f);
  return out;
}

}  // namespace

RouteGroups::RouteGroups(const Scenario& s, const search::Neighbours& neighbours,
                         const RouteGroupParams& params)
    : s_(s), neighbours_(neighbours), params_(params) {
  if (params.uavs < 1 || params.max_fires < 1) return;
  for (int i = 0; i < s.num_uavs(); ++i)
    nearest_.push_back(nearest_uavs(s, i, kCandidatesPerMember * params.uavs));
}

std::vector<int> RouteGroups::group_of(const Routes& routes, int uav) const {
  std::vector<int> group{uav};
  auto fires = static_cast<int>(routes[uav].size());
  for (const int other : nearest_[uav]) {
    if (static_cast<int>(group.size()) == params_.uavs) break;
    const auto more = static_cast<int>(routes[other].size());
    if (fires + more > params_.max_fires) continue;
    group.push_back(other);
    fires += more;
  }
  std::sort(group.begin(), group.end());
  return group;
}

int RouteGroups::improve(Routes& routes, InfeasiblePolicy policy, const Stopwatch& clock) const {
  if (nearest_.empty()) return 0;
  int improved = 0;
  for (bool again = true; again;) {
    again = false;
    std::set<std::vector<int>> tried;  // a group is tried once per pass
    for (int uav = 0; uav < s_.num_uavs(); ++uav) {
      if (clock.expired()) return improved;
      const std::vector<int> group = group_of(routes, uav);
      if (!tried.insert(group).second) continue;
      if (improve_group(routes, group, policy, clock)) {
        ++improved;
        again = true;
      }
    }
  }
  return improved;
}

bool RouteGroups::improve_group(Routes& routes, const std::vector<int>& group,
                                InfeasiblePolicy policy, const Stopwatch& clock) const {
  const int cap = std::min(params_.max_fires, kMaxFires);
  std::vector<int> fires;
  for (const int u : group) fires.insert(fires.end(), routes[u].begin(), routes[u].end());
  if (static_cast<int>(fires.size()) > cap) return false;
  const auto own = fires.size();
  for (const int f : nearest_unserved(s_, neighbours_, routes, group)) {
    if (static_cast<int>(fires.size()) == cap) break;
    fires.push_back(f);
  }
  // Aimed at the count: a group with no unserved fire within reach is left to the local search
  // (on large missions most groups are such, and a DP for each would cost more than it gives).
  if (fires.size() == own) return false;
  const auto bits = static_cast<int>(fires.size());

  // What the group's routes serve now: the incumbent, so the DP only looks for strictly better
  // plans and its count bound prunes from the start (it reads the count, not the weight).
  Objective incumbent{0, bits, 0.0};
  for (const int u : group) {
    const RouteResult r = evaluate_route(s_, u, routes[u], policy);
    incumbent.infeasible -= static_cast<int>(routes[u].size()) - r.infeasible;
    incumbent.total_quench += r.total_quench;
  }
  ExactLimits limits;
  limits.max_labels = params_.max_labels;
  limits.max_candidates = params_.max_labels;
  limits.max_work = params_.max_labels * kWorkPerLabel;
  set_dp::Budget budget(limits, clock);
  Routes candidate = routes;
  try {
    std::int64_t labels = 0;
    std::vector<set_dp::UavSets> sets;
    for (const int u : group) sets.push_back(set_dp::single_uav_sets(s_, u, fires, budget, labels));
    const set_dp::Plan plan = set_dp::combine_by_tables(sets, bits, incumbent, budget);
    if (plan.served < 0) return false;
    for (std::size_t k = 0; k < group.size(); ++k)
      candidate[group[k]] = set_dp::route_of(sets[k], plan.sets[k]);
  } catch (const set_dp::OutOfReach&) {
    return false;  // too big to re-optimise within the limits, or out of time: left as it is
  }
  const Objective now = evaluate_objective(s_, routes, policy);
  const Objective next = evaluate_objective(s_, candidate, policy);
  // A relative margin, as in the local search: the group's cost is summed in another order.
  // The DP aims at the count; with priorities the weight decides (docs/memetic.md#priorities).
  const bool better = next.unserved_weight < now.unserved_weight ||
                      (next.unserved_weight == now.unserved_weight &&
                       next.total_quench < now.total_quench * (1 - 1e-9));
  if (better) routes = std::move(candidate);
  return better;
}

}  // namespace garst
