#include "garst/schedule/supplies.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "garst/schedule/crews.hpp"
#include "garst/schedule/supplied_run.hpp"

namespace garst {
namespace {

using supplies_detail::FireRecord;
using supplies_detail::RouteRun;
using supplies_detail::Visit;

// Runs UAV `uav`'s route, calling on_visit(fire, visit, before) for each fire visit and
// on_stop(stop, before) for each stop, the home flight included; `before` is where the UAV was
// and when it was free there.
template <class OnVisit, class OnStop>
void run_route(RouteRun& run, std::span<const int> route, OnVisit&& on_visit, OnStop&& on_stop) {
  for (const int item : route) {
    const RouteState before{run.at(), run.free()};
    if (is_stop(item))
      on_stop(run.stop(stop_point(item)), before);
    else
      on_visit(item, run.fire(item), before);
  }
  const RouteState before{run.at(), run.free()};
  if (const auto home = run.home()) on_stop(*home, before);
}

// The search's runs, one per thread, reused.
RouteRun& scratch_run(const Scenario& s, int uav, InfeasiblePolicy policy) {
  thread_local RouteRun run(s, uav, policy);
  run.reset(s, uav, policy, false);
  return run;
}

struct Ignore {
  template <class... Args>
  void operator()(const Args&...) const {}
};

}  // namespace

RouteResult supplied_route(const Scenario& s, int uav, std::span<const int> route,
                           InfeasiblePolicy policy) {
  RouteRun& run = scratch_run(s, uav, policy);
  run_route(run, route, Ignore{}, Ignore{});
  return run.finish();
}

Objective supplied_objective(const Scenario& s, const Routes& routes, InfeasiblePolicy policy) {
  PlanTotal total(s);
  for (int i = 0; i < static_cast<int>(routes.size()); ++i) {
    RouteRun& run = scratch_run(s, i, policy);
    run_route(run, routes[i], Ignore{}, Ignore{});
    total.add(run.finish(), run.fires_named(), run.weight_named());
  }
  return total.objective();
}

Evaluation evaluate_supplied(const Scenario& s, const Routes& routes,
                             const EvaluationOptions& options) {
  Evaluation e;
  e.fires.resize(s.num_fires());
  Metrics& m = e.metrics;
  PlanTotal total(s);
  double fer_sum = 0;
  int served = 0;
  for (int i = 0; i < static_cast<int>(routes.size()); ++i) {
    auto on_visit = [&](int fire, const Visit& v, const RouteState& before) {
      if (v.flies)
        e.legs.push_back({i, before.at, Place::at_fire(fire), before.free, v.step.arrive,
                          static_cast<int>(e.schedule.size()), -1});
      e.schedule.push_back({i, fire, v.step.start, v.area, v.step.quench,
                            v.step.start + v.step.quench, v.step.feasible, v.step.arrive,
                            v.tank_empty});
    };
    auto on_stop = [&](const StopVisit& stop, const RouteState& before) {
      e.legs.push_back({i, before.at, Place::at_point(stop.point), before.free, stop.arrive_s, -1,
                        static_cast<int>(e.stops.size())});
      e.stops.push_back(stop);
    };
    RouteRun run(s, i, options.policy, true);
    run_route(run, routes[i], on_visit, on_stop);
    for (const FireRecord& r : run.records()) {
      if (r.state != FireRecord::State::out) continue;
      FireOutcome& f = e.fires[r.fire];
      f.crew = {i};
      f.served = true;
      f.first_spray_s = r.first_spray;
      f.out_s = r.out_s;
      if (r.visits > 1) f.spray_changes = run.changes()[r.changes];
      fer_sum += (r.first_area - s.initial_area(r.fire)) / s.initial_area(r.fire);
      ++served;
    }
    e.levels.insert(e.levels.end(), run.levels().begin(), run.levels().end());
    const RouteResult result = run.finish();
    total.add(result, run.fires_named(), run.weight_named());
    m.completion_time_s = std::max(m.completion_time_s, result.completion);
  }
  const Objective o = total.objective();
  m.infeasible = o.infeasible;
  m.unserved_weight = o.unserved_weight;
  m.total_quench_time_s = o.total_quench;
  m.battery_excess_s = o.battery_excess;
  m.success = m.infeasible == 0 && o.battery_excess == 0;
  m.mean_fer = served > 0 ? fer_sum / served : 0.0;
  m.J = e.objective().J(options.kappa);
  describe_fires(s, routes, e);
  for (const Task& t : e.schedule)  // sprayed, ran dry, and never put out
    if (t.tank_empty && !e.fires[t.fire].served && e.fires[t.fire].smallest_team > 0)
      e.fires[t.fire].reason = UnservedReason::out_of_water;
  if (!options.fire_outcomes) e.fires.clear();
  return e;
}

std::optional<std::string> supplied_routes_problem(const Scenario& s, const Routes& routes) {
  std::vector<int> route_of(s.num_fires(), -1);
  // The trip (the stretch between two stops, counted over all routes) each fire was last named
  // in: linear in the routes' length, however many stops they hold.
  std::vector<std::int64_t> trip_of(s.num_fires(), -1);
  std::int64_t trip = 0;
  for (std::size_t i = 0; i < routes.size(); ++i, ++trip) {
    for (std::size_t k = 0; k < routes[i].size(); ++k) {
      const int item = routes[i][k];
      if (is_stop(item)) {
        ++trip;
        continue;
      }
      const std::string where = "routes[" + std::to_string(i) + "][" + std::to_string(k) + "]";
      if (route_of[item] >= 0 && route_of[item] != static_cast<int>(i))
        return where + " names fire " + std::to_string(item) + ", which routes[" +
               std::to_string(route_of[item]) +
               "] names too: crews are not modelled with tanks, batteries or stops yet";
      if (trip_of[item] == trip)
        return where + " names fire " + std::to_string(item) +
               " twice in one route with no refill stop between";
      route_of[item] = static_cast<int>(i);
      trip_of[item] = trip;
    }
  }
  return std::nullopt;
}

namespace {

// Whether a stop at `point` before `fire` lets the visit put the fire out, or keeps the battery,
// where going straight would not; the stop is taken only then.
bool stop_helps(const RouteRun& straight_run, const Visit& straight, RouteRun with_stop, int point,
                int fire) {
  with_stop.stop(point);
  const Visit v = with_stop.fire(fire);
  const bool tank_fixed = !straight.puts_out && v.puts_out;
  const bool battery_fixed =
      straight_run.battery_margin_home() < 0 && with_stop.battery_margin_home() >= 0;
  return tank_fixed || battery_fixed;
}

}  // namespace

Route with_refill_rule(const Scenario& s, int uav, std::span<const int> route) {
  Route out;
  RouteRun run(s, uav, InfeasiblePolicy::skip);
  for (const int fire : route) {
    RouteRun straight = run;
    const Visit v = straight.fire(fire);
    const bool short_of_water = v.step.feasible && !v.puts_out;
    const bool short_of_battery = v.flies && straight.battery_margin_home() < 0;
    if (short_of_water || short_of_battery) {
      const int point = short_of_battery ? run.nearest_base() : run.nearest_point();
      if (point >= 0 && stop_helps(straight, v, run, point, fire)) {
        run.stop(point);
        out.push_back(stop_item(point));
      }
    }
    run.fire(fire);
    out.push_back(fire);
  }
  return out;
}

namespace {

// Greedy's choice for one UAV: the fire it can put out that adds the least quench time per unit
// of priority (the earlier deadline, then the lower index, on a tie), straight or, only where
// going straight would not do, after a stop at the refill point nearest to it (a base when the
// battery is short). −1 when there is none.
struct GreedyPick {
  int fire = -1, stop = -1;  // stop: the refill point, or −1
  double cost = INFINITY;
};

GreedyPick greedy_pick(const Scenario& s, int uav, const RouteRun& run,
                       const std::vector<char>& taken) {
  GreedyPick best;
  const int water = run.nearest_point(), base = run.nearest_base();
  for (int f = 0; f < s.num_fires(); ++f) {
    if (taken[f]) continue;
    const std::array<int, 3> options{-1, water, base == water ? -1 : base};
    for (std::size_t k = 0; k < options.size(); ++k) {
      const int stop = options[k];
      if (k > 0 && stop < 0) continue;  // no such point, or the same one again
      RouteRun probe = run.probe();
      if (stop >= 0) probe.stop(stop);
      const Visit v = probe.fire(f);
      if (!v.puts_out || probe.battery_margin_home() < 0) continue;
      const double cost = v.step.quench / weight_as_priority(s.weight(f));
      if (cost < best.cost ||
          (cost == best.cost && best.fire >= 0 && s.deadline(uav, f) < s.deadline(uav, best.fire)))
        best = {f, stop, cost};
      break;  // straight when it does: a stop only where it must
    }
  }
  return best;
}

}  // namespace

Routes greedy_supplied_routes(const Scenario& s) {
  const int m = s.num_uavs();
  std::vector<RouteRun> runs;
  for (int i = 0; i < m; ++i) runs.emplace_back(s, i, InfeasiblePolicy::skip);
  Routes routes(m);
  std::vector<char> taken(s.num_fires(), 0), active(m, 1);
  for (;;) {
    int uav = -1;
    for (int i = 0; i < m; ++i)
      if (active[i] && (uav < 0 || runs[i].free() < runs[uav].free())) uav = i;
    if (uav < 0) break;
    const GreedyPick pick = greedy_pick(s, uav, runs[uav], taken);
    if (pick.fire < 0) {
      active[uav] = 0;
      continue;
    }
    if (pick.stop >= 0) {
      runs[uav].stop(pick.stop);
      routes[uav].push_back(stop_item(pick.stop));
    }
    runs[uav].fire(pick.fire);
    routes[uav].push_back(pick.fire);
    taken[pick.fire] = 1;
  }
  return routes;
}

Routes with_refill_rule(const Scenario& s, const Routes& routes) {
  Routes out;
  for (int i = 0; i < static_cast<int>(routes.size()); ++i)
    out.push_back(with_refill_rule(s, i, routes[i]));
  return out;
}

}  // namespace garst
