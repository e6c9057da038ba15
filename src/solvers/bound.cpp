// Lower bounds on any plan's objective. Method, proof and measured gaps: docs/bound.md.
//
// The relaxation in one paragraph. In any plan, the fire a UAV serves k-th starts no earlier
// than L_i,j(k), a lower bound built from the UAV's start and the least possible durations of
// k − 1 other tasks, and the quench time is non-decreasing in the start (the monotonicity rule,
// model/fire_model.hpp), so that fire costs at least c_i,j(k) = Q_i,j(L_i,j(k)); and it is only
// possible at all if the task is feasible at L_i,j(k). Every plan thus maps its served fires one
// to one onto "slots" (i, k) at a total cost ≥ Σ c. The least such assignment of exactly q
// fires, a min-cost flow, bounds every plan serving q fires; the largest assignable q bounds the
// number served. When there are too many slots, the slots of one position k are merged across
// UAVs (cost min over i, capacity the number of UAVs): a further relaxation, still valid.
#include "garst/solvers/bound.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

#include "garst/solvers/budget.hpp"
#include "garst/util/stopwatch.hpp"

namespace garst {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Sums here run in another order than the evaluator's: the bound is lowered by this relative
// margin so that rounding can never lift it above a plan it certifies.
constexpr double kRoundingMargin = 1e-12;
constexpr std::size_t kMaxPerUavSlots = 160;  // more slots than this: merge them per position
// Thrown when the slot costs would take more tasks than plan_lower_bound allows.
struct SlotWorkExceeded {};

// The least flight time into each fire from another fire, for a UAV of speed 1 (scaled later).
std::vector<double> nearest_inbound_distance(const Scenario& s) {
  const int n = s.num_fires();
  std::vector<double> nearest(n, kInf);
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      const double d = s.distance(a, b);
      nearest[a] = std::min(nearest[a], d);
      nearest[b] = std::min(nearest[b], d);
    }
  return nearest;
}

// cost[k][j] = c_i,j(k+1) for one UAV (inf where infeasible), k = 0 .. slots − 1.
using SlotCosts = std::vector<std::vector<double>>;

SlotCosts uav_slot_costs(const Scenario& s, int uav, const std::vector<double>& nearest,
                         std::int64_t& tasks_left) {
  const int n = s.num_fires();
  const double inv_speed = 1.0 / s.speed(uav);
  const RouteState begin = route_start(s, uav);
  std::vector<TaskStep> first(n);
  std::vector<double> in(n), w;  // in: least flight into the fire from another fire
  std::vector<int> feasible;
  SlotCosts cost(1, std::vector<double>(n, kInf));
  for (int j = 0; j < n; ++j) {
    first[j] = next_task(s, uav, begin, j);
    in[j] = nearest[j] * inv_speed;
    if (!first[j].feasible) continue;
    feasible.push_back(j);
    cost[0][j] = first[j].quench;
  }
  // Least duration of one task (flight in + quench at the earliest possible start), sorted:
  // k − 1 tasks before a fire take at least the k − 1 shortest of them, the fire itself excluded.
  std::vector<double> duration(n, kInf);
  for (const int j : feasible)
    duration[j] = std::min(s.flight_time_from_start(uav, j), in[j]) + first[j].quench;
  for (const int j : feasible) w.push_back(duration[j]);
  std::sort(w.begin(), w.end());
  std::vector<double> prefix(w.size() + 1, 0.0);
  for (std::size_t r = 0; r < w.size(); ++r) prefix[r + 1] = prefix[r] + w[r];

  // The other lower bound on the end of the r-th task, which lets fires grow meanwhile:
  // grown = min over fires of the end of a task started after the previous task's bound (any
  // fire, repeats allowed, so valid whatever the route). That bound is the larger of the two.
  double grown = kInf;
  for (const int j : feasible) grown = std::min(grown, first[j].start + first[j].quench);

  // Later positions only arrive later (busy and grown never decrease with k), and a task
  // infeasible at one arrival is infeasible at any later one: a fire neither of whose two tasks
  // is feasible at position k is dropped from the positions after it.
  std::vector<int> alive = feasible;
  const std::size_t positions = feasible.size();
  for (std::size_t k = 1; k < positions && !alive.empty(); ++k) {  // slot k + 1: k tasks before it
    tasks_left -= 2 * static_cast<std::int64_t>(alive.size());
    if (tasks_left < 0) throw SlotWorkExceeded{};
    std::vector<double> row(n, kInf);
    bool any = false;
    double next_grown = kInf;
    std::size_t kept = 0;
    for (const int j : alive) {
      // rank of j among the durations decides whether the k shortest include it
      const double dj = duration[j];
      const auto rank = std::lower_bound(w.begin(), w.end(), dj) - w.begin();
      const double others = static_cast<std::size_t>(rank) < k ? prefix[k + 1] - dj : prefix[k];
      const double busy = std::max(begin.free + others, grown);
      const double arrive = std::max(first[j].start, busy + in[j]);
      const TaskStep t = task_on_arrival(s, uav, j, arrive);
      if (t.feasible) {
        row[j] = t.quench;
        any = true;
      }
      const double previous_end = std::max(grown, begin.free + prefix[k]);  // k-th task's end
      const TaskStep g = task_on_arrival(s, uav, j, std::max(first[j].start, previous_end + in[j]));
      if (g.feasible) next_grown = std::min(next_grown, g.start + g.quench);
      if (t.feasible || g.feasible) alive[kept++] = j;
    }
    alive.resize(kept);
    if (!any) break;
    cost.push_back(std::move(row));
    grown = next_grown;
  }
  return cost;
}

// Slots with a capacity and a cost per fire (inf: the fire cannot take it).
struct SlotGroups {
  std::vector<int> capacity;
  std::vector<std::vector<double>> cost;  // cost[g][j]
};

SlotGroups slot_groups(const Scenario& s, std::string& method, std::int64_t max_slot_tasks) {
  const std::vector<double> nearest = nearest_inbound_distance(s);
  std::vector<SlotCosts> per_uav;
  std::size_t slots = 0, levels = 0;
  std::int64_t tasks_left = max_slot_tasks;
  for (int i = 0; i < s.num_uavs(); ++i) {
    per_uav.push_back(uav_slot_costs(s, i, nearest, tasks_left));
    slots += per_uav.back().size();
    levels = std::max(levels, per_uav.back().size());
  }
  SlotGroups g;
  if (slots <= kMaxPerUavSlots) {
    method = "slots-per-uav";
    for (SlotCosts& uav : per_uav)
      for (auto& row : uav) {
        g.capacity.push_back(1);
        g.cost.push_back(std::move(row));
      }
    return g;
  }
  method = "slots-per-level";
  g.capacity.assign(levels, 0);
  g.cost.assign(levels, std::vector<double>(s.num_fires(), kInf));
  for (const SlotCosts& uav : per_uav)
    for (std::size_t k = 0; k < uav.size(); ++k) {
      ++g.capacity[k];
      for (int j = 0; j < s.num_fires(); ++j) g.cost[k][j] = std::min(g.cost[k][j], uav[k][j]);
    }
  return g;
}

// Strictly shorter by more than rounding, so that Bellman–Ford stops on ties.
bool improves(double d, double old) {
  return old == kInf ? d < kInf : d < old - 1e-12 * std::abs(old);
}

// Successive shortest paths on the bipartite graph fires → slot groups → sink, with the paths
// compressed onto the groups: entering group b from an unassigned fire costs min c[b][j];
// passing from group a to b moves the cheapest fire of a over (c[b][j] − c[a][j]). Without
// negative cycles (SSP keeps the flow of each size least-cost), Bellman–Ford finds the path.
// Returns the least cost of assigning exactly q fires, q = 0, 1, ... as far as possible.
std::vector<double> least_assignment_costs(const SlotGroups& g, int n) {
  const std::size_t groups = g.capacity.size();
  std::vector<int> assigned(n, -1), load(groups, 0);
  std::vector<double> totals{0.0};
  std::vector<double> dist(groups), move(groups * groups);
  std::vector<int> entry(groups), mover(groups * groups), pred(groups);
  for (;;) {
    std::fill(dist.begin(), dist.end(), kInf);
    std::fill(move.begin(), move.end(), kInf);
    for (int j = 0; j < n; ++j) {
      const int a = assigned[j];
      for (std::size_t b = 0; b < groups; ++b) {
        const double c = g.cost[b][j];
        if (c == kInf) continue;
        if (a < 0) {
          if (c < dist[b]) dist[b] = c, entry[b] = j;
        } else if (static_cast<std::size_t>(a) != b) {
          const double d = c - g.cost[a][j];
          const std::size_t e = static_cast<std::size_t>(a) * groups + b;
          if (d < move[e]) move[e] = d, mover[e] = j;
        }
      }
    }
    std::fill(pred.begin(), pred.end(), -1);
    for (std::size_t round = 0; round < groups; ++round) {
      bool changed = false;
      for (std::size_t a = 0; a < groups; ++a) {
        if (dist[a] == kInf) continue;
        for (std::size_t b = 0; b < groups; ++b) {
          const double d = dist[a] + move[a * groups + b];
          if (improves(d, dist[b])) {
            dist[b] = d;
            pred[b] = static_cast<int>(a);
            changed = true;
          }
        }
      }
      if (!changed) break;
    }
    std::size_t end = groups;
    for (std::size_t b = 0; b < groups; ++b)
      if (load[b] < g.capacity[b] && dist[b] < kInf && (end == groups || dist[b] < dist[end]))
        end = b;
    if (end == groups) break;
    ++load[end];
    std::size_t b = end;
    std::vector<bool> seen(groups, false);
    while (pred[b] >= 0 && !seen[b]) {
      seen[b] = true;
      const auto a = static_cast<std::size_t>(pred[b]);
      assigned[mover[a * groups + b]] = static_cast<int>(b);
      b = a;
    }
    assigned[entry[b]] = static_cast<int>(b);
    double total = 0;
    for (int j = 0; j < n; ++j)
      if (assigned[j] >= 0) total += g.cost[assigned[j]][j];
    totals.push_back(total);
  }
  return totals;
}

PlanBound trivial_bound(const Scenario& s) {
  std::vector<double> least;
  for (int j = 0; j < s.num_fires(); ++j) {
    double best = kInf;
    for (int i = 0; i < s.num_uavs(); ++i) {
      const TaskStep t = next_task(s, i, route_start(s, i), j);
      if (t.feasible) best = std::min(best, t.quench);
    }
    if (best < kInf) least.push_back(best);
  }
  std::sort(least.begin(), least.end());
  PlanBound b;
  b.method = "trivial";
  b.unserved_at_least = s.num_fires() - static_cast<int>(least.size());
  b.quench_at_least.assign(1, 0.0);
  for (const double q : least) b.quench_at_least.push_back(b.quench_at_least.back() + q);
  return b;
}

}  // namespace

double PlanBound::quench_for(int served) const {
  if (served < 0 || static_cast<std::size_t>(served) >= quench_at_least.size()) return kInf;
  return quench_at_least[served];
}

PlanBound plan_lower_bound(const Scenario& scenario, BoundMethod method,
                           std::int64_t max_slot_tasks) {
  PlanBound b;
  if (method == BoundMethod::trivial) {
    b = trivial_bound(scenario);
  } else {
    try {
      const SlotGroups groups = slot_groups(scenario, b.method, max_slot_tasks);
      b.quench_at_least = least_assignment_costs(groups, scenario.num_fires());
      b.unserved_at_least = scenario.num_fires() + 1 - static_cast<int>(b.quench_at_least.size());
    } catch (const SlotWorkExceeded&) {
      b = trivial_bound(scenario);
      b.method = "trivial (past the slot bound's work limit)";
    }
  }
  for (double& q : b.quench_at_least) q *= 1 - kRoundingMargin;
  return b;
}

PlanCertificate certify(const Scenario& scenario, const PlanBound& bound, const Objective& plan,
                        bool crews) {
  const int served = scenario.num_fires() - plan.infeasible;
  PlanCertificate c;
  // A crew quenches faster than any one UAV, and with priorities the optimum may serve fewer
  // fires than the plan: only the bounds 0 and 0 hold then.
  // Tanks and refills change what a visit costs in ways the bound does not see yet.
  if (crews || !scenario.unit_priorities() || scenario.has_supplies()) {
    c.method = crews ? "none (the bound covers single-UAV plans; this plan has crews)"
               : scenario.has_supplies()
                   ? "none (the bound covers plans without tanks, batteries or stops; this "
                     "scenario has them)"
                   : "none (the bound counts fires; this scenario gives them priorities)";
    c.gap = plan.total_quench > 0 ? 1.0 : 0.0;
    return c;
  }
  c.method = bound.method;
  c.unserved_at_least = bound.unserved_at_least;
  c.quench_time_s_at_least = bound.quench_for(served);
  if (c.quench_time_s_at_least == kInf) {
    // Only a rounding tie at a deadline can make the relaxation's count reject a served plan;
    // the trivial bound's count is then the safe one.
    const PlanBound trivial = plan_lower_bound(scenario, BoundMethod::trivial);
    c.method = trivial.method;
    c.unserved_at_least = trivial.unserved_at_least;
    c.quench_time_s_at_least = trivial.quench_for(served);
  }
  c.gap = plan.total_quench > 0 ? (plan.total_quench - c.quench_time_s_at_least) / plan.total_quench
                                : 0.0;
  return c;
}

double solver_time_limit_s(double time_limit_s, double setup_s) {
  return std::max(0.0, (1 - kRouteBoundShare) * time_limit_s - setup_s);
}

double route_bound_time_s(const Scenario& scenario, double time_limit_s, double elapsed_s,
                          double solve_s) {
  const double earned =
      std::max(kRouteBoundFloorSeconds, kRouteBoundShare / (1 - kRouteBoundShare) * solve_s);
  if (std::isfinite(time_limit_s)) return std::clamp(time_limit_s - elapsed_s, 0.0, earned);
  return std::min(kRouteBoundShare * default_time_limit_s(scenario), earned);
}

PlanCertificate certify_plan(const Scenario& scenario, const PlanBound& bound, const Routes& routes,
                             const Objective& plan, bool crews, const RouteBoundLimits& limits) {
  PlanCertificate c = certify(scenario, bound, plan, crews);
  if (crews || scenario.has_supplies() || !route_bound_available()) return c;
  if (!(limits.time_limit_s >= kRouteBoundMinSeconds)) {
    if (scenario.unit_priorities()) c.method += " (no time left for the route bound)";
    return c;
  }
  // A plan that leaves fires unserved: first the count stage, with a third of the time, for
  // unserved_at_least (a count of fires holds whatever they weigh); then the cost stage.
  RouteBoundLimits cost_limits = limits;
  if (plan.infeasible > 0) {
    const Stopwatch clock;
    RouteBoundLimits count_limits = limits;
    count_limits.time_limit_s = limits.time_limit_s / 3;
    const int n = scenario.num_fires();
    const RouteBound k = route_count_bound(scenario, routes, n - plan.infeasible, count_limits);
    if (k.available && k.served_at_most >= 0)
      c.unserved_at_least = std::max(c.unserved_at_least, n - k.served_at_most);
    cost_limits.time_limit_s = std::max(0.0, limits.time_limit_s - clock.elapsed_s());
  }
  const RouteBound r = route_lower_bound(
      scenario, routes, scenario.total_weight() - plan.unserved_weight, cost_limits);
  if (!r.available) {  // no exactly priced round in its time: the slot bound, saying why
    if (scenario.unit_priorities())
      c.method += " (the route bound ran out of time)";
    else
      c.unserved_at_least = 0;  // "none": the bounds 0 and 0
    return c;
  }
  const bool priorities = !scenario.unit_priorities();
  if (!priorities && r.quench_at_least <= c.quench_time_s_at_least) return c;
  // With priorities the quench bound is over the plans that leave at most this plan's unserved
  // priority (docs/bound.md#the-route-bound).
  if (priorities) c.unserved_at_least = std::max(c.unserved_at_least, bound.unserved_at_least);
  c.quench_time_s_at_least = r.quench_at_least;
  c.method = r.stopped_by.empty() || r.converged
                 ? "routes"
                 : "routes (stopped by its " + r.stopped_by + " limit)";
  c.gap = plan.total_quench > 0 ? (plan.total_quench - c.quench_time_s_at_least) / plan.total_quench
                                : 0.0;
  return c;
}

}  // namespace garst
