// Solver "exact" with tanks, batteries and stops (docs/exact.md#tanks-batteries-and-stops): every
// route of each UAV in a stated family, walked item by item with the evaluator's own run, the best
// per set of fires named, then the sets combined over the UAVs. Internal to src/solvers
// (exact.cpp calls it for a scenario with supplies).
#pragma once

#include <cstdint>
#include <string>

#include "garst/schedule/evaluator.hpp"
#include "garst/solvers/budget.hpp"

namespace garst::exact_detail {

// The family searched, the claim's scope: each fire visited at most `max_visits` times, one
// stop at most before each visit and none after the last, no stop that refills nothing.
struct SuppliedFamily {
  int max_visits = 2;
  std::int64_t max_routes = 20'000'000;  // route prefixes walked, over all UAVs
};

// The routes with one visit per fire, each straight or after one stop at a point that can refill
// something for its UAV, summed over the UAVs: the search's size without revisits, read before
// it starts to refuse what is out of reach (an estimate: the walk also leaves out stops that
// refill nothing in the state reached, and adds the revisits). Saturated int64 past it.
std::int64_t supplied_route_estimate(const Scenario& s);

struct SuppliedSearch {
  Routes routes;            // the best plan of the family (the incumbent when nothing beats it)
  bool complete = false;    // the walk ran to its end: `routes` is the family's optimum
  std::string stopped_by;   // why not: "time limit reached", "interrupted", "route limit reached"
  std::int64_t walked = 0;  // route prefixes walked
  std::int64_t pruned = 0;  // prefixes cut (their battery excess only grows)
};

// The optimum over the family, or the best found when stopped. `incumbent` is a valid plan.
SuppliedSearch supplied_optimum(const Scenario& s, const Routes& incumbent, InfeasiblePolicy policy,
                                const SuppliedFamily& family, SolveBudget& stop);

}  // namespace garst::exact_detail
