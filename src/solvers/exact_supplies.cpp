// Solver "exact" with tanks, batteries and stops: the search of exact_supplies.hpp; the family,
// the method and what the claim covers in docs/exact.md#tanks-batteries-and-stops.
//
// With supplies a fire is in one route, and each route is run on its own
// (schedule/supplies.hpp), so a plan's objective is the sum of its routes' shares plus the
// weight of the fires no route names. The optimum is then the best split of the fires into the
// UAVs' sets, each set taken with its UAV's best route over exactly those fires (a route naming
// fewer leaves the rest unserved, at their weight):
//  1. per UAV, a depth-first walk over every route of the family, one item at a time, copying
//     the evaluator's run (supplies_detail::RouteRun) at each branch, so that a route of k items
//     costs one step, not k; every route is scored as it is reached (with its flight home) and
//     kept if it is the best yet for the set of fires it names;
//  2. the closure over subsets (a set's best may name fewer fires), then the sets combined over
//     the UAVs by the subset convolution F_{i+1}(S) = min_{T ⊆ S} F_i(S \ T) + h_i(T).
// Objectives add component by component and the lexicographic order is kept by sums, so the
// combination is exact (up to the rounding of sums taken in another order, as elsewhere).
//
// One cut, valid for every route: a prefix's battery excess never falls as the route goes on
// (its closed sorties are fixed, and its open one, flown on through straight legs, reaches a
// base no sooner than the nearest base straight away), so a prefix whose excess, flight home
// included, is above the empty route's is worse than flying nothing, and so is every extension.
#include "exact_supplies.hpp"

#include <limits>
#include <vector>

#include "garst/schedule/supplied_run.hpp"

namespace garst::exact_detail {
namespace {

using Mask = std::uint32_t;
using supplies_detail::RouteRun;
using supplies_detail::Visit;

Objective plus(const Objective& a, const Objective& b) {
  return {a.unserved_weight + b.unserved_weight, a.infeasible + b.infeasible,
          a.total_quench + b.total_quench, a.battery_excess + b.battery_excess};
}

// Worse than every plan: what a set no route reaches is worth.
constexpr Objective kNothing{
    std::numeric_limits<std::int64_t>::max() / 4, std::numeric_limits<int>::max() / 4,
    std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};

// A route's share of its plan's objective: the fires it names, unserved unless put out.
Objective share(const RouteResult& r) {
  return {r.unserved_weight, r.infeasible, r.total_quench, r.battery_excess};
}

// Why the clock stopped the search.
std::string clock_stop(SolveBudget& stop) {
  return stop.clock().interrupted() ? "interrupted" : "time limit reached";
}

struct SetBest {
  Objective value = kNothing;
  Route route;
};

// Every route of one UAV in the family, the best per set of fires named.
class RouteWalk {
 public:
  RouteWalk(const Scenario& s, int uav, InfeasiblePolicy policy, const SuppliedFamily& family,
            SolveBudget& stop, SuppliedSearch& totals)
      : s_(s),
        uav_(uav),
        policy_(policy),
        family_(family),
        stop_(stop),
        totals_(totals),
        best_(std::size_t{1} << s.num_fires()),
        visits_(s.num_fires(), 0) {}

  // The best route per set of fires named, and whether the walk ran to its end.
  bool run(std::vector<SetBest>& best) {
    const RouteRun root(s_, uav_, policy_);
    const RouteResult empty = finished(root);
    floor_excess_ = empty.battery_excess;
    best_[0].value = share(empty);
    descend(root);
    best = std::move(best_);
    return stopped_by_.empty();
  }
  const std::string& stopped_by() const { return stopped_by_; }

 private:
  static RouteResult finished(RouteRun run) {
    run.home();
    return run.finish();
  }

  // A stop that fills nothing: a full tank, and no battery to renew (at a water point, for a
  // UAV without a battery limit, or at the base the UAV stands on, where its battery is full).
  // A stop at another base renews the battery the flight there drains.
  bool refills_nothing(const RouteRun& run, int point) const {
    if (run.tank() < s_.tank(uav_)) return false;
    if (!s_.is_base(point) || !(s_.endurance(uav_) < INFINITY)) return true;
    return run.on_ground() && run.distance_to_point(point) == 0;
  }

  // Every next item after the route so far: a fire, straight or after one stop.
  void descend(const RouteRun& run) {
    for (int point = -1; point < s_.num_points() && stopped_by_.empty(); ++point) {
      if (point < 0) {
        visit_each(run, refilled_);
        continue;
      }
      if (refills_nothing(run, point)) continue;
      RouteRun after = run;
      after.stop(point);
      route_.push_back(stop_item(point));
      visit_each(after, pending_);  // every fire left burning is refilled for
      route_.pop_back();
    }
  }

  // Each fire the UAV may visit next from `run`; `again`: the fires it may visit again.
  void visit_each(const RouteRun& run, Mask again) {
    if (!(run.tank() > 0)) return;  // a visit sprays (the family)
    for (int fire = 0; fire < s_.num_fires() && stopped_by_.empty(); ++fire) {
      const Mask bit = Mask{1} << fire;
      if ((named_ & bit) && (!(again & bit) || visits_[fire] >= family_.max_visits)) continue;
      RouteRun next = run;
      const Visit v = next.fire(fire);
      // Under skip a fire lost on arrival is not flown to: the same as not naming it.
      if (!v.step.feasible && !v.flies) continue;
      if (!count_step()) return;
      const Mask named = named_, pending = pending_, refilled = refilled_;
      named_ |= bit;
      pending_ = v.tank_empty ? pending_ | bit : pending_ & ~bit;
      refilled_ = (again & pending_) & ~bit;
      ++visits_[fire];
      route_.push_back(fire);
      const RouteResult r = finished(next);
      if (r.battery_excess > floor_excess_) {
        ++totals_.pruned;
      } else {
        SetBest& best = best_[named_];
        if (share(r) < best.value) best = {share(r), route_};
        descend(next);
      }
      route_.pop_back();
      --visits_[fire];
      named_ = named, pending_ = pending, refilled_ = refilled;
    }
  }

  // One more route to reach; false (and why) when the search must stop first.
  bool count_step() {
    if ((totals_.walked & 4095) == 0 && stop_.out_of_time())
      stopped_by_ = clock_stop(stop_);
    else if (stop_.out_of_evaluations())
      stopped_by_ = "evaluation limit reached";
    else if (totals_.walked >= family_.max_routes)
      stopped_by_ = "route limit reached";
    if (!stopped_by_.empty()) return false;
    ++totals_.walked;
    stop_.count();
    return true;
  }

  const Scenario& s_;
  int uav_;
  InfeasiblePolicy policy_;
  const SuppliedFamily& family_;
  SolveBudget& stop_;
  SuppliedSearch& totals_;
  std::vector<SetBest> best_;
  std::vector<int> visits_;
  Route route_;
  // The fires named so far; those left burning (a visit ran dry); of those, the ones refilled
  // for since their last visit (a route names a fire again only after a stop).
  Mask named_ = 0, pending_ = 0, refilled_ = 0;
  double floor_excess_ = 0;
  std::string stopped_by_;
};

// h(T): the best share of a route naming a subset of T, the rest of T unserved at its weight.
// `from[T]` is the set the route names.
// In place, in increasing order: every T without one fire is smaller, so closed already.
void close_over_subsets(const Scenario& s, std::vector<SetBest>& best, std::vector<Mask>& from) {
  from.resize(best.size());
  for (Mask T = 0; T < best.size(); ++T) {
    from[T] = T;
    for (int j = 0; j < s.num_fires(); ++j) {
      if (!(T >> j & 1u)) continue;
      const Mask smaller = T & ~(Mask{1} << j);
      const Objective without = plus(best[smaller].value, {s.weight(j), 1, 0.0, 0.0});
      if (without < best[T].value) best[T].value = without, from[T] = from[smaller];
    }
  }
}

}  // namespace

std::int64_t supplied_route_estimate(const Scenario& s) {
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
  const int n = s.num_fires();
  std::int64_t total = 0;
  for (int i = 0; i < s.num_uavs(); ++i) {
    // Straight, or after a stop at a point that can refill something for this UAV.
    std::int64_t choices = 1;
    for (int k = 0; k < s.num_points(); ++k)
      choices += s.tank(i) < INFINITY || (s.is_base(k) && s.endurance(i) < INFINITY);
    std::int64_t routes = 1;
    for (int k = 1; k <= n; ++k) {
      if (routes > kMax / ((n - k + 1) * choices)) return kMax;
      routes *= (n - k + 1) * choices;
      if (total > kMax - routes) return kMax;
      total += routes;
    }
  }
  return total;
}

SuppliedSearch supplied_optimum(const Scenario& s, const Routes& incumbent, InfeasiblePolicy policy,
                                const SuppliedFamily& family, SolveBudget& stop) {
  SuppliedSearch out;
  out.routes = incumbent;
  const int m = s.num_uavs();
  const Mask all = static_cast<Mask>((std::size_t{1} << s.num_fires()) - 1);
  // F_i(S) over the first i UAVs, and the set UAV i takes in the best split of S.
  std::vector<Objective> F(std::size_t{all} + 1, kNothing);
  F[0] = {};
  std::vector<std::vector<Mask>> takes(m, std::vector<Mask>(std::size_t{all} + 1, 0));
  std::vector<std::vector<SetBest>> best(m);
  std::vector<std::vector<Mask>> from(m);
  for (int i = 0; i < m; ++i) {
    RouteWalk walk(s, i, policy, family, stop, out);
    if (!walk.run(best[i])) {
      out.stopped_by = walk.stopped_by();
      return out;
    }
    if (stop.out_of_time()) {  // the combination is 3^n steps a UAV: not past the clock
      out.stopped_by = clock_stop(stop);
      return out;
    }
    close_over_subsets(s, best[i], from[i]);
    std::vector<Objective> next(F.size(), kNothing);
    for (Mask S = 0; S <= all; ++S)
      for (Mask T = S;; T = (T - 1) & S) {  // every subset of S
        const Objective o = plus(F[S & ~T], best[i][T].value);
        if (o < next[S]) next[S] = o, takes[i][S] = T;
        if (T == 0) break;
      }
    F = std::move(next);
  }
  Routes plan(m);
  for (int i = m - 1, S = static_cast<int>(all); i >= 0; --i) {
    const Mask T = takes[i][S];
    plan[i] = best[i][from[i][T]].route;
    S &= static_cast<int>(~T);
  }
  // The incumbent stays on a tie, or where the sums' rounding alone favours the split.
  if (evaluate_objective(s, plan, policy) < evaluate_objective(s, incumbent, policy))
    out.routes = std::move(plan);
  out.complete = true;
  return out;
}

}  // namespace garst::exact_detail
