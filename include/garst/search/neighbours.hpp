// Granular neighbourhoods: a move only relates a fire to its few nearest fires that could
// plausibly follow or precede it in time, so a local-search pass costs O(n·k), not O(n²).
#pragma once

#include <vector>

#include "garst/model/scenario.hpp"

namespace garst::search {

struct Neighbours {
  // fires[u]: up to k other fires, nearest first (by distance, which orders flight times for
  // every UAV alike), each compatible with u (see compatible()).
  std::vector<std::vector<int>> fires;
  // uavs[u]: up to k_uavs UAVs whose start is nearest to fire u in flight time, nearest first;
  // used for moves that put u at the front of a route.
  std::vector<std::vector<int>> uavs;
};

// A necessary condition for some UAV to serve `to` right after `from`: the earliest any UAV can
// finish `from` (as the first task of its route) plus the fastest flight to `to` is before the
// latest deadline of `to` over all UAVs. Pairs failing it can never be consecutive tasks.
class Compatibility {
 public:
  explicit Compatibility(const Scenario& s);
  bool compatible(int from, int to) const {
    return earliest_finish_[from] + s_->distance(from, to) * min_pace_ < latest_deadline_[to];
  }

 private:
  const Scenario* s_;
  double min_pace_ = 0;  // s/m of the fastest UAV
  std::vector<double> earliest_finish_, latest_deadline_;
};

Neighbours granular_neighbours(const Scenario& s, int k, int k_uavs);

}  // namespace garst::search
