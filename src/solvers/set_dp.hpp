// The set dynamic programme shared by solver `exact` (over all fires, docs/exact.md#method) and
// memetic's route-group re-optimisation (over the fires of a few routes and the unserved fires
// near them, docs/memetic.md#route-group-re-optimisation). Internal to src/solvers.
//
// Step 1, one UAV: over a list of candidate fires, a label DP over (served set S, last fire j)
// keeping the Pareto labels (cost, completion) gives f_i(S), the least quench time of UAV i
// serving exactly S with every task feasible (why Pareto dominance is safe: exact.cpp).
// Steps 2-3, the UAVs together: exact's combination by dense tables (set_dp.cpp): the UAVs but
// the last in two groups, each with its exact-set table over all 2^bits sets, and every set of
// the last UAV against the best split of the rest.
//
// Bit k of a set (Mask) is the k-th candidate fire; a label's `fire` is the scenario's index.
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "garst/model/scenario.hpp"
#include "garst/schedule/evaluator.hpp"
#include "garst/solvers/exact.hpp"
#include "garst/util/stopwatch.hpp"

namespace garst::set_dp {

using Mask = std::uint32_t;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Thrown when a limit is reached: exact turns it into InputError or a best-so-far answer,
// memetic skips the group.
struct OutOfReach {
  std::string reason;
  bool by_clock = false;  // the time limit, not a size limit, stopped the DP
};

// The work limits of ExactLimits and a clock, checked as the DP goes.
class Budget {
 public:
  Budget(const ExactLimits& limits, Stopwatch clock) : limits_(limits), clock_(clock) {}
  const Stopwatch& clock() const { return clock_; }
  const ExactLimits& limits() const { return limits_; }
  std::int64_t work() const { return work_; }

  // Throws if the clock has run out (charge() checks it only every 2^22 steps).
  void check_clock() const;
  // Counts `steps` elementary steps; checks the clock about every 2^22 steps.
  void charge(std::int64_t steps);

 private:
  ExactLimits limits_;
  Stopwatch clock_;
  std::int64_t work_ = 0, last_check_ = 0;
};

struct Label {
  RouteState state;  // the UAV after its last task: at that fire, free when the task ended
  double cost;       // total quench time so far (summed in route order, as the evaluator does)
  Mask mask;
  std::int32_t parent;  // index of the label this one extends, -1 for the first task

  int fire() const { return state.at.index; }  // the last fire served (scenario index)
};

struct UavSets {
  std::vector<Label> labels;        // every kept label, layer after layer
  std::vector<Mask> masks;          // the non-empty sets this UAV can serve, sorted
  std::vector<double> cost;         // f_i(mask)
  std::vector<std::int32_t> label;  // a label realising f_i(mask)
};

// Step 1 for UAV `uav` over `fires` (at most 32; bit k = fires[k]), starting where the UAV's
// route starts. `labels_total` accumulates the labels kept (ExactLimits::max_labels bounds it).
UavSets single_uav_sets(const Scenario& s, int uav, std::span<const int> fires, Budget& budget,
                        std::int64_t& labels_total);

// The route (scenario fire indices, in service order) that realises f(mask); empty for mask 0.
Route route_of(const UavSets& sets, Mask mask);

// A choice of one set per UAV of `all` (0 = serves nothing), with its served count and cost.
struct Plan {
  int served = -1;           // fires served; -1: none yet
  std::int64_t weight = -1;  // weight served, in the units of combine_by_tables (= served without)
  double cost = kInf;
  std::vector<Mask> sets;  // one per UAV
};

// Steps 2–3 of exact by the dense tables, for the UAVs whose sets are `all` over `bits` fires:
// the plan that serves more fires than `incumbent` (infeasible = bits − served) or as many at
// less cost, found by splitting all but the last UAV into two groups and trying every set of the
// last one against the best split of the rest; Plan::served = −1 when nothing beats it.
// With `units` (per bit, the fire's weight in whole units, docs/exact.md#priorities) it is the
// weight served that counts, and `incumbent.unserved_weight` must be in those units.
Plan combine_by_tables(const std::vector<UavSets>& all, int bits, const Objective& incumbent,
                       Budget& budget, std::span<const std::int64_t> units = {});

}  // namespace garst::set_dp
