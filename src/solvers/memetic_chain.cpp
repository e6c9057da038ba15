#include "garst/solvers/memetic_chain.hpp"

#include <algorithm>
#include <numeric>
#include <span>

namespace garst {
namespace {

// One link: fire `fire` inserted into route `route` (which becomes `result`, the fire it
// pushed out removed); `ejected` is that fire, -1 when none was pushed out.
struct Link {
  int route = -1;
  Route result;
  int ejected = -1;
  double added_quench = 0;
};

class ChainSearch {
 public:
  ChainSearch(const Scenario& s, const search::Neighbours& neighbours, Routes& routes,
              const EjectionChainParams& params)
      : s_(s), neighbours_(neighbours), routes_(routes), params_(params) {
    quench_.resize(routes_.size());
    route_of_.assign(s_.num_fires(), -1);
    for (int r = 0; r < static_cast<int>(routes_.size()); ++r) {
      routes_[r] = served_only(r, routes_[r]).first;
      quench_[r] = evaluate_route(s_, r, routes_[r]).total_quench;
      for (const int f : routes_[r]) route_of_[f] = r;
    }
    moved_.assign(s_.num_fires(), 0);
  }

  bool unserved(int fire) const { return route_of_[fire] < 0; }
  bool budget_left() const { return insertions_ < params_.max_insertions; }

  // One chain from the unserved `fire`: true (and the routes changed) if it serves one more.
  bool serve(int fire) {
    std::fill(moved_.begin(), moved_.end(), 0);
    moved_[fire] = 1;
    return extend(fire, params_.depth);
  }

 private:
  // `route` (of UAV r) simulated under the skip policy: its served fires in order, and the
  // fires it had to skip.
  std::pair<Route, std::vector<int>> served_only(int r, std::span<const int> route) const {
    std::pair<Route, std::vector<int>> out;
    RouteState state = route_start(s_, r);
    for (const int f : route) {
      const TaskStep step = advance(s_, r, state, f, InfeasiblePolicy::skip);
      (step.feasible ? out.first : out.second).push_back(f);
    }
    return out;
  }

  // Where `fire` may go: before or after each routed granular neighbour, and at the front of
  // the routes of its nearest UAVs, as (route, position) without repeats.
  std::vector<std::pair<int, int>> places(int fire) const {
    std::vector<std::pair<int, int>> out;
    for (const int v : neighbours_.fires[fire]) {
      const int r = route_of_[v];
      if (r < 0) continue;
      const auto& route = routes_[r];
      const int pos = static_cast<int>(std::find(route.begin(), route.end(), v) - route.begin());
      out.emplace_back(r, pos);
      out.emplace_back(r, pos + 1);
    }
    for (const int r : neighbours_.uavs[fire]) out.emplace_back(r, 0);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  // The links that place `fire`: it is served, and at most one other fire, not yet moved by
  // this chain, is pushed out. Cheapest in added quench time first, complete ones (none
  // pushed out) before the rest.
  std::vector<Link> links(int fire) {
    std::vector<Link> out;
    Route candidate;
    for (const auto& [r, pos] : places(fire)) {
      if (!budget_left()) break;
      ++insertions_;
      const auto& route = routes_[r];
      candidate.assign(route.begin(), route.begin() + pos);
      candidate.push_back(fire);
      candidate.insert(candidate.end(), route.begin() + pos, route.end());
      auto [served, skipped] = served_only(r, candidate);
      if (skipped.size() > 1 || (skipped.size() == 1 && moved_[skipped[0]])) continue;
      const int ejected = skipped.empty() ? -1 : skipped[0];
      const double quench = evaluate_route(s_, r, served).total_quench;
      out.push_back({r, std::move(served), ejected, quench - quench_[r]});
    }
    std::stable_sort(out.begin(), out.end(), [](const Link& a, const Link& b) {
      if ((a.ejected < 0) != (b.ejected < 0)) return a.ejected < 0;
      return a.added_quench < b.added_quench;
    });
    return out;
  }

  void apply(const Link& link) {
    for (const int f : routes_[link.route]) route_of_[f] = -1;
    routes_[link.route] = link.result;
    for (const int f : routes_[link.route]) route_of_[f] = link.route;
    quench_[link.route] += link.added_quench;
  }

  bool extend(int fire, int depth) {
    const std::vector<Link> options = links(fire);
    if (!options.empty() && options.front().ejected < 0) {
      apply(options.front());
      return true;
    }
    if (depth <= 1 || !budget_left()) return false;
    const int follow = std::min<int>(params_.branching, static_cast<int>(options.size()));
    for (int i = 0; i < follow; ++i) {
      const Link& link = options[i];
      const Route before = routes_[link.route];
      const double quench_before = quench_[link.route];
      apply(link);
      moved_[link.ejected] = 1;
      if (extend(link.ejected, depth - 1)) return true;
      moved_[link.ejected] = 0;
      apply({link.route, before, -1, quench_before - quench_[link.route]});
    }
    return false;
  }

  const Scenario& s_;
  const search::Neighbours& neighbours_;
  Routes& routes_;
  const EjectionChainParams& params_;
  std::vector<double> quench_;  // per route
  std::vector<int> route_of_;   // per fire, -1 when unserved
  std::vector<char> moved_;     // fires the current chain has placed or pushed out
  std::int64_t insertions_ = 0;
};

}  // namespace

int serve_more_by_chains(const Scenario& s, const search::Neighbours& neighbours, Routes& routes,
                         InfeasiblePolicy policy, Rng& rng, const EjectionChainParams& params) {
  if (policy != InfeasiblePolicy::skip || params.depth < 1) return 0;
  ChainSearch search(s, neighbours, routes, params);
  std::vector<int> order(s.num_fires());
  std::iota(order.begin(), order.end(), 0);
  rng.shuffle(std::span<int>(order));
  int served = 0;
  for (bool progress = true; progress && search.budget_left();) {
    progress = false;
    for (const int fire : order)
      if (search.unserved(fire) && search.serve(fire)) {
        ++served;
        progress = true;
      }
  }
  return served;
}

}  // namespace garst
