// Solver "exact". Method and reach: docs/exact.md. Notation: n fires, m UAVs, a "set" is a bit
// mask of fires (n ≤ 26 < 32), f_i(S) the least quench time of UAV i serving exactly S.
//
// Why an optimal plan needs only feasible fires in its routes (skip policy): a fire a UAV
// reaches too late costs nothing and changes nothing else, so removing it from the route leaves
// the objective unchanged; an unassigned fire counts infeasible just the same. So the optimum is
// a choice of disjoint served sets S_1..S_m, each served by its UAV in some order that starts
// every task strictly before its deadline, minimising (n − Σ|S_i|, Σ f_i(S_i)) lexicographically.
// (Under the visit policy the value is the same: dropping a late fire from a route only makes the
// rest earlier, by the triangle inequality; and our routes contain no late fire.)
//
// Why Pareto dominance is safe (step 1). Fix UAV i, a set S and a last fire j, and two partial
// routes over S ending at j with (cost c, completion t) and (c', t'), c' ≤ c, t' ≤ t. Take any
// continuation x_1..x_r that is feasible after the first one. By induction on k, the second one
// starts x_k no later: the start of x_1 is t + flight(j, x_1) ≥ t' + flight(j, x_1); and if
// start_k ≥ start'_k then, as the quench time Q(τ) = scale·F(load0 + rate·τ) is non-decreasing
// in the start τ (F is increasing on [0, 1), rate ≥ 0), the completions satisfy
// start_k + Q(start_k) ≥ start'_k + Q(start'_k), hence start_{k+1} ≥ start'_{k+1}. Earlier starts
// keep every deadline (feasible iff start < T_d) and give no larger quench times, so the second
// route's continuation is feasible with total cost ≤ c' + Σ Q(start'_k) ≤ c + Σ Q(start_k).
// Hence keeping only the Pareto labels per (S, j) loses no optimum.
#include "garst/solvers/exact.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "exact_packing.hpp"
#include "garst/solvers/greedy.hpp"
#include "garst/solvers/warm_start.hpp"
#include "garst/util/error.hpp"
#include "garst/util/stopwatch.hpp"

namespace garst {
namespace {

using Mask = std::uint32_t;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Thrown inside the solver when a limit is reached; solve() turns it into InputError or, with a
// finite time limit, into a best-so-far answer.
struct OutOfReach {
  std::string reason;
  bool by_clock = false;  // the time limit, not a size limit, stopped the DP
};

class Budget {
 public:
  Budget(const ExactLimits& limits, Stopwatch clock) : limits_(limits), clock_(clock) {}
  const Stopwatch& clock() const { return clock_; }

  const ExactLimits& limits() const { return limits_; }
  std::int64_t work() const { return work_; }

  // Throws if the clock has run out (charge() checks it only every 2^22 steps).
  void check_clock() const {
    if (clock_.expired())
      throw OutOfReach{clock_.interrupted() ? "interrupted" : "time limit reached", true};
  }

  // Counts `steps` elementary steps; checks the clock about every 2^22 steps.
  void charge(std::int64_t steps) {
    work_ += steps;
    if (work_ > limits_.max_work)
      throw OutOfReach{"needs more than " + std::to_string(limits_.max_work) + " steps"};
    if ((work_ >> 22) != last_check_) {
      last_check_ = work_ >> 22;
      if (clock_.expired())
        throw OutOfReach{clock_.interrupted() ? "interrupted" : "time limit reached", true};
    }
  }

 private:
  ExactLimits limits_;
  Stopwatch clock_;
  std::int64_t work_ = 0, last_check_ = 0;
};

// ---- Step 1: one UAV ------------------------------------------------------------------------

struct Label {
  Mask mask;
  int fire;             // last fire served
  double cost;          // total quench time so far (summed in route order, as the evaluator does)
  double done;          // completion time of the last task
  std::int32_t parent;  // index of the label this one extends, -1 for the first task
};

struct UavSets {
  std::vector<Label> labels;        // every kept label, layer after layer
  std::vector<Mask> masks;          // the non-empty sets this UAV can serve, sorted
  std::vector<double> cost;         // f_i(mask)
  std::vector<std::int32_t> label;  // a label realising f_i(mask)
};

// Sorted by (mask, fire, done, cost), the Pareto labels of each (mask, fire) group are those with
// a cost strictly below every earlier one in the group (earlier ones finish no later).
std::vector<Label> pareto_filter(std::vector<Label>& candidates) {
  std::sort(candidates.begin(), candidates.end(), [](const Label& a, const Label& b) {
    if (a.mask != b.mask) return a.mask < b.mask;
    if (a.fire != b.fire) return a.fire < b.fire;
    if (a.done != b.done) return a.done < b.done;
    return a.cost < b.cost;
  });
  std::vector<Label> kept;
  for (std::size_t k = 0; k < candidates.size();) {
    double best = kInf;
    std::size_t e = k;
    for (; e < candidates.size() && candidates[e].mask == candidates[k].mask &&
           candidates[e].fire == candidates[k].fire;
         ++e) {
      if (candidates[e].cost < best) {
        best = candidates[e].cost;
        kept.push_back(candidates[e]);
      }
    }
    k = e;
  }
  return kept;
}

// Every way to extend `layer` (labels stored from index `offset` in UavSets::labels) by one
// fire the evaluator's next_task() finds feasible (reached strictly before its deadline).
std::vector<Label> extend(const Scenario& s, int uav, const std::vector<Label>& layer,
                          std::size_t offset, Budget& budget) {
  const int n = s.num_fires();
  std::vector<Label> next;
  for (std::size_t k = 0; k < layer.size(); ++k) {
    const Label& l = layer[k];
    for (int j = 0; j < n; ++j) {
      if (l.mask >> j & 1u) continue;
      const TaskStep task = next_task(s, uav, RouteState{l.fire, l.done}, j);
      if (!task.feasible) continue;
      next.push_back({l.mask | Mask{1} << j, j, l.cost + task.quench, task.start + task.quench,
                      static_cast<std::int32_t>(offset + k)});
    }
    if (static_cast<std::int64_t>(next.size()) > budget.limits().max_candidates)
      throw OutOfReach{"one UAV has more than " + std::to_string(budget.limits().max_candidates) +
                       " partial routes of one length"};
  }
  budget.charge(static_cast<std::int64_t>(layer.size()) * n);
  return next;
}

UavSets single_uav_sets(const Scenario& s, int uav, Budget& budget, std::int64_t& labels_total) {
  UavSets out;
  std::vector<Label> layer;
  for (int j = 0; j < s.num_fires(); ++j) {
    const TaskStep task = next_task(s, uav, route_start(s, uav), j);
    if (task.feasible)
      layer.push_back({Mask{1} << j, j, task.quench, task.start + task.quench, -1});
  }
  std::vector<std::pair<Mask, std::int32_t>> best;  // (mask, label) per set, filled per layer
  while (!layer.empty()) {
    layer = pareto_filter(layer);
    const std::size_t offset = out.labels.size();
    labels_total += static_cast<std::int64_t>(layer.size());
    if (labels_total > budget.limits().max_labels)
      throw OutOfReach{"more than " + std::to_string(budget.limits().max_labels) +
                       " Pareto labels"};
    out.labels.insert(out.labels.end(), layer.begin(), layer.end());
    for (std::size_t k = 0; k < layer.size(); ++k) {
      const auto index = static_cast<std::int32_t>(offset + k);
      if (best.empty() || best.back().first != layer[k].mask)
        best.emplace_back(layer[k].mask, index);
      else if (layer[k].cost < out.labels[best.back().second].cost)
        best.back().second = index;
    }
    layer = extend(s, uav, layer, offset, budget);
  }
  std::sort(best.begin(), best.end());
  for (const auto& [mask, index] : best) {
    out.masks.push_back(mask);
    out.cost.push_back(out.labels[index].cost);
    out.label.push_back(index);
  }
  return out;
}

Route route_of(const UavSets& sets, Mask mask) {
  if (mask == 0) return {};
  const auto it = std::lower_bound(sets.masks.begin(), sets.masks.end(), mask);
  Route route;
  for (std::int32_t l = sets.label[it - sets.masks.begin()]; l >= 0; l = sets.labels[l].parent)
    route.push_back(sets.labels[l].fire);
  std::reverse(route.begin(), route.end());
  return route;
}

// ---- Step 2: groups of UAVs -----------------------------------------------------------------

// Exact-set table of a group: cost[S] = least cost of the group's UAVs serving exactly S
// (inf if impossible), with, per member, the set it takes (to rebuild the routes).
struct GroupTable {
  std::vector<int> uavs;
  std::vector<double> cost;
  std::vector<std::vector<Mask>> choice;  // choice[k][S]: member k's set in the best way to get S
};

// Adds UAV `uav` to the group: new[S ∪ T] = min(old[S] + f(T)) over disjoint S, T (T may be
// empty). For each S it either scans the list of T or probes the 2^(n−|S|) subsets of the
// complement in a dense copy of f, whichever is shorter.
void add_member(GroupTable& g, int uav, const UavSets& sets, int n, Budget& budget) {
  const Mask full = n == 32 ? ~Mask{0} : (Mask{1} << n) - 1;
  std::vector<double> dense_f(std::size_t{1} << n, kInf);
  for (std::size_t k = 0; k < sets.masks.size(); ++k) dense_f[sets.masks[k]] = sets.cost[k];

  std::vector<Mask> support;
  for (Mask S = 0; S <= full; ++S) {
    if (g.cost[S] < kInf) support.push_back(S);
    if (S == full) break;
  }
  std::vector<double> next = g.cost;  // the new UAV serving nothing
  std::vector<Mask> choice(std::size_t{1} << n, 0);
  auto relax = [&](Mask S, Mask T, double c) {
    if (c < next[S | T]) {
      next[S | T] = c;
      choice[S | T] = T;
    }
  };
  const auto list_size = static_cast<std::int64_t>(sets.masks.size());
  for (const Mask S : support) {
    const double base = g.cost[S];
    const Mask rest = full & ~S;
    const std::int64_t subsets = std::int64_t{1} << std::popcount(rest);
    if (subsets < list_size) {
      for (Mask T = rest; T != 0; T = (T - 1) & rest)
        if (dense_f[T] < kInf) relax(S, T, base + dense_f[T]);
      budget.charge(subsets);
    } else {
      for (std::size_t k = 0; k < sets.masks.size(); ++k)
        if ((sets.masks[k] & S) == 0) relax(S, sets.masks[k], base + sets.cost[k]);
      budget.charge(list_size);
    }
  }
  g.uavs.push_back(uav);
  g.cost = std::move(next);
  g.choice.push_back(std::move(choice));
}

GroupTable group_table(const std::vector<UavSets>& all, int first, int last, int n,
                       Budget& budget) {
  GroupTable g;
  g.cost.assign(std::size_t{1} << n, kInf);
  g.cost[0] = 0;
  for (int i = first; i < last; ++i) add_member(g, i, all[i], n, budget);
  return g;
}

// The group's sets, member by member, that make up exactly `S`.
std::vector<Mask> split_group(const GroupTable& g, Mask S) {
  std::vector<Mask> parts(g.uavs.size(), 0);
  for (std::size_t k = g.uavs.size(); k-- > 0;) {
    parts[k] = g.choice[k][S];
    S &= ~parts[k];
  }
  return parts;
}

// "Best subset" table: for every S, the subset B ⊆ S the group can serve exactly with the most
// fires, then the least cost. The empty set (0 fires, cost 0) always qualifies.
struct BestSubset {
  std::vector<std::int8_t> count;
  std::vector<double> cost;
  std::vector<Mask> subset;
};

bool better(int count_a, double cost_a, int count_b, double cost_b) {
  return count_a != count_b ? count_a > count_b : cost_a < cost_b;
}

BestSubset best_subset(const GroupTable& g, int n, Budget& budget) {
  const std::size_t size = std::size_t{1} << n;
  BestSubset b{std::vector<std::int8_t>(size, 0), std::vector<double>(size, 0.0),
               std::vector<Mask>(size, 0)};
  for (std::size_t S = 0; S < size; ++S) {
    if (g.cost[S] == kInf) continue;
    b.count[S] = static_cast<std::int8_t>(std::popcount(static_cast<Mask>(S)));
    b.cost[S] = g.cost[S];
    b.subset[S] = static_cast<Mask>(S);
  }
  // Subset-min transform, one fire at a time: after fire k, entry S holds the best over the
  // subsets of S that differ from S only in fires 0..k.
  for (int k = 0; k < n; ++k) {
    const std::size_t bit = std::size_t{1} << k;
    for (std::size_t S = 0; S < size; ++S) {
      if (!(S & bit)) continue;
      const std::size_t from = S ^ bit;
      if (better(b.count[from], b.cost[from], b.count[S], b.cost[S])) {
        b.count[S] = b.count[from];
        b.cost[S] = b.cost[from];
        b.subset[S] = b.subset[from];
      }
    }
    budget.charge(static_cast<std::int64_t>(size));
  }
  return b;
}

// ---- Step 3: the last UAV against the two groups --------------------------------------------

struct Plan {
  int served = -1;  // -1: none yet
  double cost = kInf;
  std::vector<Mask> sets;  // one per UAV
};

// `incumbent`: a plan already known (served, cost); only strictly better plans are searched for,
// which lets the count bound below skip options from the start. Plan::served stays -1 when
// nothing beats it.
Plan best_plan(const std::vector<UavSets>& all, const GroupTable& ga, const GroupTable& gb, int n,
               const Objective& incumbent, Budget& budget) {
  const int m = static_cast<int>(all.size());
  const Mask full = (Mask{1} << n) - 1;
  const BestSubset a = best_subset(ga, n, budget), b = best_subset(gb, n, budget);

  // The last UAV's options, the empty set included; most fires first, so a good plan is found
  // early and the count bound below prunes the rest.
  struct Option {
    Mask mask;
    double cost;
  };
  std::vector<Option> options{{0, 0.0}};
  const UavSets& last = all[m - 1];
  for (std::size_t k = 0; k < last.masks.size(); ++k)
    options.push_back({last.masks[k], last.cost[k]});
  std::stable_sort(options.begin(), options.end(), [](const Option& x, const Option& y) {
    const int cx = std::popcount(x.mask), cy = std::popcount(y.mask);
    return cx != cy ? cx > cy : x.cost < y.cost;
  });

  int best_served = n - incumbent.infeasible;
  double best_cost = incumbent.total_quench;
  bool found = false;
  Mask best_t = 0, best_x = 0, best_rest = 0;
  for (const Option& o : options) {
    const Mask rest = full & ~o.mask;
    const int t_count = std::popcount(o.mask);
    // Upper bound on fires served: each group alone serves at most its best count within rest.
    const int bound = t_count + a.count[rest] + b.count[rest];
    if (bound < best_served || (bound == best_served && o.cost >= best_cost)) continue;
    // The hot loop: counts first (1-byte tables that stay in cache), costs only for candidates.
    for (Mask X = rest;; X = (X - 1) & rest) {
      const Mask Y = rest ^ X;
      const int served = t_count + a.count[X] + b.count[Y];
      if (served >= best_served) {
        const double cost = o.cost + a.cost[X] + b.cost[Y];
        if (served > best_served || cost < best_cost) {
          best_served = served;
          best_cost = cost;
          found = true;
          best_t = o.mask;
          best_x = X;
          best_rest = rest;
        }
      }
      if (X == 0) break;
    }
    budget.charge(std::int64_t{1} << std::popcount(rest));
  }

  Plan plan;
  if (!found) return plan;
  plan.served = best_served;
  plan.cost = best_cost;
  const std::vector<Mask> parts_a = split_group(ga, a.subset[best_x]);
  const std::vector<Mask> parts_b = split_group(gb, b.subset[best_rest & ~best_x]);
  plan.sets.insert(plan.sets.end(), parts_a.begin(), parts_a.end());
  plan.sets.insert(plan.sets.end(), parts_b.begin(), parts_b.end());
  plan.sets.push_back(best_t);
  return plan;
}

// The greedy plan as a packing: each UAV's served fires (those its route reaches in time; the
// late ones cost nothing under the skip policy) with f_i of that set, which is ≤ greedy's cost.
exact_detail::PackingPlan greedy_packing(const Scenario& s, const Routes& greedy,
                                         const std::vector<UavSets>& all) {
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

// Steps 2–3 by the dense group tables: the plan strictly better than `incumbent`, or
// Plan::served = -1 when there is none.
Plan combine_by_tables(const std::vector<UavSets>& all, int n, const Objective& incumbent,
                       Budget& budget) {
  const int m = static_cast<int>(all.size());
  // UAVs 0..m−2 are split into two groups of (nearly) equal size; the last UAV is kept sparse.
  const int split = m / 2;
  const GroupTable ga = group_table(all, 0, split, n, budget);
  const GroupTable gb = group_table(all, split, m - 1, n, budget);
  return best_plan(all, ga, gb, n, incumbent, budget);
}

// Step 3 as an integer program over the per-UAV sets (docs/exact.md): always returns a plan,
// the incumbent's sets when nothing beats it.
Plan combine_by_program(const Scenario& s, const std::vector<UavSets>& all, const Routes& greedy,
                        nlohmann::json& extra) {
  std::vector<exact_detail::PackingColumns> columns;
  for (const UavSets& u : all) columns.push_back({&u.masks, &u.cost});
  exact_detail::PackingStats stats;
  const exact_detail::PackingPlan p =
      exact_detail::solve_packing(columns, s.num_fires(), greedy_packing(s, greedy, all), stats);
  extra["lp_rounds"] = stats.lp_rounds;
  extra["mip_runs"] = stats.mip_runs;
  extra["mip_columns"] = stats.mip_columns;
  return Plan{p.served, p.cost, p.sets};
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
    const Plan plan = use_program(limits) ? combine_by_program(s, all, greedy, program_stats)
                                          : combine_by_tables(all, n, incumbent, budget);
    if (plan.served < 0) {
      result.routes = greedy;
      served = n - incumbent.infeasible;
      cost = incumbent.total_quench;
    } else {
      for (int i = 0; i < m; ++i) result.routes[i] = route_of(all[i], plan.sets[i]);
      served = plan.served;
      cost = plan.cost;
    }
  }
  result.report.proven_optimal = true;
  result.report.extra = {{"labels", labels},
                         {"feasible_sets", feasible_sets},
                         {"work", budget.work()},
                         {"infeasible", n - served},
                         {"total_quench_s", cost}};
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
    throw InputError("exact: instance out of reach (" + e.reason + ")");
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
               "steps 2-3: 0 integer program if built with CBC, else tables; 1 tables; 2 program");
  return table;
}

// Past this many fires a proof by the dense tables may take minutes and gigabytes
// (docs/exact.md#reach-refusals-time-limit; n = 20 takes seconds, n = 25 more than 5 minutes):
// without a time limit the user is told so at once, with the two ways out, rather than left
// waiting. The integer program proves n = 25 in seconds and says nothing.
constexpr int kQuickProofFires = 20;

// options.evaluation_limit does not apply: the DP scores no plans (docs/exact.md). A warm start
// is only the floor of the result (an optimum is never beaten; a best-effort answer may be).
SolveResult ExactSolver::solve(const Scenario& scenario, Rng&, const SolveOptions& options) const {
  checked_initial_routes(scenario, options);
  if (scenario.num_fires() > kQuickProofFires && !(options.time_limit_s < kInf) &&
      scenario.num_fires() <= limits_.max_fires && options.progress && !use_program(limits_))
    options.progress("exact: " + std::to_string(scenario.num_fires()) +
                     " fires: a proof may take many minutes and gigabytes (docs/exact.md); pass "
                     "--time-limit S for the best plan found within S seconds, or press Ctrl-C "
                     "for the greedy plan");
  Budget budget(limits_, solve_clock(options));
  try {
    SolveResult result = solve_exact(scenario, limits_, budget);
    keep_initial_if_better(scenario, options, result);
    return result;
  } catch (const OutOfReach& e) {
    const std::string why = "exact: instance out of reach (" + e.reason + ")";
    if (!(options.time_limit_s < kInf) && !e.by_clock)  // by_clock without a limit: an interrupt
      throw InputError(why +
                       "; use a smaller instance, or set a time limit for a best-effort answer");
    // Best effort: the optimum was not proved, return the greedy plan (or the warm start).
    SolveResult result;
    result.routes = greedy_routes(scenario);
    keep_initial_if_better(scenario, options, result);
    const Objective o = evaluate_objective(scenario, result.routes);
    result.report.proven_optimal = false;
    record_cut(result.report, e.by_clock, budget.clock());
    result.report.extra = {
        {"reason", e.reason}, {"infeasible", o.infeasible}, {"total_quench_s", o.total_quench}};
    if (options.progress) options.progress(why + "; returning the greedy plan");
    return result;
  }
}

}  // namespace garst
