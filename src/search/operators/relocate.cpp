#include "garst/search/operators/relocate.hpp"

namespace garst::search {
namespace {

// u and v in one route: u right after v (offset 1) or right before it (offset 0).
std::optional<Move> within_route(SearchPlan& plan, int u, int v, int offset) {
  const int r = plan.where(u).route, pu = plan.where(u).pos, pv = plan.where(v).pos;
  const std::vector<int>& route = plan.route(r);
  std::vector<int>& c = plan.candidate(0);
  c.clear();
  for (int k = 0; k < static_cast<int>(route.size()); ++k) {
    if (k == pu) continue;
    if (k == pv && offset == 0) c.push_back(u);
    c.push_back(route[k]);
    if (k == pv && offset == 1) c.push_back(u);
  }
  return plan.score(r, -1, 0);
}

}  // namespace

std::optional<Move> Relocate::evaluate(SearchPlan& plan, int u, int v) const {
  if (in_same_route(plan, u, v)) {
    if (auto move = within_route(plan, u, v, 1)) return move;
    return within_route(plan, u, v, 0);
  }
  if (!in_different_routes(plan, u, v)) return std::nullopt;
  if (auto move = exchange_segments(plan, u, v, {1, 0, 1})) return move;
  return exchange_segments(plan, u, v, {1, 0, 0});
}

}  // namespace garst::search
