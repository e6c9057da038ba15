#include "garst/search/operators/insert_from_pool.hpp"

namespace garst::search {

std::optional<Move> InsertFromPool::evaluate(SearchPlan& plan, int u, int v) const {
  const Place pv = plan.where(v);
  if (plan.where(u).route >= 0 || pv.route < 0) return std::nullopt;
  const std::vector<int>& route = plan.route(pv.route);
  for (const int at : {pv.pos, pv.pos + 1}) {  // before v, after v
    std::vector<int>& c = plan.candidate(0);
    c.clear();
    append_range(c, route, 0, at);
    c.push_back(u);
    append_range(c, route, at, kRouteEnd);
    if (auto move = plan.score(pv.route, -1, -plan.scenario().weight(u))) return move;
  }
  return std::nullopt;
}

}  // namespace garst::search
