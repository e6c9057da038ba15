// The one evaluator (DESIGN.md §2): routes in, schedule and metrics out. Every solver proposes
// routes and scores them here, and only here.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "garst/model/scenario.hpp"

namespace garst {

using Route = std::vector<int>;
using Routes = std::vector<Route>;  // one route per UAV, fire indices in visit order

// What a UAV does with a task it cannot start before the deadline.
//  skip  (default): it does not fly there and spends no time on it.
//  visit: it still flies there (arriving too late) and continues from there.
enum class InfeasiblePolicy { skip, visit };

struct EvaluationOptions {
  InfeasiblePolicy policy = InfeasiblePolicy::skip;
  double kappa = 1e6;  // the paper's penalty per infeasible task in J, seconds
};

// The objective, compared lexicographically: fewer infeasible fires first, then less quench time.
struct Objective {
  int infeasible = 0;
  double total_quench = 0;  // s, over feasible tasks only

  friend bool operator<(const Objective& a, const Objective& b) {
    if (a.infeasible != b.infeasible) return a.infeasible < b.infeasible;
    return a.total_quench < b.total_quench;
  }
  double J(double kappa) const { return total_quench + kappa * infeasible; }
};

// One UAV's route summarised.
struct RouteResult {
  int infeasible = 0;
  double total_quench = 0;
  double completion = 0;  // end of the last served task (0 if none)
};

struct Task {
  int uav = 0, fire = 0;
  double start_s = 0;        // arrival time (T_s)
  double start_area_m2 = 0;  // A(T_s)
  double quench_s = 0;       // Q (0 when infeasible)
  double end_s = 0;          // T_s + Q (= T_s when infeasible)
  bool feasible = false;
};

struct Metrics {
  bool success = false;
  int infeasible = 0;
  double total_quench_time_s = 0;
  double completion_time_s = 0;
  double mean_fer = 0;
  double J = 0;
};

struct Evaluation {
  std::vector<Task> schedule;
  Metrics metrics;
  Objective objective() const { return {metrics.infeasible, metrics.total_quench_time_s}; }
};

// The fast path: one UAV's route.
RouteResult evaluate_route(const Scenario& s, int uav, std::span<const int> route,
                           InfeasiblePolicy policy = InfeasiblePolicy::skip);

// Objective of a whole plan. Fires in no route count as infeasible. `routes` must be valid
// (see validate_routes); solvers only produce valid ones.
Objective evaluate_objective(const Scenario& s, const Routes& routes,
                             InfeasiblePolicy policy = InfeasiblePolicy::skip);

// The same for a giant tour `order` cut into consecutive routes of lengths `counts`
// (the paper's two-part chromosome), without building Routes.
Objective evaluate_objective(const Scenario& s, std::span<const int> order,
                             std::span<const int> counts,
                             InfeasiblePolicy policy = InfeasiblePolicy::skip);

// The full schedule and metrics.
Evaluation evaluate(const Scenario& s, const Routes& routes, const EvaluationOptions& options = {});

// Why `routes` is not a valid plan for `s` (wrong number of routes, unknown fire, a fire
// twice), as "routes[i][k] ..." text; nullopt when valid.
std::optional<std::string> validate_routes(const Scenario& s, const Routes& routes);

}  // namespace garst
