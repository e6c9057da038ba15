// The one evaluator (docs/model.md): routes in, schedule and metrics out. Every solver proposes
// routes and scores them here, and only here.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "garst/model/scenario.hpp"
#include "garst/util/choices.hpp"

namespace garst {

using Route = std::vector<int>;
using Routes = std::vector<Route>;  // one route per UAV, fire indices in visit order

// A route's items are fire indices (≥ 0) and, in scenarios with refill points, stops: refill
// point k (Scenario::point) is the item −1 − k (docs/model.md#water-and-batteries). Files write a
// stop as {"stop": "ID"}.
constexpr int stop_item(int point) { return -1 - point; }
constexpr bool is_stop(int item) { return item < 0; }
constexpr int stop_point(int item) { return -1 - item; }

// What a UAV does with a task it cannot start before the deadline.
//  skip  (default): it does not fly there and spends no time on it.
//  visit: it still flies there (arriving too late) and continues from there.
enum class InfeasiblePolicy { skip, visit };
inline constexpr Choices<InfeasiblePolicy, 2> kInfeasiblePolicies{
    {{"skip", InfeasiblePolicy::skip}, {"visit", InfeasiblePolicy::visit}}};

struct EvaluationOptions {
  InfeasiblePolicy policy = InfeasiblePolicy::skip;
  double kappa = 1e6;  // the paper's penalty per infeasible task in J, seconds
  // Fill Evaluation::fires (crews, reasons, smallest teams); inner loops that read only the
  // schedule or the metrics turn it off.
  bool fire_outcomes = true;
};

// The objective, compared lexicographically: less unserved priority first, then less quench
// time (docs/model.md#objective). The unserved priority is a weight in whole millionths
// (model/scenario.hpp): with every priority 1 it is the number of infeasible fires times
// kPriorityUnit, and the order is the paper's (fewer infeasible fires, then less quench time).
//
// Ahead of both comes the battery excess: seconds flown past the UAVs' endurance (docs/model.md
// #water-and-batteries), 0 for every plan that can be flown and for every UAV without a battery
// limit, so that the search is steered to plans that can be flown and never prefers one that
// cannot.
struct Objective {
  std::int64_t unserved_weight = 0;  // Σ of the unserved fires' weights
  int infeasible = 0;                // how many fires are unserved
  double total_quench = 0;           // s, over feasible tasks only
  double battery_excess = 0;         // s flown past the endurance, over all sorties

  friend bool operator<(const Objective& a, const Objective& b) {
    if (a.battery_excess != b.battery_excess) return a.battery_excess < b.battery_excess;
    if (a.unserved_weight != b.unserved_weight) return a.unserved_weight < b.unserved_weight;
    return a.total_quench < b.total_quench;
  }
  // The paper's J = Q + κ·(infeasible fires), each fire weighing its priority.
  double J(double kappa) const {
    return total_quench + kappa * weight_as_priority(unserved_weight);
  }
};

struct Task {
  int uav = 0, fire = 0;
  double start_s = 0;        // T_s: arrival, or the fire's report if later (the UAV waits)
  double start_area_m2 = 0;  // A(T_s)
  double quench_s = 0;       // Q (0 when infeasible)
  double end_s = 0;          // T_s + Q (= T_s when infeasible)
  bool feasible = false;
  double arrive_s =
      0;  // when the UAV reaches the fire (≤ start_s; where it would, if it does not go)
  // The UAV's tank ran dry before the fire was out: it sprayed quench_s and left
  // (docs/model.md#water-and-batteries). Never set without tanks.
  bool tank_empty = false;
};

// A UAV's stop at a refill point: it arrives, refills from arrive_s to end_s (refill_s), and
// flies on. The last stop of a UAV with a battery limit may be its flight home to the nearest
// base after its last fire (home: no refill, end_s = arrive_s).
struct StopVisit {
  int uav = 0, point = 0;
  double arrive_s = 0, end_s = 0;
  bool home = false;
};

// A UAV's tank and battery at one moment (docs/model.md#tank-and-battery-levels): the seconds of
// spraying left in its tank and of flight left on its battery (below 0: past its endurance);
// INFINITY for one it does not carry. Between two points of one UAV each level is linear, so
// a picture joins them; a step (a refill, a battery swap) is two points at one time.
struct LevelPoint {
  int uav = 0;
  double t_s = 0, tank_s = 0, battery_s = 0;
  friend bool operator==(const LevelPoint&, const LevelPoint&) = default;
};

struct Metrics {
  bool success = false;
  int infeasible = 0;
  std::int64_t unserved_weight = 0;  // Σ of the unserved fires' weights (model/scenario.hpp)
  double total_quench_time_s = 0;
  double completion_time_s = 0;
  double mean_fer = 0;
  double J = 0;
  // s flown past the endurance, over all sorties (0: the plan can be flown); only for scenarios
  // with supplies (docs/model.md#water-and-batteries), absent otherwise.
  std::optional<double> battery_excess_s{};
};

// A place a UAV can be at: its own start position, a fire, or a refill point. Every flight goes
// from one place to another.
struct Place {
  enum class Kind : int { start, fire, point };
  Kind kind = Kind::start;
  int index = -1;  // the fire or refill point (scenario index); -1 for the start

  static constexpr Place start() { return {}; }
  static constexpr Place at_fire(int fire) { return {Kind::fire, fire}; }
  static constexpr Place at_point(int point) { return {Kind::point, point}; }
  bool is_start() const { return kind == Kind::start; }
  bool is_point() const { return kind == Kind::point; }
  friend bool operator==(const Place&, const Place&) = default;
};

// Where `place` is for UAV `uav`, in the scenario's plane (m): its start, or the fire's centre.
inline std::array<double, 2> place_position(const Scenario& s, int uav, const Place& place) {
  if (place.is_start()) return {s.spec().uavs[uav].x, s.spec().uavs[uav].y};
  if (place.is_point()) return {s.point(place.index).x, s.point(place.index).y};
  const FireSpec& f = s.spec().fires[place.index];
  return {f.x, f.y};
}

// One flight of a UAV: from a place to a fire, leaving when the UAV is free where it was and
// arriving after the scenario's flight time (docs/model.md#schedules). The task it flies to
// starts at arrive_s, or later if the fire is reported later (the UAV waits there).
struct Leg {
  int uav = 0;
  Place from, to;
  double depart_s = 0, arrive_s = 0;
  int task = -1;  // the index in Evaluation::schedule of the task at `to`, or −1 for a stop
  int stop = -1;  // the index in Evaluation::stops of the stop at `to`, or −1 for a task
};

// Why a fire is not put out (docs/model.md#unserved-fires): no team of the UAVs could take it
// even flying straight there (out of reach), the crew the plan sent could not (too large), or the
// plan sends no UAV; or, with tanks (docs/model.md#water-and-batteries), the plan's UAVs sprayed
// it but ran dry before it was out, and none came back in time (out of water).
enum class UnservedReason { none, out_of_reach, too_large, not_sent, out_of_water };
inline constexpr Choices<UnservedReason, 5> kUnservedReasons{
    {{"none", UnservedReason::none},
     {"out_of_reach", UnservedReason::out_of_reach},
     {"too_large", UnservedReason::too_large},
     {"not_sent", UnservedReason::not_sent},
     {"out_of_water", UnservedReason::out_of_water}}};

// A moment the crew spraying a fire changed: the fire's area then and the crew's summed quench
// rate from then on (0: nobody is left). From one change to the next the area follows
// FireModel::area_under_spray(area_m2, rate, t − t_s).
struct SprayChange {
  double t_s = 0, area_m2 = 0, rate = 0;
  friend bool operator==(const SprayChange&, const SprayChange&) = default;
};

// One fire's outcome under a plan: who put it out and when, or why nobody did.
struct FireOutcome {
  std::vector<int> crew;  // the UAVs that sprayed it, in the order they began
  bool served = false;
  double first_spray_s = 0, out_s = 0;  // when served: its quench time is out_s − first_spray_s
  UnservedReason reason = UnservedReason::none;
  // The fewest UAVs that could still take it together at their earliest arrivals (0: no team
  // of the whole fleet could): docs/model.md#crews.
  int smallest_team = 0;
  // Plans with crews: every change of the crew present, from the first spray to the fire out
  // (area 0) or given up (rate 0), so that a picture draws the fire's area from the evaluator's
  // own record. Empty for a plan without crews (its tasks say it all) and for a fire never sprayed.
  std::vector<SprayChange> spray_changes;
};

struct Evaluation {
  std::vector<Task> schedule;  // per UAV in UAV order, its tasks in visit order
  // Every flight the UAVs make, in the same order: one per task the UAV flies to, which under
  // `skip` leaves out the tasks it reaches too late and under `visit` keeps them.
  std::vector<Leg> legs;
  Metrics metrics;
  std::vector<FireOutcome> fires;  // one per fire (empty when options.fire_outcomes is off)
  bool crews = false;              // some fire is in two or more routes (docs/model.md#crews)
  std::vector<StopVisit> stops{};  // per UAV in UAV order, its stops in visit order
  // With supplies: per UAV that carries a tank or a battery limit, in UAV order, its levels from
  // its start to its last item (its flight home included), in time order. Empty otherwise.
  std::vector<LevelPoint> levels{};
  Objective objective() const {
    return {metrics.unserved_weight, metrics.infeasible, metrics.total_quench_time_s,
            metrics.battery_excess_s.value_or(0.0)};
  }
  // The legs of UAV `uav`, in visit order.
  std::span<const Leg> legs_of(int uav) const;
};

// Where a UAV is between tasks: the last place it went to and when it is free there. A route
// begins in route_start() and moves only in advance(), never in a state built by hand.
struct RouteState {
  Place at;
  double free = 0;
};

// The state a route of UAV `uav` begins in: the one place that says where and when a route
// starts (docs/model.md#schedules): at the UAV's start position, when it becomes available.
inline RouteState route_start(const Scenario& s, int uav) {
  return {Place::start(), s.available(uav)};
}

// One task of a route simulated: the UAV's arrival, the task's start (the arrival, or the fire's
// report if later), its quench time (0 when infeasible), feasibility.
struct TaskStep {
  double arrive = 0, start = 0, quench = 0;
  bool feasible = false;
};

// One UAV's route summarised.
struct RouteResult {
  int infeasible = 0;
  std::int64_t unserved_weight = 0;  // the infeasible tasks' fires' weights
  double total_quench = 0;
  double completion = 0;      // end of the last served task (0 if none)
  double battery_excess = 0;  // s flown past the endurance (docs/model.md#water-and-batteries)

  // Counts one task of a fire weighing `weight`, `after` being the UAV's state once it is done:
  // the one place a route's totals are summed, in route order, so every caller's sums are the
  // same to the bit.
  void add(const TaskStep& step, const RouteState& after, std::int64_t weight) {
    if (step.feasible) {
      total_quench += step.quench;
      completion = after.free;
    } else {
      ++infeasible;
      unserved_weight += weight;
    }
  }
};

// Sums a plan's routes into its objective, the one place that does: fires in no route count
// as infeasible.
class PlanTotal {
 public:
  explicit PlanTotal(const Scenario& s) : s_(&s) {}
  void add(const RouteResult& route, std::span<const int> fires) {
    std::int64_t weight = 0;
    for (const int fire : fires) weight += s_->weight(fire);
    add(route, static_cast<int>(fires.size()), weight);
  }
  // A route that names `assigned` fires (each once) of total weight `assigned_weight`.
  void add(const RouteResult& route, int assigned, std::int64_t assigned_weight) {
    sum_.unserved_weight += route.unserved_weight;
    sum_.infeasible += route.infeasible;
    sum_.total_quench += route.total_quench;
    sum_.battery_excess += route.battery_excess;
    assigned_ += assigned;
    assigned_weight_ += assigned_weight;
  }
  Objective objective() const {
    return {sum_.unserved_weight + s_->total_weight() - assigned_weight_,
            sum_.infeasible + s_->num_fires() - assigned_, sum_.total_quench, sum_.battery_excess};
  }

 private:
  const Scenario* s_;
  int assigned_ = 0;
  std::int64_t assigned_weight_ = 0;
  Objective sum_;
};

// When UAV `uav`, in `state`, arrives at `fire` if it flies there next: the first flight leaves
// the UAV's start position, a later one the last place the UAV went to, when its work there
// ended.
inline double arrival(const Scenario& s, int uav, const RouteState& state, int fire) {
  return state.free + (state.at.is_start() ? s.flight_time_from_start(uav, fire)
                                           : s.flight_time(uav, state.at.index, fire));
}

// The task (uav, fire) if the UAV arrives at the fire at `arrive`, wherever it came from.
inline TaskStep task_on_arrival(const Scenario& s, int uav, int fire, double arrive) {
  // A UAV that arrives before the fire is reported waits there (docs/model.md#release-times).
  const double start = std::max(arrive, s.appears(fire));
  // Feasible iff T_s < T_d. The quench time is +inf from T_d on; testing it as well keeps a start
  // a rounding error before T_d from producing an infinite quench time.
  const double quench = s.quench_time_from(uav, fire, start);
  if (start < s.deadline(uav, fire) && quench < INFINITY) {
    // A UAV known to be lost before the quench would end cannot serve the fire: a plan counts
    // only the quenches it finishes (docs/model.md#losses).
    if (start + quench <= s.lost(uav)) return {arrive, start, quench, true};
  }
  return {arrive, start, 0.0, false};
}

// The rule of the schedule (docs/model.md#schedules), in one place: what happens if UAV `uav`,
// in `state`, takes `fire` next: the flight, then the task on arrival. Every solver that asks
// "can this UAV still serve that fire, and at what cost" asks here. Inline because it is the
// inner loop of every solver.
inline TaskStep next_task(const Scenario& s, int uav, const RouteState& state, int fire) {
  return task_on_arrival(s, uav, fire, arrival(s, uav, state, fire));
}

// Whether the UAV flies to a task it takes: always to a feasible one; to an infeasible one only
// under `visit` (docs/model.md#infeasible-policy).
inline bool flies_to(const TaskStep& step, InfeasiblePolicy policy) {
  return step.feasible || policy == InfeasiblePolicy::visit;
}

// The task taken: `state` becomes the state after it. A served task leaves the UAV at the fire
// when the quench ends; an infeasible one leaves it where it was (skip) or at the fire on
// arrival (visit).
inline TaskStep advance(const Scenario& s, int uav, RouteState& state, int fire,
                        InfeasiblePolicy policy) {
  const TaskStep step = next_task(s, uav, state, fire);
  if (flies_to(step, policy)) state = {Place::at_fire(fire), step.start + step.quench};
  return step;
}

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

// The full schedule, its flight legs and the metrics.
Evaluation evaluate(const Scenario& s, const Routes& routes, const EvaluationOptions& options = {});

// Why `routes` is not a valid plan for `s` (wrong number of routes, unknown fire, a fire twice
// in one route), as "routes[i][k] ..." text; nullopt when valid. A fire in several routes is a
// crew (docs/model.md#crews): valid, unless its members wait on each other (crew_deadlock()).
std::optional<std::string> validate_routes(const Scenario& s, const Routes& routes);

}  // namespace garst
