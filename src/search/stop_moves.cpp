#include "garst/search/stop_moves.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "garst/schedule/supplies.hpp"

namespace garst::search {
namespace {

// Strictly better by more than a rounding error, so that passes end.
bool better(const Objective& a, const Objective& b) {
  if (a.battery_excess < b.battery_excess - 1e-9) return true;
  if (a.battery_excess > b.battery_excess + 1e-9) return false;
  if (a.unserved_weight != b.unserved_weight) return a.unserved_weight < b.unserved_weight;
  return a.total_quench < b.total_quench - 1e-9 * std::max(1.0, std::abs(b.total_quench));
}

// Whether a route names no fire twice without a stop between (docs/model.md#water-and-batteries).
bool valid_route(std::span<const int> route) {
  std::vector<int> since_stop;
  for (const int item : route) {
    if (is_stop(item)) {
      since_stop.clear();
      continue;
    }
    if (std::find(since_stop.begin(), since_stop.end(), item) != since_stop.end()) return false;
    since_stop.push_back(item);
  }
  return true;
}

// The plan's routes with their scores. Every move keeps each fire in one route (a fire added,
// moved or ejected leaves no copy behind), so the plan's objective is the sum of its routes'
// and of the fires no route names.
class ScoredPlan {
 public:
  ScoredPlan(const Scenario& s, Routes& routes, InfeasiblePolicy policy)
      : s_(s), routes_(routes), policy_(policy) {
    for (int i = 0; i < static_cast<int>(routes.size()); ++i)
      results_.push_back(supplied_route(s, i, routes[i], policy));
    count_assigned();
  }

  // The objective if the routes of `changed` (uav, its new route, its score) replaced theirs and
  // the fire `added` (−1: none), which no route named, were now named by one.
  Objective objective_with(const std::vector<std::pair<int, RouteResult>>& changed,
                           int added = -1) const {
    PlanTotal total(s_);
    for (int i = 0; i < static_cast<int>(results_.size()); ++i) {
      const RouteResult* r = &results_[i];
      for (const auto& [uav, result] : changed)
        if (uav == i) r = &result;
      total.add(*r, 0, 0);
    }
    // The fires nobody takes change only by `added`.
    total.add(RouteResult{}, assigned_ + (added >= 0 ? 1 : 0),
              assigned_weight_ + (added >= 0 ? s_.weight(added) : 0));
    return total.objective();
  }

  RouteResult score(int uav, const Route& route) {
    ++evaluations_;
    return supplied_route(s_, uav, route, policy_);
  }

  // Tries `route` for UAV `uav` (and `other` for UAV `other_uav`, for a swap); keeps it if better.
  // `added`: a fire no route named that the new routes name (−1: none).
  bool try_routes(int uav, const Route& route, int other_uav = -1, const Route* other = nullptr,
                  int added = -1) {
    if (!valid_route(route) || (other && !valid_route(*other))) return false;
    std::vector<std::pair<int, RouteResult>> changed{{uav, score(uav, route)}};
    if (other) changed.emplace_back(other_uav, score(other_uav, *other));
    const Objective o = objective_with(changed, added);
    if (!better(o, best_)) return false;
    routes_[uav] = route;
    results_[uav] = changed[0].second;
    if (other) routes_[other_uav] = *other, results_[other_uav] = changed[1].second;
    if (added >= 0) ++assigned_, assigned_weight_ += s_.weight(added);
    best_ = o;
    ++moves_;
    return true;
  }

  // Tries `route` for UAV `uav`, which names `fire`, a fire no route named; keeps it if better.
  bool try_adding(int uav, const Route& route, int fire) {
    return try_routes(uav, route, -1, nullptr, fire);
  }

  const Routes& routes() const { return routes_; }
  std::int64_t evaluations() const { return evaluations_; }
  int moves() const { return moves_; }

 private:
  void count_assigned() {
    for (const Route& route : routes_) {
      std::vector<int> fires;
      for (const int item : route)
        if (!is_stop(item) && std::find(fires.begin(), fires.end(), item) == fires.end())
          fires.push_back(item);
      assigned_ += static_cast<int>(fires.size());
      for (const int f : fires) assigned_weight_ += s_.weight(f);
    }
    best_ = objective_with({});
  }

  const Scenario& s_;
  Routes& routes_;
  InfeasiblePolicy policy_;
  std::vector<RouteResult> results_;
  Objective best_;
  int assigned_ = 0;
  std::int64_t assigned_weight_ = 0;
  std::int64_t evaluations_ = 0;
  int moves_ = 0;
};

// The refill points worth a stop next to `fire` for UAV `uav`: the one nearest to it, and the one
// whose round trip from it (out, refill, back) is quickest when that is another (a base may
// refill slowly where a farther lake is quick). Empty without refill points.
std::vector<int> refills_near(const Scenario& s, int uav, int fire) {
  const int nearest = s.nearest_point(fire);
  if (nearest < 0) return {};
  int quickest = nearest;
  const auto round_trip = [&](int k) {
    return 2 * s.flight_time_over(uav, s.point_distance(k, fire)) + s.point(k).refill_s;
  };
  for (int k = 0; k < s.num_points(); ++k)
    if (round_trip(k) < round_trip(quickest)) quickest = k;
  if (quickest == nearest) return {nearest};
  return {nearest, quickest};
}

// The candidates of one route, in the order tried: inserts, removes, moves and changes of point,
// returns after a dry visit.
std::vector<Route> route_candidates(const Scenario& s, int uav, const Route& r) {
  std::vector<Route> out;
  const int points = s.num_points();
  const int n = static_cast<int>(r.size());
  for (int pos = 0; pos <= n; ++pos)
    for (int k = 0; k < points; ++k) {
      if ((pos > 0 && r[pos - 1] == stop_item(k)) || (pos < n && r[pos] == stop_item(k))) continue;
      Route c = r;
      c.insert(c.begin() + pos, stop_item(k));
      out.push_back(std::move(c));
    }
  for (int pos = 0; pos < n; ++pos) {
    if (!is_stop(r[pos])) continue;
    Route without = r;
    without.erase(without.begin() + pos);
    out.push_back(without);
    for (int to = 0; to <= n - 1; ++to) {
      if (to == pos) continue;
      Route c = without;
      c.insert(c.begin() + to, r[pos]);
      out.push_back(std::move(c));
    }
    for (int k = 0; k < points; ++k) {
      if (stop_item(k) == r[pos]) continue;
      Route c = r;
      c[pos] = stop_item(k);
      out.push_back(std::move(c));
    }
  }
  for (int pos = 0; pos < n; ++pos) {
    const int fire = r[pos];
    if (is_stop(fire) || std::find(r.begin() + pos + 1, r.end(), fire) != r.end()) continue;
    for (const int point : refills_near(s, uav, fire)) {
      Route c = r;
      c.insert(c.begin() + pos + 1, {stop_item(point), fire});
      out.push_back(std::move(c));
    }
  }
  return out;
}

// What a move may put into a route for `fire` (UAV `uav`'s): the fire alone; after a stop at
// one of refills_near's points; and the fire twice with the quickest refill between, for a fire
// one tank cannot put out.
std::vector<Route> insertions(const Scenario& s, int uav, int fire) {
  std::vector<Route> out{{fire}};
  const std::vector<int> points = refills_near(s, uav, fire);
  for (const int point : points) out.push_back({stop_item(point), fire});
  if (!points.empty()) out.push_back({fire, stop_item(points.back()), fire});
  return out;
}

// A route cut at its stops: [begin, end) of each trip's fires.
std::vector<std::pair<int, int>> trips(const Route& r) {
  std::vector<std::pair<int, int>> out;
  int begin = 0;
  for (int k = 0; k <= static_cast<int>(r.size()); ++k)
    if (k == static_cast<int>(r.size()) || is_stop(r[k])) {
      out.emplace_back(begin, k);
      begin = k + 1;
    }
  return out;
}

// Whether the fires of r[b, e) are named nowhere else in r (so moving them keeps each fire in
// one route).
bool trip_alone(const Route& r, int b, int e) {
  for (int k = b; k < e; ++k)
    for (int j = 0; j < static_cast<int>(r.size()); ++j)
      if ((j < b || j >= e) && r[j] == r[k]) return false;
  return true;
}

Route with_trip(const Route& r, std::pair<int, int> trip, const Route& from,
                std::pair<int, int> other) {
  Route c(r.begin(), r.begin() + trip.first);
  c.insert(c.end(), from.begin() + other.first, from.begin() + other.second);
  c.insert(c.end(), r.begin() + trip.second, r.end());
  return c;
}

// The fires no route names.
std::vector<int> fires_in_no_route(const Scenario& s, const Routes& routes) {
  std::vector<char> named(s.num_fires(), 0);
  for (const Route& r : routes)
    for (const int item : r)
      if (!is_stop(item)) named[item] = 1;
  std::vector<int> out;
  for (int j = 0; j < s.num_fires(); ++j)
    if (!named[j]) out.push_back(j);
  return out;
}

// A fire no route names, put into a route: at any position, alone or after a stop at the
// refill point nearest to it or the one quickest to refill at from it, or twice around that
// refill (insertions). Taken at the first that makes the plan better.
bool add_a_fire(const Scenario& s, ScoredPlan& plan, const Routes& routes,
                const std::function<bool()>& spent) {
  for (const int fire : fires_in_no_route(s, routes))
    for (int i = 0; i < static_cast<int>(routes.size()); ++i) {
      const std::vector<Route> ways = insertions(s, i, fire);
      for (int pos = 0; pos <= static_cast<int>(routes[i].size()); ++pos) {
        if (spent()) return false;
        for (const Route& items : ways) {
          Route c = routes[i];
          c.insert(c.begin() + pos, items.begin(), items.end());
          if (plan.try_adding(i, c, fire)) return true;
        }
      }
    }
  return false;
}

// A pass of the ejection below scores at most this many route pairs, or does not run: it is for
// small plans, where the moves above leave a two-step exchange undone.
constexpr std::int64_t kMaxEjectionPairs = 20'000;

// A fire no route names, in the place of a fire g that a route names once, g going to any
// position of another route: the exchange the moves above cannot make one step at a time (a fire
// only one UAV's tank can put out, held by a UAV that another could serve it with, since moving
// g alone gains nothing). Taken at the first that makes the plan better.
bool add_by_ejection(const Scenario& s, ScoredPlan& plan, const Routes& routes,
                     const std::function<bool()>& spent) {
  const std::vector<int> unnamed = fires_in_no_route(s, routes);
  std::int64_t fires = 0, places = 0;
  for (const Route& r : routes) {
    for (const int item : r) fires += !is_stop(item);
    places += static_cast<std::int64_t>(r.size()) + 1;
  }
  if (static_cast<std::int64_t>(unnamed.size()) * fires * places > kMaxEjectionPairs) return false;
  const int m = static_cast<int>(routes.size());
  for (const int fire : unnamed)
    for (int i = 0; i < m; ++i)
      for (std::size_t k = 0; k < routes[i].size(); ++k) {
        const int ejected = routes[i][k];
        if (is_stop(ejected) || std::count(routes[i].begin(), routes[i].end(), ejected) > 1)
          continue;
        Route with = routes[i];
        with[k] = fire;
        for (int j = 0; j < m; ++j) {
          if (j == i) continue;
          for (std::size_t pos = 0; pos <= routes[j].size(); ++pos) {
            if (spent()) return false;
            Route other = routes[j];
            other.insert(other.begin() + static_cast<std::ptrdiff_t>(pos), ejected);
            if (plan.try_routes(i, with, j, &other, fire)) return true;
          }
        }
      }
  return false;
}

// Route `r` without fire `fire` (every visit of it), and a stop left next to another dropped.
Route without_fire(const Route& r, int fire) {
  Route out;
  for (const int item : r) {
    if (item == fire) continue;
    if (is_stop(item) && !out.empty() && out.back() == item) continue;
    out.push_back(item);
  }
  return out;
}

// A fire a route names but nobody puts out (too late, or dry), moved: out of its route and into
// any route at any position, as insertions() puts it. Taken at
// the first that makes the plan better.
bool move_an_unserved_fire(const Scenario& s, ScoredPlan& plan, const Routes& routes,
                           InfeasiblePolicy policy, const std::function<bool()>& spent) {
  EvaluationOptions options;
  options.policy = policy;
  const Evaluation e = evaluate(s, routes, options);
  for (int from = 0; from < static_cast<int>(routes.size()); ++from) {
    std::vector<int> unserved;
    for (const int item : routes[from])
      if (!is_stop(item) && !e.fires[item].served &&
          std::find(unserved.begin(), unserved.end(), item) == unserved.end())
        unserved.push_back(item);
    for (const int fire : unserved) {
      const Route left = without_fire(routes[from], fire);
      for (int to = 0; to < static_cast<int>(routes.size()); ++to) {
        const Route& base = to == from ? left : routes[to];
        const std::vector<Route> ways = insertions(s, to, fire);
        for (int pos = 0; pos <= static_cast<int>(base.size()); ++pos) {
          if (spent()) return false;
          for (const Route& items : ways) {
            Route c = base;
            c.insert(c.begin() + pos, items.begin(), items.end());
            if (to == from ? plan.try_routes(to, c) : plan.try_routes(to, c, from, &left))
              return true;
          }
        }
      }
    }
  }
  return false;
}

}  // namespace

StopSearchStats improve_stops(const Scenario& s, Routes& routes, InfeasiblePolicy policy,
                              const std::function<bool()>& stop, std::int64_t max_evaluations) {
  ScoredPlan plan(s, routes, policy);
  const int m = static_cast<int>(routes.size());
  auto spent = [&] { return plan.evaluations() >= max_evaluations || stop(); };
  for (bool improved = true; improved && !spent();) {
    improved = false;
    for (int i = 0; i < m && !spent(); ++i)
      for (const Route& c : route_candidates(s, i, routes[i])) {
        if (spent()) break;
        if (plan.try_routes(i, c)) {
          improved = true;
          break;  // the route changed: its candidates are made again on the next pass
        }
      }
    for (int i = 0; i < m && !spent(); ++i)
      for (int j = i + 1; j < m && !spent(); ++j) {
        bool swapped = false;
        for (const auto& a : trips(routes[i])) {
          if (swapped || spent()) break;
          if (!trip_alone(routes[i], a.first, a.second)) continue;
          for (const auto& b : trips(routes[j])) {
            if (a.first == a.second && b.first == b.second) continue;
            if (!trip_alone(routes[j], b.first, b.second)) continue;
            const Route ri = with_trip(routes[i], a, routes[j], b);
            const Route rj = with_trip(routes[j], b, routes[i], a);
            if (plan.try_routes(i, ri, j, &rj)) {
              improved = swapped = true;
              break;
            }
          }
        }
      }
    if (!spent() && add_a_fire(s, plan, routes, spent)) improved = true;
    if (!spent() && add_by_ejection(s, plan, routes, spent)) improved = true;
    if (!spent() && move_an_unserved_fire(s, plan, routes, policy, spent)) improved = true;
  }
  return {plan.moves(), plan.evaluations()};
}

}  // namespace garst::search
