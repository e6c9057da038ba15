// Solver "exact". Method and reach: docs/exact.md. Notation: n fires, m UAVs, a "set" is a bit
// mask of fires (n ≤ 26 < 32), f_i(S) the least quench time of UAV i serving exactly S.
//
// Why an optimal plan needs only feasible fires in its routes (skip policy): a fire a UAV
// reaches too late costs nothing and changes nothing else, so removing it from the route leaves
// the objective unchanged; an unassigned fire counts infeasible just the same. So the optimum is
// a choice of disjoint served sets S_1..S_m, each served by its UAV in some order that starts
// every task strictly before its deadline, minimising (Σ of the weights of the fires in no S_i,
// Σ f_i(S_i)) lexicographically, i.e. maximising the weight served (n − Σ|S_i| with every
// priority 1), then minimising the quench time.
// (Under the visit policy the value is the same: dropping a late fire from a route only makes the
// rest earlier, by the triangle inequality; and our routes contain no late fire.)
//
// Why Pareto dominance is safe (step 1). Fix UAV i, a set S and a last fire j, and two partial
// routes over S ending at j with (cost c, completion t) and (c', t'), c' ≤ c, t' ≤ t. Take any
// continuation x_1..x_r that is feasible after the first one. By induction on k, the second one
// starts x_k no later: the start of x_1 is t + flight(j, x_1) ≥ t' + flight(j, x_1); and if
// start_k ≥ start'_k then, by the monotonicity rule of every fire model (a later start never
// ends a task earlier: model/fire_model.hpp), Q(start_k) ≥ Q(start'_k) and the completions
// satisfy start_k + Q(start_k) ≥ start'_k + Q(start'_k), hence start_{k+1} ≥ start'_{k+1}. Earlier
// starts keep every deadline (feasible iff start < T_d) and give no larger quench times, so the
// second route's continuation is feasible with total cost ≤ c' + Σ Q(start'_k) ≤ c + Σ Q(start_k).
// Hence keeping only the Pareto labels per (S, j) loses no optimum.
#include "garst/solvers/exact.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "exact_crews.hpp"
#include "exact_packing.hpp"
#include "exact_supplies.hpp"
#include "garst/schedule/supplies.hpp"
#include "garst/solvers/budget.hpp"
#include "garst/solvers/greedy.hpp"
#include "garst/solvers/warm_start.hpp"
#include "garst/util/error.hpp"
#include "garst/util/stopwatch.hpp"
#include "set_dp.hpp"
#include "supplied.hpp"

namespace garst {
namespace {

using set_dp::Budget;
using set_dp::kInf;
using set_dp::Mask;
using set_dp::OutOfReach;
using set_dp::Plan;
using set_dp::route_of;
using set_dp::UavSets;

// Step 1 (set_dp.hpp) over every fire of the scenario: bit j of a set is fire j.
std::vector<int> all_fires(const Scenario& s) {
  std::vector<int> fires(s.num_fires());
  std::iota(fires.begin(), fires.end(), 0);
  return fires;
}

UavSets single_uav_sets(const Scenario& s, int uav, Budget& budget, std::int64_t& labels_total) {
  return set_dp::single_uav_sets(s, uav, all_fires(s), budget, labels_total);
}

// The fires' weights in whole units (docs/exact.md#priorities): each fire's integer weight
// (model/scenario.hpp) divided by the greatest common divisor of them all, so that every sum of
// them is an exact integer and two plans serving different weights differ by at least 1. With
// every priority 1 each fire weighs 1 unit: the count, and every number of the program and the
// tables is what it was before priorities.
struct Units {
  std::vector<std::int64_t> fire;
  std::int64_t size = 1;  // one unit, in the scenario's weight (kPriorityUnit for priority 1)
  std::int64_t of(std::int64_t weight) const { return weight / size; }
};

Units weight_units(const Scenario& s) {
  Units u;
  u.size = 0;
  for (int j = 0; j < s.num_fires(); ++j) u.size = std::gcd(u.size, s.weight(j));
  if (u.size == 0) u.size = 1;
  for (int j = 0; j < s.num_fires(); ++j) u.fire.push_back(s.weight(j) / u.size);
  return u;
}

// The greedy plan as a packing: each UAV's served fires (those its route reaches in time; the
// late ones cost nothing under the skip policy) with f_i of that set, which is ≤ greedy's cost.
exact_detail::PackingPlan greedy_packing(const Scenario& s, const Routes& greedy,
                                         const std::vector<UavSets>& all, const Units& units) {
  exact_detail::PackingPlan p;
  for (int i = 0; i < s.num_uavs(); ++i) {
    RouteState state = route_start(s, i);
    Mask served = 0;
    for (const int fire : greedy[i])
      if (advance(s, i, state, fire, InfeasiblePolicy::skip).feasible) served |= Mask{1} << fire;
    p.sets.push_back(served);
    if (served == 0) continue;
    const auto it = std::lower_bound(all[i].masks.begin(), all[i].masks.end(), served);
    p.served += std::popcount(served);
    for (Mask rest = served; rest != 0; rest &= rest - 1)
      p.weight += units.fire[std::countr_zero(rest)];
    p.cost += all[i].cost[it - all[i].masks.begin()];
  }
  return p;
}

bool use_program(const ExactLimits& limits) {
  switch (limits.combination) {
    case 1: return false;
    case 2:
      if (!exact_detail::packing_available())
        throw InputError("exact: combination=2 needs a build with COIN-OR CBC (docs/exact.md)");
      return true;
    default: return exact_detail::packing_available();
  }
}

// Step 3 as an integer program over the per-UAV sets (docs/exact.md): always returns a plan,
// the incumbent's sets when nothing beats it.
Plan combine_by_program(const Scenario& s, const std::vector<UavSets>& all, const Routes& greedy,
                        const Units& units, nlohmann::json& extra) {
  std::vector<exact_detail::PackingColumns> columns;
  for (const UavSets& u : all) columns.push_back({&u.masks, &u.cost});
  exact_detail::PackingStats stats;
  const exact_detail::PackingPlan p = exact_detail::solve_packing(
      columns, units.fire, greedy_packing(s, greedy, all, units), stats);
  extra["lp_rounds"] = stats.lp_rounds;
  extra["mip_runs"] = stats.mip_runs;
  extra["mip_columns"] = stats.mip_columns;
  return Plan{p.served, p.weight, p.cost, p.sets};
}

// Step 3 by the dense tables: counts with every priority 1 (the 1-byte tables of before),
// weights in units otherwise.
Plan combine_by_tables(const Scenario& s, const std::vector<UavSets>& all, Objective incumbent,
                       const Units& units, Budget& budget) {
  if (s.unit_priorities()) return set_dp::combine_by_tables(all, s.num_fires(), incumbent, budget);
  incumbent.unserved_weight = units.of(incumbent.unserved_weight);
  return set_dp::combine_by_tables(all, s.num_fires(), incumbent, budget, units.fire);
}

SolveResult solve_exact(const Scenario& s, const ExactLimits& limits, Budget& budget) {
  const int n = s.num_fires(), m = s.num_uavs();
  if (n > limits.max_fires)
    throw OutOfReach{std::to_string(n) + " fires (at most " + std::to_string(limits.max_fires) +
                     ")"};
  SolveResult result;
  result.routes.assign(m, {});
  std::int64_t labels = 0, feasible_sets = 0;
  double cost = 0;
  int served = 0;
  std::int64_t unserved_weight = s.total_weight();
  nlohmann::json program_stats = nlohmann::json::object();
  if (m > 0) {
    std::vector<UavSets> all;
    for (int i = 0; i < m; ++i) {
      all.push_back(single_uav_sets(s, i, budget, labels));
      feasible_sets += static_cast<std::int64_t>(all.back().masks.size());
    }
    budget.check_clock();  // the integer program charges no steps: the clock is checked here
    // The greedy plan as the incumbent: the search only looks for strictly better plans, so
    // the count bound of step 3 prunes from the first option on (docs/exact.md).
    const Routes greedy = greedy_routes(s);
    const Objective incumbent = evaluate_objective(s, greedy);
    const Units units = weight_units(s);
    const Plan plan = use_program(limits) ? combine_by_program(s, all, greedy, units, program_stats)
                                          : combine_by_tables(s, all, incumbent, units, budget);
    if (plan.served < 0) {
      result.routes = greedy;
      served = n - incumbent.infeasible;
      unserved_weight = incumbent.unserved_weight;
      cost = incumbent.total_quench;
    } else {
      for (int i = 0; i < m; ++i) result.routes[i] = route_of(all[i], plan.sets[i]);
      served = plan.served;
      unserved_weight -= plan.weight * units.size;
      cost = plan.cost;
    }
  }
  result.report.proven_optimal = true;
  result.report.extra = {{"labels", labels},
                         {"feasible_sets", feasible_sets},
                         {"work", budget.work()},
                         {"infeasible", n - served},
                         {"total_quench_s", cost}};
  if (!s.unit_priorities())
    result.report.extra["unserved_priority"] = weight_as_priority(unserved_weight);
  result.report.extra.update(program_stats);
  return result;
}

}  // namespace

std::vector<UavSetCost> exact_uav_sets(const Scenario& scenario, int uav,
                                       const ExactLimits& limits) {
  Budget budget(limits, Stopwatch{});
  std::int64_t labels = 0;
  try {
    const UavSets sets = single_uav_sets(scenario, uav, budget, labels);
    std::vector<UavSetCost> out;
    for (std::size_t k = 0; k < sets.masks.size(); ++k)
      out.push_back({sets.masks[k], sets.cost[k]});
    return out;
  } catch (const OutOfReach& e) {
    throw RefusedError("exact: instance out of reach (" + e.reason + ")");
  }
}

const OptionTable<ExactLimits>& ExactSolver::option_table() {
  using P = ExactLimits;
  static const auto table =
      OptionTable<P>()
          .add("max_fires", &P::max_fires, 0, 26,
               "refuse larger instances (dense tables have 2^n entries)")
          .add("max_labels", &P::max_labels, 0, 1e12,
               "Pareto labels kept over all UAVs (~32 B each)")
          .add("max_candidates", &P::max_candidates, 0, 1e12, "labels generated for one DP layer")
          .add("max_work", &P::max_work, 0, 1e15, "elementary steps (table updates, subset probes)")
          .add("combination", &P::combination, 0, 2,
               "steps 2-3: 0 integer program if built with CBC, else tables; 1 tables; 2 program")
          .add("crews", &P::crews, 0, 1,
               "prove the optimum over plans with crews (several UAVs on a fire), small instances")
          .add("max_crew_plans", &P::max_crew_plans, 0, 1e15,
               "crews: refuse instances with more plans, (sum_k n!/(n-k)!)^m")
          .add("max_visits", &P::max_visits, 1, 8,
               "tanks and stops: the most visits to one fire a plan may make (the family proved)")
          .add("max_supplied_routes", &P::max_supplied_routes, 0, 1e15,
               "tanks and stops: refuse instances whose routes with one visit per fire outnumber "
               "this, and stop the walk past it");
  return table;
}

// Past this many fires a proof by the dense tables may take minutes and gigabytes
// (docs/exact.md#reach-refusals-time-limit; n = 20 takes seconds, n = 25 more than 5 minutes):
// without a time limit the user is told so at once, with the two ways out, rather than left
// waiting. The integer program proves n = 25 in seconds and says nothing.
constexpr int kQuickProofFires = 20;

// options.evaluation_limit does not apply: the DP scores no plans (docs/exact.md). A warm start
// is only the floor of the result (an optimum is never beaten; a best-effort answer may be).
SolveResult ExactSolver::solve(const Scenario& scenario, Rng& rng,
                               const SolveOptions& options) const {
  checked_initial_routes(scenario, options);
  if (scenario.has_supplies()) {
    if (limits_.crews)
      throw RefusedError("crews are not modelled with tanks, batteries or stops yet");
    return solve_with_supplies(scenario, options);
  }
  if (limits_.crews) return solve_with_crews(scenario, rng, options);
  if (scenario.num_fires() > kQuickProofFires && !(options.time_limit_s < kInf) &&
      scenario.num_fires() <= limits_.max_fires && options.progress && !use_program(limits_))
    options.progress("exact: " + std::to_string(scenario.num_fires()) +
                     " fires: a proof may take many minutes and gigabytes (docs/exact.md); pass "
                     "--time-limit S for the best plan found within S seconds, or press Ctrl-C "
                     "for the greedy plan");
  // The DP reads the stop object's clock itself (set_dp::Budget, with its work limits) and
  // throws when it expires; the evaluation limit does not apply.
  SolveBudget stop(options);
  Budget budget(limits_, stop.clock());
  try {
    SolveResult result = solve_exact(scenario, limits_, budget);
    keep_initial_if_better(scenario, options, result);
    return result;
  } catch (const OutOfReach& e) {
    const std::string why = "exact: instance out of reach (" + e.reason + ")";
    if (!(options.time_limit_s < kInf) && !e.by_clock)  // by_clock without a limit: an interrupt
      throw RefusedError(why +
                         "; use a smaller instance, or set a time limit for a best-effort answer");
    // Best effort: the optimum was not proved, return the greedy plan (or the warm start).
    SolveResult result;
    result.routes = greedy_routes(scenario);
    keep_initial_if_better(scenario, options, result);
    const Objective o = evaluate_objective(scenario, result.routes);
    result.report.proven_optimal = false;
    if (e.by_clock) stop.mark_out_of_time();
    stop.record(result.report);
    result.report.extra = {
        {"reason", e.reason}, {"infeasible", o.infeasible}, {"total_quench_s", o.total_quench}};
    if (options.progress) options.progress(why + "; returning the greedy plan");
    return result;
  }
}

// With crews (docs/exact.md#crews): the single-UAV optimum above, then the branch and bound of
// exact_crews.cpp from the better of it and greedy's crew plan. Proven when the search ends.
SolveResult ExactSolver::solve_with_crews(const Scenario& scenario, Rng& rng,
                                          const SolveOptions& options) const {
  const int n = scenario.num_fires(), m = scenario.num_uavs();
  const std::int64_t plans = exact_detail::crew_plan_count(n, m);
  const bool limited = options.time_limit_s < kInf;
  if (plans > limits_.max_crew_plans && !limited)
    throw RefusedError(
        "exact: with crews, instance out of reach (" + std::to_string(n) + " fires and " +
        std::to_string(m) + " UAVs: " +
        (plans == std::numeric_limits<std::int64_t>::max() ? std::string("more than 9e18")
                                                           : std::to_string(plans)) +
        " plans, more than max_crew_plans = " + std::to_string(limits_.max_crew_plans) +
        ", which takes n <= 6 with 2 UAVs, n <= 4 with 3); set a time limit for the best plan "
        "found, or use memetic --option crews=true");
  SolveBudget stop(options);  // one clock for both stages
  ExactLimits single_limits = limits_;
  single_limits.crews = false;
  SolveResult single = ExactSolver(single_limits).solve(scenario, rng, options);
  const InfeasiblePolicy policy = options.evaluation.policy;
  Routes incumbent = single.routes;
  const Routes greedy = greedy_crew_routes(scenario, policy);
  if (evaluate_objective(scenario, greedy, policy) <
      evaluate_objective(scenario, incumbent, policy))
    incumbent = greedy;
  SolveResult result;
  exact_detail::CrewSearch search;
  if (m < 2) {  // one UAV: no crews, the single-UAV plan is the answer
    search.routes = incumbent;
    search.complete = single.report.proven_optimal.value_or(false);
    if (single.report.stopped_by_time_limit || single.report.interrupted) stop.mark_out_of_time();
  } else {
    search = exact_detail::crew_optimum(scenario, incumbent, policy, stop);
  }
  result.routes = std::move(search.routes);
  const Objective o = evaluate_objective(scenario, result.routes, policy);
  result.report.proven_optimal = search.complete;
  result.report.evaluations = stop.evaluations();
  result.report.extra = {{"crews", true},
                         {"plans", search.plans},
                         {"set_nodes", search.set_nodes},
                         {"pruned", search.pruned},
                         {"single_uav_proven", single.report.proven_optimal.value_or(false)},
                         {"infeasible", o.infeasible},
                         {"total_quench_s", o.total_quench}};
  if (!scenario.unit_priorities())
    result.report.extra["unserved_priority"] = weight_as_priority(o.unserved_weight);
  if (!search.complete) {
    const std::string reason = m < 2 ? single.report.extra.value("reason", std::string("stopped"))
                               : stop.clock().interrupted() ? "interrupted"
                               : stop.out_of_evaluations(0) ? "evaluation limit reached"
                                                            : "time limit reached";
    result.report.extra["reason"] = reason;
    stop.record(result.report);
    if (options.progress)
      options.progress("exact: with crews, " + reason +
                       " before the proof; returning the best plan");
  }
  return result;
}

// With tanks, batteries and stops (docs/exact.md#tanks-batteries-and-stops): the optimum over
// the family of exact_supplies.hpp, from greedy's rule (or the warm start, when better).
SolveResult ExactSolver::solve_with_supplies(const Scenario& scenario,
                                             const SolveOptions& options) const {
  // The tables hold 2^n sets; past this even a time limit leaves nothing to find.
  constexpr int kMaxSuppliedFires = 16;
  if (scenario.num_fires() > kMaxSuppliedFires)
    throw RefusedError("exact: with tanks, batteries or stops, at most " +
                       std::to_string(kMaxSuppliedFires) + " fires (got " +
                       std::to_string(scenario.num_fires()) + "); use memetic");
  const std::int64_t routes = exact_detail::supplied_route_estimate(scenario);
  if (routes > limits_.max_supplied_routes && !(options.time_limit_s < kInf))
    throw RefusedError(
        "exact: with tanks, batteries or stops, instance out of reach (" +
        std::to_string(scenario.num_fires()) + " fires, " + std::to_string(scenario.num_uavs()) +
        " UAVs and " + std::to_string(scenario.num_points()) + " refill points: " +
        (routes == std::numeric_limits<std::int64_t>::max() ? std::string("more than 9e18")
                                                            : std::to_string(routes)) +
        " routes with one visit per fire, more than max_supplied_routes = " +
        std::to_string(limits_.max_supplied_routes) +
        "); set a time limit for the best plan found, or use memetic");
  const InfeasiblePolicy policy = options.evaluation.policy;
  Routes incumbent = greedy_supplied_routes(scenario);
  if (const Routes* initial = checked_initial_routes(scenario, options))
    if (evaluate_objective(scenario, *initial, policy) <
        evaluate_objective(scenario, incumbent, policy))
      incumbent = *initial;
  SolveBudget stop(options);
  const exact_detail::SuppliedFamily family{limits_.max_visits, limits_.max_supplied_routes};
  exact_detail::SuppliedSearch search =
      exact_detail::supplied_optimum(scenario, incumbent, policy, family, stop);
  SolveResult result;
  result.routes = std::move(search.routes);
  drop_wasted_items(scenario, result.routes, policy);  // ties the walk kept (supplied.hpp)
  const Objective o = evaluate_objective(scenario, result.routes, policy);
  result.report.proven_optimal = search.complete;
  result.report.evaluations = stop.evaluations();
  result.report.extra = {
      {"supplies", true},
      {"proven_over",
       "plans that visit each fire " +
           (family.max_visits == 1 ? std::string("once at most")
                                   : "at most " + std::to_string(family.max_visits) + " times") +
           ", with at most one stop before a visit, none after the last, and none "
           "that refills nothing"},
      {"routes_walked", search.walked},
      {"pruned", search.pruned},
      {"infeasible", o.infeasible},
      {"total_quench_s", o.total_quench},
      {"battery_excess_s", o.battery_excess}};
  if (!scenario.unit_priorities())
    result.report.extra["unserved_priority"] = weight_as_priority(o.unserved_weight);
  if (!search.complete) {
    result.report.extra["reason"] = search.stopped_by;
    stop.record(result.report);
    if (options.progress)
      options.progress("exact: with tanks and stops, " + search.stopped_by +
                       " before the proof; returning the best plan");
  }
  return result;
}

}  // namespace garst
