// The route bound (docs/bound.md#the-route-bound): a lower bound on the quench time of any
// single-UAV plan that leaves at most a given unserved priority, from the set-packing LP over
// routes (the master exact's integer program solves, docs/exact.md#method) solved by column
// generation, its columns priced by a label search over ng-routes (elementary routes when every
// fire's neighbourhood holds all fires). Any duals give a valid bound (the Lagrangian bound
// y·b + Σ_i min(0, least reduced cost of UAV i)), so the bound of every round whose pricing ran
// to its end is valid, and a run stopped by its time share still certifies something.
#pragma once

#include <atomic>
#include <cstdint>
#include <limits>
#include <string>

#include "garst/model/scenario.hpp"
#include "garst/schedule/evaluator.hpp"

namespace garst {

struct RouteBoundLimits {
  double time_limit_s = std::numeric_limits<double>::infinity();  // wall clock for the bound
  int max_rounds = 400;                                           // column-generation rounds
  std::int64_t max_labels = 400'000'000;  // labels created over the whole bound (a work count)
  std::int64_t max_labels_per_pricing = 2'000'000;  // one UAV's label search (else a weak bound)
  // Fires in each fire's ng-neighbourhood (at most 32); 0: 8 up to 50 fires, 4 beyond (cheaper
  // labels where the instance is large; docs/bound.md#the-route-bound has the measurements).
  int ng_size = 0;
  const std::atomic<bool>* interrupt = nullptr;  // raised: stop as at the time limit
};

struct RouteBound {
  bool available = false;  // false: built without CLP, or not one round completed
  bool converged = false;  // the LP over all ng-routes was solved (no column prices out)
  // No single-UAV plan serving at least `served_weight` (in priority units: the number of
  // fires with every priority 1) has a total quench time below this.
  double quench_at_least = 0;
  double served_weight = 0;
  // route_count_bound only: no single-UAV plan serves more fires than this (−1: not known).
  int served_at_most = -1;
  int rounds = 0;        // column-generation rounds
  int exact_rounds = 0;  // of which priced exactly (each gives a bound)
  std::int64_t labels = 0;
  std::string stopped_by;  // "", "time", "rounds", "labels"
};

// The bound for plans serving at least `served_weight` (Σ of the served fires' weights, in
// millionths as Objective keeps them: the certified plan's). `routes`, a plan without crews,
// gives the master its first columns (each route cut to the tasks it serves under the skip
// policy); it must serve at least `served_weight` so.
RouteBound route_lower_bound(const Scenario& scenario, const Routes& routes,
                             std::int64_t served_weight, const RouteBoundLimits& limits = {});

// The count stage: the same master without the priority row, maximising the number of fires
// served (the LP exact's count stage solves over sets); `served_at_most` bounds every
// single-UAV plan. `routes` (the plan, `served` fires) gives the first columns and the point
// past which nothing is gained (the bound proving that no plan serves more).
RouteBound route_count_bound(const Scenario& scenario, const Routes& routes, int served,
                             const RouteBoundLimits& limits = {});

// True when garst was built with COIN-OR CLP (else route_lower_bound returns !available).
bool route_bound_available();

}  // namespace garst
