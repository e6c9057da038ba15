#include "garst/schedule/evaluator.hpp"

#include <algorithm>
#include <cmath>

#include "garst/schedule/crews.hpp"
#include "garst/schedule/supplies.hpp"

namespace garst {
namespace {

// The one simulation of a route, step by step with advance() from route_start(). For each task
// it calls on_task(fire, step, before), `before` being the UAV's state before the task.
template <class OnTask>
RouteResult simulate(const Scenario& s, int uav, std::span<const int> route,
                     InfeasiblePolicy policy, OnTask&& on_task) {
  RouteResult r;
  RouteState state = route_start(s, uav);
  for (const int fire : route) {
    const RouteState before = state;
    const TaskStep step = advance(s, uav, state, fire, policy);
    on_task(fire, step, before);
    r.add(step, state, s.weight(fire));
  }
  return r;
}

struct NoTask {
  void operator()(int, const TaskStep&, const RouteState&) const {}
};

}  // namespace

RouteResult evaluate_route(const Scenario& s, int uav, std::span<const int> route,
                           InfeasiblePolicy policy) {
  if (s.has_supplies()) return supplied_route(s, uav, route, policy);
  return simulate(s, uav, route, policy, NoTask{});
}

namespace {

// The objective of the plan whose UAV i flies route_of(i).
template <class RouteOf>
Objective objective_of(const Scenario& s, int uavs, RouteOf route_of, InfeasiblePolicy policy) {
  PlanTotal total(s);
  for (int i = 0; i < uavs; ++i) {
    const std::span<const int> route = route_of(i);
    total.add(evaluate_route(s, i, route, policy), route);
  }
  return total.objective();
}

}  // namespace

Objective evaluate_objective(const Scenario& s, const Routes& routes, InfeasiblePolicy policy) {
  if (s.has_supplies()) return supplied_objective(s, routes, policy);
  if (has_crews(s, routes)) return crew_objective(s, routes, policy);
  return objective_of(
      s, static_cast<int>(routes.size()), [&](int i) { return std::span<const int>(routes[i]); },
      policy);
}

Objective evaluate_objective(const Scenario& s, std::span<const int> order,
                             std::span<const int> counts, InfeasiblePolicy policy) {
  if (s.has_supplies()) {  // the giant tour is cut into Routes: the supplies' path takes those
    Routes routes;
    std::size_t first = 0;
    for (const int count : counts) {
      routes.emplace_back(order.begin() + first, order.begin() + first + count);
      first += count;
    }
    return supplied_objective(s, routes, policy);
  }
  std::size_t begin = 0;
  return objective_of(
      s, static_cast<int>(counts.size()),
      [&](int i) {
        const std::span<const int> route = order.subspan(begin, counts[i]);
        begin += counts[i];
        return route;
      },
      policy);
}

Evaluation evaluate(const Scenario& s, const Routes& routes, const EvaluationOptions& options) {
  if (s.has_supplies()) return evaluate_supplied(s, routes, options);
  if (has_crews(s, routes)) return evaluate_crews(s, routes, options);
  Evaluation e;
  Metrics& m = e.metrics;
  PlanTotal total(s);
  double fer_sum = 0;
  int served = 0;
  for (int i = 0; i < static_cast<int>(routes.size()); ++i) {
    const RouteResult r =
        simulate(s, i, routes[i], options.policy,
                 [&](int fire, const TaskStep& step, const RouteState& before) {
                   // The flight, if the UAV makes it: from where it was, when it was free there.
                   if (flies_to(step, options.policy))
                     e.legs.push_back({i, before.at, Place::at_fire(fire), before.free, step.arrive,
                                       static_cast<int>(e.schedule.size())});
                   const double area = s.area_at(fire, step.start);
                   e.schedule.push_back({i, fire, step.start, area, step.quench,
                                         step.start + step.quench, step.feasible, step.arrive});
                   if (step.feasible) {
                     fer_sum += (area - s.initial_area(fire)) / s.initial_area(fire);
                     ++served;
                   }
                 });
    total.add(r, routes[i]);
    m.completion_time_s = std::max(m.completion_time_s, r.completion);
  }
  const Objective o = total.objective();
  m.infeasible = o.infeasible;
  m.unserved_weight = o.unserved_weight;
  m.total_quench_time_s = o.total_quench;
  m.success = m.infeasible == 0;
  m.mean_fer = served > 0 ? fer_sum / served : 0.0;
  m.J = e.objective().J(options.kappa);
  if (options.fire_outcomes) describe_fires(s, routes, e);
  return e;
}

std::span<const Leg> Evaluation::legs_of(int uav) const {
  // The legs are in UAV order.
  const auto first = std::partition_point(legs.begin(), legs.end(),
                                          [uav](const Leg& leg) { return leg.uav < uav; });
  const auto last =
      std::partition_point(first, legs.end(), [uav](const Leg& leg) { return leg.uav == uav; });
  return {first, last};
}

std::optional<std::string> validate_routes(const Scenario& s, const Routes& routes) {
  if (static_cast<int>(routes.size()) != s.num_uavs())
    return "routes must have one list per UAV (" + std::to_string(s.num_uavs()) + "), got " +
           std::to_string(routes.size());
  std::vector<int> route_of(s.num_fires(), -1);  // the last route seen naming each fire
  for (std::size_t i = 0; i < routes.size(); ++i) {
    for (std::size_t k = 0; k < routes[i].size(); ++k) {
      const int f = routes[i][k];
      const std::string where = "routes[" + std::to_string(i) + "][" + std::to_string(k) + "]";
      if (is_stop(f) && s.num_points() > 0) {
        if (stop_point(f) >= s.num_points())
          return where + " must be a stop at a refill point in [0, " +
                 std::to_string(s.num_points()) + ") (got " + std::to_string(stop_point(f)) + ")";
        continue;
      }
      if (f < 0 || f >= s.num_fires())
        return where + " must be a fire index in [0, " + std::to_string(s.num_fires()) + ") (got " +
               std::to_string(f) + ")";
      if (route_of[f] == static_cast<int>(i) && !s.has_supplies())
        return where + " names fire " + std::to_string(f) + " twice in one route";
      route_of[f] = static_cast<int>(i);
    }
  }
  if (s.has_supplies()) return supplied_routes_problem(s, routes);
  return std::nullopt;
}

}  // namespace garst
