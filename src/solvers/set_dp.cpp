// The set DP of set_dp.hpp. Proofs (feasible fires only, Pareto dominance): exact.cpp.
#include "set_dp.hpp"

#include <algorithm>
#include <bit>
#include <utility>

namespace garst::set_dp {

void Budget::check_clock() const {
  if (clock_.expired())
    throw OutOfReach{clock_.interrupted() ? "interrupted" : "time limit reached", true};
}

void Budget::charge(std::int64_t steps) {
  work_ += steps;
  if (work_ > limits_.max_work)
    throw OutOfReach{"needs more than " + std::to_string(limits_.max_work) + " steps"};
  if ((work_ >> 22) != last_check_) {
    last_check_ = work_ >> 22;
    check_clock();
  }
}

namespace {

// Sorted by (mask, fire, free, cost), the Pareto labels of each (mask, fire) group are those with
// a cost strictly below every earlier one in the group (earlier ones finish no later).
std::vector<Label> pareto_filter(std::vector<Label>& candidates) {
  std::sort(candidates.begin(), candidates.end(), [](const Label& a, const Label& b) {
    if (a.mask != b.mask) return a.mask < b.mask;
    if (a.fire() != b.fire()) return a.fire() < b.fire();
    if (a.state.free != b.state.free) return a.state.free < b.state.free;
    return a.cost < b.cost;
  });
  std::vector<Label> kept;
  for (std::size_t k = 0; k < candidates.size();) {
    double best = kInf;
    std::size_t e = k;
    for (; e < candidates.size() && candidates[e].mask == candidates[k].mask &&
           candidates[e].fire() == candidates[k].fire();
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
// candidate fire the evaluator's next_task() finds feasible (reached strictly before its
// deadline).
std::vector<Label> extend(const Scenario& s, int uav, std::span<const int> fires,
                          const std::vector<Label>& layer, std::size_t offset, Budget& budget) {
  const auto bits = static_cast<int>(fires.size());
  std::vector<Label> next;
  for (std::size_t k = 0; k < layer.size(); ++k) {
    const Label& l = layer[k];
    for (int b = 0; b < bits; ++b) {
      if (l.mask >> b & 1u) continue;
      const int j = fires[b];
      RouteState state = l.state;
      const TaskStep task = advance(s, uav, state, j, InfeasiblePolicy::skip);
      if (!task.feasible) continue;
      next.push_back({state, l.cost + task.quench, l.mask | Mask{1} << b,
                      static_cast<std::int32_t>(offset + k)});
    }
    if (static_cast<std::int64_t>(next.size()) > budget.limits().max_candidates)
      throw OutOfReach{"one UAV has more than " + std::to_string(budget.limits().max_candidates) +
                       " partial routes of one length"};
  }
  budget.charge(static_cast<std::int64_t>(layer.size()) * bits);
  return next;
}

}  // namespace

UavSets single_uav_sets(const Scenario& s, int uav, std::span<const int> fires, Budget& budget,
                        std::int64_t& labels_total) {
  UavSets out;
  std::vector<Label> layer;
  for (std::size_t b = 0; b < fires.size(); ++b) {
    RouteState state = route_start(s, uav);
    const TaskStep task = advance(s, uav, state, fires[b], InfeasiblePolicy::skip);
    if (task.feasible) layer.push_back({state, task.quench, Mask{1} << b, -1});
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
    layer = extend(s, uav, fires, layer, offset, budget);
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
    route.push_back(sets.labels[l].fire());
  std::reverse(route.begin(), route.end());
  return route;
}

namespace {

// Exact-set table of a group over `bits` candidate fires: cost[S] = least cost of the group's
// UAVs serving exactly S (inf if impossible), with, per member, the set it takes.
struct GroupTable {
  std::vector<int> uavs;
  std::vector<double> cost;
  std::vector<std::vector<Mask>> choice;  // choice[k][S]: member k's set in the best way to get S
};

// Adds UAV `uav` (its sets `sets`) to the group: new[S ∪ T] = min(old[S] + f(T)) over disjoint
// S, T (T may be empty). For each S it either scans the list of T or probes the 2^(bits−|S|)
// subsets of the complement in a dense copy of f, whichever is shorter.
void add_member(GroupTable& g, int uav, const UavSets& sets, int bits, Budget& budget) {
  const Mask full = bits == 32 ? ~Mask{0} : (Mask{1} << bits) - 1;
  std::vector<double> dense_f(std::size_t{1} << bits, kInf);
  for (std::size_t k = 0; k < sets.masks.size(); ++k) dense_f[sets.masks[k]] = sets.cost[k];

  std::vector<Mask> support;
  for (Mask S = 0; S <= full; ++S) {
    if (g.cost[S] < kInf) support.push_back(S);
    if (S == full) break;
  }
  std::vector<double> next = g.cost;  // the new UAV serving nothing
  std::vector<Mask> choice(std::size_t{1} << bits, 0);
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

// The table of UAVs first..last−1 (their sets all[first..last−1]).
GroupTable group_table(const std::vector<UavSets>& all, int first, int last, int bits,
                       Budget& budget) {
  GroupTable g;
  g.cost.assign(std::size_t{1} << bits, kInf);
  g.cost[0] = 0;
  for (int i = first; i < last; ++i) add_member(g, i, all[i], bits, budget);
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

// "Best subset" table of a group: for every S, the subset B ⊆ S the group can serve exactly with
// the most weight (the most fires when each weighs 1), then the least cost. The empty set
// (weight 0, cost 0) always qualifies. W is std::int8_t for counts (1-byte tables that stay in
// cache), std::int64_t for weights in units (docs/exact.md#priorities).
template <typename W>
struct BestSubset {
  std::vector<W> count;
  std::vector<double> cost;
  std::vector<Mask> subset;
};
// (count_a, cost_a) is better than (count_b, cost_b): more weight, then less cost.
template <typename W>
bool better(W count_a, double cost_a, W count_b, double cost_b) {
  return count_a != count_b ? count_a > count_b : cost_a < cost_b;
}

// The best-subset table of the group over `bits` fires; `weight_of(S)` is the weight of S.
template <typename W, typename WeightOf>
BestSubset<W> best_subset(const GroupTable& g, int bits, const WeightOf& weight_of,
                          Budget& budget) {
  const std::size_t size = std::size_t{1} << bits;
  BestSubset<W> b{std::vector<W>(size, 0), std::vector<double>(size, 0.0),
                  std::vector<Mask>(size, 0)};
  for (std::size_t S = 0; S < size; ++S) {
    if (g.cost[S] == kInf) continue;
    b.count[S] = static_cast<W>(weight_of(static_cast<Mask>(S)));
    b.cost[S] = g.cost[S];
    b.subset[S] = static_cast<Mask>(S);
  }
  // Subset-min transform, one fire at a time: after fire k, entry S holds the best over the
  // subsets of S that differ from S only in fires 0..k.
  for (int k = 0; k < bits; ++k) {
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

// `incumbent_weight`, `incumbent_cost`: a plan already known; only strictly better plans are
// searched for, which lets the weight bound below skip options from the start. Plan::served
// stays -1 when nothing beats it. With every fire weighing 1, W = std::int8_t and the weight is
// the count.
template <typename W, typename WeightOf>
Plan best_plan(const std::vector<UavSets>& all, const GroupTable& ga, const GroupTable& gb, int n,
               std::int64_t incumbent_weight, double incumbent_cost, const WeightOf& weight_of,
               Budget& budget) {
  const int m = static_cast<int>(all.size());
  const Mask full = (Mask{1} << n) - 1;
  const BestSubset<W> a = best_subset<W>(ga, n, weight_of, budget),
                      b = best_subset<W>(gb, n, weight_of, budget);

  // The last UAV's options, the empty set included; most weight first, so a good plan is found
  // early and the weight bound below prunes the rest.
  struct Option {
    Mask mask;
    double cost;
  };
  std::vector<Option> options{{0, 0.0}};
  const UavSets& last = all[m - 1];
  for (std::size_t k = 0; k < last.masks.size(); ++k)
    options.push_back({last.masks[k], last.cost[k]});
  std::stable_sort(options.begin(), options.end(), [&](const Option& x, const Option& y) {
    const std::int64_t cx = weight_of(x.mask), cy = weight_of(y.mask);
    return cx != cy ? cx > cy : x.cost < y.cost;
  });

  std::int64_t best_served = incumbent_weight;
  double best_cost = incumbent_cost;
  bool found = false;
  Mask best_t = 0, best_x = 0, best_rest = 0;
  for (const Option& o : options) {
    const Mask rest = full & ~o.mask;
    const std::int64_t t_count = weight_of(o.mask);
    // Upper bound on the weight served: each group alone serves at most its best within rest.
    const std::int64_t bound = t_count + a.count[rest] + b.count[rest];
    if (bound < best_served || (bound == best_served && o.cost >= best_cost)) continue;
    // The hot loop: counts first (1-byte tables that stay in cache), costs only for candidates.
    for (Mask X = rest;; X = (X - 1) & rest) {
      const Mask Y = rest ^ X;
      const std::int64_t served = t_count + a.count[X] + b.count[Y];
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
  plan.weight = best_served;
  plan.cost = best_cost;
  const std::vector<Mask> parts_a = split_group(ga, a.subset[best_x]);
  const std::vector<Mask> parts_b = split_group(gb, b.subset[best_rest & ~best_x]);
  plan.sets.insert(plan.sets.end(), parts_a.begin(), parts_a.end());
  plan.sets.insert(plan.sets.end(), parts_b.begin(), parts_b.end());
  plan.sets.push_back(best_t);
  plan.served = 0;
  for (const Mask part : plan.sets) plan.served += std::popcount(part);
  return plan;
}

}  // namespace

// Steps 2–3 by the dense group tables: the plan strictly better than `incumbent`, or
// Plan::served = -1 when there is none.
Plan combine_by_tables(const std::vector<UavSets>& all, int n, const Objective& incumbent,
                       Budget& budget, std::span<const std::int64_t> units) {
  const int m = static_cast<int>(all.size());
  // UAVs 0..m−2 are split into two groups of (nearly) equal size; the last UAV is kept sparse.
  const int split = m / 2;
  const GroupTable ga = group_table(all, 0, split, n, budget);
  const GroupTable gb = group_table(all, split, m - 1, n, budget);
  if (units.empty()) {
    const auto count = [](Mask S) { return std::int64_t{std::popcount(S)}; };
    return best_plan<std::int8_t>(all, ga, gb, n, n - incumbent.infeasible, incumbent.total_quench,
                                  count, budget);
  }
  std::int64_t total = 0;
  for (const std::int64_t u : units) total += u;
  const auto weight = [&](Mask S) {
    std::int64_t w = 0;
    for (; S != 0; S &= S - 1) w += units[std::countr_zero(S)];
    return w;
  };
  return best_plan<std::int64_t>(all, ga, gb, n, total - incumbent.unserved_weight,
                                 incumbent.total_quench, weight, budget);
}

}  // namespace garst::set_dp
