#include "garst/schedule/evaluator.hpp"

#include <algorithm>
#include <cmath>

#include "garst/model/physics.hpp"

namespace garst {
namespace {

// The one simulation of a route, step by step with advance(). For each task it calls
// on_task(fire, start, quench, feasible); quench is 0 for an infeasible task.
template <class OnTask>
RouteResult simulate(const Scenario& s, int uav, std::span<const int> route,
                     InfeasiblePolicy policy, OnTask&& on_task) {
  RouteResult r;
  RouteState state;
  for (const int fire : route) {
    const TaskStep step = advance(s, uav, state, fire, policy);
    on_task(fire, step.start, step.quench, step.feasible);
    if (step.feasible) {
      r.total_quench += step.quench;
      r.completion = state.free;
    } else {
      ++r.infeasible;
    }
  }
  return r;
}

struct NoTask {
  void operator()(int, double, double, bool) const {}
};

}  // namespace

RouteResult evaluate_route(const Scenario& s, int uav, std::span<const int> route,
                           InfeasiblePolicy policy) {
  return simulate(s, uav, route, policy, NoTask{});
}

Objective evaluate_objective(const Scenario& s, const Routes& routes, InfeasiblePolicy policy) {
  Objective o;
  int assigned = 0;
  for (int i = 0; i < static_cast<int>(routes.size()); ++i) {
    const RouteResult r = evaluate_route(s, i, routes[i], policy);
    o.infeasible += r.infeasible;
    o.total_quench += r.total_quench;
    assigned += static_cast<int>(routes[i].size());
  }
  o.infeasible += s.num_fires() - assigned;
  return o;
}

Objective evaluate_objective(const Scenario& s, std::span<const int> order,
                             std::span<const int> counts, InfeasiblePolicy policy) {
  Objective o;
  std::size_t begin = 0;
  for (int i = 0; i < static_cast<int>(counts.size()); ++i) {
    const RouteResult r = evaluate_route(s, i, order.subspan(begin, counts[i]), policy);
    o.infeasible += r.infeasible;
    o.total_quench += r.total_quench;
    begin += counts[i];
  }
  o.infeasible += s.num_fires() - static_cast<int>(begin);
  return o;
}

Evaluation evaluate(const Scenario& s, const Routes& routes, const EvaluationOptions& options) {
  Evaluation e;
  Metrics& m = e.metrics;
  double fer_sum = 0;
  int served = 0, assigned = 0;
  for (int i = 0; i < static_cast<int>(routes.size()); ++i) {
    const RouteResult r = simulate(
        s, i, routes[i], options.policy, [&](int fire, double start, double q, bool feasible) {
          const double area = s.area_at(fire, start);
          e.schedule.push_back({i, fire, start, area, q, start + q, feasible});
          if (feasible) {
            fer_sum += (area - s.initial_area(fire)) / s.initial_area(fire);
            ++served;
          }
        });
    m.infeasible += r.infeasible;
    m.total_quench_time_s += r.total_quench;
    m.completion_time_s = std::max(m.completion_time_s, r.completion);
    assigned += static_cast<int>(routes[i].size());
  }
  m.infeasible += s.num_fires() - assigned;
  m.success = m.infeasible == 0;
  m.mean_fer = served > 0 ? fer_sum / served : 0.0;
  m.J = e.objective().J(options.kappa);
  return e;
}

std::optional<std::string> validate_routes(const Scenario& s, const Routes& routes) {
  if (static_cast<int>(routes.size()) != s.num_uavs())
    return "routes must have one list per UAV (" + std::to_string(s.num_uavs()) + "), got " +
           std::to_string(routes.size());
  std::vector<char> seen(s.num_fires(), 0);
  for (std::size_t i = 0; i < routes.size(); ++i) {
    for (std::size_t k = 0; k < routes[i].size(); ++k) {
      const int f = routes[i][k];
      const std::string where = "routes[" + std::to_string(i) + "][" + std::to_string(k) + "]";
      if (f < 0 || f >= s.num_fires())
        return where + " must be a fire index in [0, " + std::to_string(s.num_fires()) +
               ") (got " + std::to_string(f) + ")";
      if (seen[f]) return where + " names fire " + std::to_string(f) + " twice";
      seen[f] = 1;
    }
  }
  return std::nullopt;
}

}  // namespace garst
