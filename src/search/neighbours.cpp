#include "garst/search/neighbours.hpp"

#include <algorithm>
#include <limits>
#include <utility>

#include "garst/schedule/evaluator.hpp"

namespace garst::search {

Compatibility::Compatibility(const Scenario& s) : s_(&s) {
  const int n = s.num_fires(), m = s.num_uavs();
  double max_speed = 0;
  for (int i = 0; i < m; ++i) max_speed = std::max(max_speed, s.speed(i));
  min_pace_ = max_speed > 0 ? 1.0 / max_speed : 0.0;
  earliest_finish_.assign(n, std::numeric_limits<double>::infinity());
  latest_deadline_.assign(n, -std::numeric_limits<double>::infinity());
  for (int f = 0; f < n; ++f) {
    for (int i = 0; i < m; ++i) {
      const TaskStep first = next_task(s, i, route_start(s, i), f);
      if (first.feasible)
        earliest_finish_[f] = std::min(earliest_finish_[f], first.start + first.quench);
      latest_deadline_[f] = std::max(latest_deadline_[f], s.deadline(i, f));
    }
  }
}

Neighbours granular_neighbours(const Scenario& s, int k, int k_uavs) {
  const int n = s.num_fires(), m = s.num_uavs();
  const Compatibility compat(s);
  Neighbours result;
  result.fires.resize(n);
  result.uavs.resize(n);
  std::vector<std::pair<double, int>> candidates;
  for (int u = 0; u < n; ++u) {
    candidates.clear();
    for (int v = 0; v < n; ++v)
      if (v != u && (compat.compatible(u, v) || compat.compatible(v, u)))
        candidates.emplace_back(s.distance(u, v), v);
    // Ties broken by index (pair order) so the lists never depend on the sort's internals.
    const auto keep = std::min<std::size_t>(candidates.size(), static_cast<std::size_t>(k));
    std::partial_sort(candidates.begin(), candidates.begin() + keep, candidates.end());
    for (std::size_t j = 0; j < keep; ++j) result.fires[u].push_back(candidates[j].second);

    candidates.clear();
    for (int i = 0; i < m; ++i) candidates.emplace_back(s.flight_time_from_start(i, u), i);
    const auto keep_uavs =
        std::min<std::size_t>(candidates.size(), static_cast<std::size_t>(k_uavs));
    std::partial_sort(candidates.begin(), candidates.begin() + keep_uavs, candidates.end());
    for (std::size_t j = 0; j < keep_uavs; ++j) result.uavs[u].push_back(candidates[j].second);
  }
  return result;
}

}  // namespace garst::search
