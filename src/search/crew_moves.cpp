#include "garst/search/crew_moves.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "garst/schedule/crews.hpp"

namespace garst::search {
namespace {

// Strictly better, beyond the rounding of two simulations of nearly the same plan.
bool clearly_better(const Objective& a, const Objective& b) {
  if (a.unserved_weight != b.unserved_weight) return a.unserved_weight < b.unserved_weight;
  return a.total_quench < b.total_quench - 1e-9 * (1 + std::abs(b.total_quench));
}

bool in_route(const Route& route, int fire) {
  return std::find(route.begin(), route.end(), fire) != route.end();
}

// Team moves: the UAVs earliest to a fire that teams are drawn from, and the position
// combinations tried in full before falling back to the front or the end of each route.
constexpr int kTeamPool = 5;
constexpr std::size_t kMaxPlacements = 256;

class CrewSearch {
 public:
  // `evaluations` counts the plans scored, with those of earlier searches.
  CrewSearch(const Scenario& s, Routes& routes, InfeasiblePolicy policy,
             const std::function<bool()>& stop, std::int64_t& evaluations)
      : s_(s), routes_(routes), policy_(policy), stop_(stop), evaluations_(evaluations) {
    best_ = score(routes_);
  }

  CrewSearchStats run() {
    bool improved = true;
    while (improved && !stopped_) {
      improved = team_pass();
      improved = add_pass() || improved;
      improved = drop_pass() || improved;
      improved = move_pass() || improved;
      improved = reorder_pass() || improved;
    }
    return stats_;
  }

  const Objective& best() const { return best_; }

 private:
  // Always the crew simulation, also for a plan without crews, so that two candidates are
  // compared by the same arithmetic.
  Objective score(const Routes& plan) {
    ++evaluations_;
    return crew_objective(s_, plan, policy_);
  }

  // Keeps `candidate` if it is better; false also once the search must stop.
  bool try_plan(Routes& candidate) {
    if (stopped_ || (stopped_ = stop_())) return false;
    const Objective o = score(candidate);
    if (!clearly_better(o, best_)) return false;
    best_ = o;
    routes_.swap(candidate);
    ++stats_.moves;
    return true;
  }

  // Sends a team to each fire the plan leaves unserved that some team could still take: one
  // visit added to each member's route at once, since no single one serves the fire.
  bool team_pass() {
    bool improved = false;
    if (best_.infeasible > s_.num_fires())
      return false;  // crews waiting on each other: no schedule
    const Evaluation e = evaluate(s_, routes_, EvaluationOptions{policy_});
    // The fires that matter most first (with every priority 1: in index order).
    std::vector<int> fires(s_.num_fires());
    std::iota(fires.begin(), fires.end(), 0);
    std::stable_sort(fires.begin(), fires.end(),
                     [&](int a, int b) { return s_.weight(a) > s_.weight(b); });
    for (const int fire : fires) {
      if (stopped_) break;
      const FireOutcome& f = e.fires[fire];
      if (f.served || f.smallest_team == 0 || !fire_free(fire)) continue;
      if (send_team(fire, std::max(2, f.smallest_team))) improved = true;
    }
    return improved;
  }

  // Whether no route takes `fire` yet.
  bool fire_free(int fire) const {
    for (const Route& r : routes_)
      if (in_route(r, fire)) return false;
    return true;
  }

  // Teams of `size` and size + 1 among the UAVs earliest to reach `fire` straight from their
  // starts, each member taking the fire at every combination of positions in its route (or, past
  // kMaxPlacements combinations, at the front or the end of each).
  bool send_team(int fire, int size) {
    std::vector<std::pair<double, int>> earliest;
    for (int u = 0; u < s_.num_uavs(); ++u)
      earliest.emplace_back(s_.available(u) + s_.flight_time_from_start(u, fire), u);
    std::sort(earliest.begin(), earliest.end());
    const int pool = std::min<int>(kTeamPool, s_.num_uavs());
    for (int t = size; t <= std::min(size + 1, pool) && !stopped_; ++t) {
      std::vector<int> chosen;
      if (try_subsets(fire, earliest, pool, t, 0, chosen)) return true;
    }
    return false;
  }

  bool try_subsets(int fire, const std::vector<std::pair<double, int>>& earliest, int pool,
                   int size, int from, std::vector<int>& chosen) {
    if (static_cast<int>(chosen.size()) == size) return try_placements(fire, chosen);
    for (int k = from; k < pool && !stopped_; ++k) {
      chosen.push_back(earliest[k].second);
      const bool done = try_subsets(fire, earliest, pool, size, k + 1, chosen);
      chosen.pop_back();
      if (done) return true;
    }
    return false;
  }

  bool try_placements(int fire, const std::vector<int>& team) {
    std::size_t combinations = 1;
    for (const int u : team) combinations *= routes_[u].size() + 1;
    const bool all = combinations <= kMaxPlacements;
    std::vector<std::size_t> choice(team.size(), 0);
    while (!stopped_) {
      Routes candidate = routes_;
      for (std::size_t k = 0; k < team.size(); ++k) {
        Route& r = candidate[team[k]];
        const std::size_t at = all ? choice[k] : (choice[k] == 0 ? 0 : r.size());
        r.insert(r.begin() + static_cast<std::ptrdiff_t>(at), fire);
      }
      if (try_plan(candidate)) return true;
      // The next combination, as an odometer.
      std::size_t k = 0;
      for (; k < team.size(); ++k) {
        const std::size_t options = all ? routes_[team[k]].size() + 1 : 2;
        if (++choice[k] < options) break;
        choice[k] = 0;
      }
      if (k == team.size()) return false;
    }
    return false;
  }

  bool add_pass() {
    bool improved = false;
    for (int fire = 0; fire < s_.num_fires() && !stopped_; ++fire)
      for (std::size_t uav = 0; uav < routes_.size() && !stopped_; ++uav) {
        if (in_route(routes_[uav], fire)) continue;
        for (std::size_t at = 0; at <= routes_[uav].size() && !stopped_; ++at) {
          Routes candidate = routes_;
          Route& r = candidate[uav];
          r.insert(r.begin() + static_cast<std::ptrdiff_t>(at), fire);
          if (try_plan(candidate)) {
            improved = true;
            break;
          }
        }
      }
    return improved;
  }

  bool drop_pass() {
    bool improved = false;
    for (std::size_t uav = 0; uav < routes_.size() && !stopped_; ++uav)
      for (std::size_t at = 0; at < routes_[uav].size() && !stopped_;) {
        Routes candidate = routes_;
        candidate[uav].erase(candidate[uav].begin() + static_cast<std::ptrdiff_t>(at));
        if (try_plan(candidate))
          improved = true;  // the next visit is now at `at`
        else
          ++at;
      }
    return improved;
  }

  bool move_pass() {
    bool improved = false;
    for (std::size_t from = 0; from < routes_.size() && !stopped_; ++from)
      for (std::size_t at = 0; at < routes_[from].size() && !stopped_; ++at) {
        const int fire = routes_[from][at];
        for (std::size_t to = 0; to < routes_.size() && !stopped_; ++to) {
          if (to == from || in_route(routes_[to], fire)) continue;
          if (move_visit(from, at, to, fire)) {
            improved = true;
            break;
          }
        }
      }
    return improved;
  }

  // Within a route: a visit moved to another position, or two visits swapped. A crew makes the
  // order matter beyond the route itself: when a member arrives decides when the others leave.
  bool reorder_pass() {
    bool improved = false;
    for (std::size_t uav = 0; uav < routes_.size() && !stopped_; ++uav) {
      const std::size_t length = routes_[uav].size();
      for (std::size_t a = 0; a < length && !stopped_; ++a)
        for (std::size_t b = 0; b < length && !stopped_; ++b) {
          if (a == b) continue;
          Routes moved = routes_;
          Route& r = moved[uav];
          const int fire = r[a];
          r.erase(r.begin() + static_cast<std::ptrdiff_t>(a));
          r.insert(r.begin() + static_cast<std::ptrdiff_t>(b), fire);
          if (try_plan(moved)) {
            improved = true;
            continue;
          }
          if (b <= a) continue;
          Routes swapped = routes_;
          std::swap(swapped[uav][a], swapped[uav][b]);
          improved = try_plan(swapped) || improved;
        }
    }
    return improved;
  }

  // The visit routes_[from][at] (of `fire`) put at the best place in route `to`, if that helps.
  bool move_visit(std::size_t from, std::size_t at, std::size_t to, int fire) {
    for (std::size_t where = 0; where <= routes_[to].size() && !stopped_; ++where) {
      Routes candidate = routes_;
      candidate[from].erase(candidate[from].begin() + static_cast<std::ptrdiff_t>(at));
      candidate[to].insert(candidate[to].begin() + static_cast<std::ptrdiff_t>(where), fire);
      if (try_plan(candidate)) return true;
    }
    return false;
  }

  const Scenario& s_;
  Routes& routes_;
  InfeasiblePolicy policy_;
  const std::function<bool()>& stop_;
  Objective best_;
  std::int64_t& evaluations_;
  bool stopped_ = false;
  CrewSearchStats stats_;
};

// Every UAV flies the same route: the fires the plan serves, in the order it starts them. The
// second start of the crew search: a plan without crews is a poor neighbour of one where most
// fires have several UAVs, which the objective (each fire's quench from its first spray to out)
// often prefers.
// After them come the fires it leaves unserved that some team could take, most urgent (the
// earliest single-UAV deadline) first; the search drops those that do not pay.
Routes convoy(const Scenario& s, const Routes& routes, InfeasiblePolicy policy) {
  const Evaluation e = evaluate(s, routes, EvaluationOptions{policy});
  std::vector<std::pair<double, int>> served, rest;
  for (int j = 0; j < s.num_fires(); ++j) {
    const FireOutcome& f = e.fires[j];
    if (f.served) {
      served.emplace_back(f.first_spray_s, j);
    } else if (f.smallest_team > 0) {
      double deadline = -INFINITY;
      for (int u = 0; u < s.num_uavs(); ++u) deadline = std::max(deadline, s.deadline(u, j));
      rest.emplace_back(deadline, j);
    }
  }
  std::sort(served.begin(), served.end());
  std::sort(rest.begin(), rest.end());
  Route order;
  for (const auto& [start, fire] : served) order.push_back(fire);
  for (const auto& [deadline, fire] : rest) order.push_back(fire);
  return Routes(routes.size(), order);
}

// A random kick: two changes of a random visit each, a visit dropped or a fire added to a route.
void kick(const Scenario& s, Routes& routes, Rng& rng) {
  for (int change = 0; change < 2; ++change) {
    const int uav = rng.uniform_int(0, static_cast<int>(routes.size()) - 1);
    Route& r = routes[uav];
    if (!r.empty() && rng.bernoulli(0.5)) {
      r.erase(r.begin() + rng.uniform_int(0, static_cast<int>(r.size()) - 1));
      continue;
    }
    const int fire = rng.uniform_int(0, s.num_fires() - 1);
    if (in_route(r, fire)) continue;
    r.insert(r.begin() + rng.uniform_int(0, static_cast<int>(r.size())), fire);
  }
}

}  // namespace

CrewSearchStats improve_with_crews(const Scenario& s, Routes& routes, InfeasiblePolicy policy,
                                   const std::function<bool()>& stop, Rng& rng, int kicks,
                                   std::int64_t max_evaluations) {
  CrewSearchStats stats;
  const std::function<bool()> stop_or_spent = [&] {
    return stats.evaluations >= max_evaluations || stop();
  };
  // The best local optimum from `start`, kept in `routes` if better than what it holds.
  Objective best = crew_objective(s, routes, policy);
  auto descend = [&](Routes start) {
    CrewSearch search(s, start, policy, stop_or_spent, stats.evaluations);
    const CrewSearchStats more = search.run();
    if (!clearly_better(search.best(), best)) return;
    best = search.best();
    routes.swap(start);
    stats.moves += more.moves;
  };
  const Routes together = convoy(s, routes, policy);
  descend(routes);
  descend(together);
  for (int k = 0; k < kicks && !stop_or_spent(); ++k) {
    Routes kicked = routes;
    kick(s, kicked, rng);
    descend(std::move(kicked));
  }
  return stats;
}

}  // namespace garst::search
