// Route-group re-optimisation: memetic's exact neighbourhood over a few routes at once
// (docs/memetic.md#route-group-re-optimisation).
//
// A group is a UAV and, nearest start first, the other UAVs whose routes still fit: at most
// `uavs` UAVs, at most `max_fires` fires in their routes. Its candidate fires are those of its
// routes and the unserved fires near them (granular neighbours of its UAVs or of its routes'
// fires), nearest first, up to `max_fires` in all; a group with no unserved fire near it is
// skipped, for this is a repair aimed at the count. The set DP of solver
// `exact` (src/solvers/set_dp.hpp: per UAV, every set of candidates it can serve with the least
// quench time and the order that gives it; then exact's steps 2-3 by tables, with what the group
// does now as the incumbent) finds the best way for those UAVs to serve those fires: most fires,
// then least quench time. The group's routes are replaced when that is better than what they do
// now. This is the move that local search and ejection chains cannot make on tight deadlines:
// serving one more fire there can mean rebuilding several routes at once, through plans that
// are all worse, which no single move or chain of pushes reaches.
//
// When the whole mission fits in one group (at most `uavs` UAVs, at most `max_fires` fires), the
// group's DP is exact's own: when it completes within max_labels, the plan comes out optimal.
#pragma once

#include <cstdint>
#include <vector>

#include "garst/model/scenario.hpp"
#include "garst/schedule/evaluator.hpp"
#include "garst/search/neighbours.hpp"
#include "garst/util/stopwatch.hpp"

namespace garst {

struct RouteGroupParams {
  int uavs = 5;        // routes re-optimised together, at most (fewer when they do not fit)
  int max_fires = 18;  // candidate fires per group (≤ kMaxFires): a group whose routes hold more
                       // is skipped
  std::int64_t max_labels = 100000;  // Pareto labels per group, and kWorkPerLabel times as many
                                     // table steps: a larger DP is dropped
};

class RouteGroups {
 public:
  // `neighbours`: memetic's granular neighbourhoods, which say which unserved fires are near a
  // group. Both must outlive this object.
  RouteGroups(const Scenario& s, const search::Neighbours& neighbours,
              const RouteGroupParams& params);

  // Re-optimises the group of every UAV in turn (the UAV and, nearest start first, the other
  // UAVs whose routes still fit within max_fires, up to `uavs` in all; each group once per
  // pass), again while any group improved; returns the number of groups improved. The plan's
  // objective never gets worse. Stops early when `clock` expires.
  int improve(Routes& routes, InfeasiblePolicy policy, const Stopwatch& clock) const;

  // The group of `uav` in the plan `routes` (sorted UAV indices).
  std::vector<int> group_of(const Routes& routes, int uav) const;

  static constexpr int kMaxFires = 24;  // the group table has 2^max_fires entries
  static constexpr std::int64_t kWorkPerLabel = 2000;
  // Nearest UAVs kept per UAV, per member wanted: room to pass over those whose routes are long.
  static constexpr int kCandidatesPerMember = 3;

 private:
  bool improve_group(Routes& routes, const std::vector<int>& group, InfeasiblePolicy policy,
                     const Stopwatch& clock) const;

  const Scenario& s_;
  const search::Neighbours& neighbours_;
  RouteGroupParams params_;
  std::vector<std::vector<int>> nearest_;  // per UAV, the others by distance of their starts
};

}  // namespace garst
