#include "garst/search/operators/front_of_route.hpp"

namespace garst::search {

std::optional<Move> FrontOfRoute::evaluate(SearchPlan& plan, int u, int uav) const {
  const Place pu = plan.where(u);
  if (pu.route == uav && pu.pos == 0) return std::nullopt;
  std::vector<int>& front = plan.candidate(0);
  if (pu.route == uav) {  // within the route: take u out, put it first
    front.clear();
    front.push_back(u);
    append_range(front, plan.route(uav), 0, pu.pos);
    append_range(front, plan.route(uav), pu.pos + 1, kRouteEnd);
    return plan.score(uav, -1, 0);
  }
  front.assign(1, u);
  append_range(front, plan.route(uav), 0, kRouteEnd);
  if (pu.route < 0) return plan.score(uav, -1, -plan.scenario().weight(u));
  std::vector<int>& without = plan.candidate(1);
  without.clear();
  append_range(without, plan.route(pu.route), 0, pu.pos);
  append_range(without, plan.route(pu.route), pu.pos + 1, kRouteEnd);
  return plan.score(uav, pu.route, 0);
}

}  // namespace garst::search
