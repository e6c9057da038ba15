#include "garst/mission/insertion.hpp"

namespace garst::mission {

bool insert_cheapest(const Scenario& s, Routes& routes, int fire) {
  // Left out, the fire counts unserved, with its weight: that is the change to beat.
  Objective best_change{s.weight(fire), 1, 0.0};
  int best_uav = -1;
  std::size_t best_pos = 0;
  for (int i = 0; i < static_cast<int>(routes.size()); ++i) {
    Route& route = routes[i];
    const RouteResult before = evaluate_route(s, i, route);
    for (std::size_t pos = 0; pos <= route.size(); ++pos) {
      route.insert(route.begin() + static_cast<std::ptrdiff_t>(pos), fire);
      const RouteResult after = evaluate_route(s, i, route);
      route.erase(route.begin() + static_cast<std::ptrdiff_t>(pos));
      const Objective change{
          after.unserved_weight - before.unserved_weight, after.infeasible - before.infeasible,
          after.total_quench - before.total_quench, after.battery_excess - before.battery_excess};
      if (change < best_change) {
        best_change = change;
        best_uav = i;
        best_pos = pos;
      }
    }
  }
  if (best_uav < 0) return false;
  routes[best_uav].insert(routes[best_uav].begin() + static_cast<std::ptrdiff_t>(best_pos), fire);
  return true;
}

}  // namespace garst::mission
