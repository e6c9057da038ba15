#include "garst/search/operators/swap.hpp"

#include <utility>

namespace garst::search {

std::optional<Move> Swap::evaluate(SearchPlan& plan, int u, int v) const {
  if (in_different_routes(plan, u, v)) return exchange_segments(plan, u, v, {1, 1, 0});
  if (!in_same_route(plan, u, v)) return std::nullopt;
  const int r = plan.where(u).route;
  std::vector<int>& c = plan.candidate(0);
  c = plan.route(r);
  std::swap(c[plan.where(u).pos], c[plan.where(v).pos]);
  return plan.score(r, -1, 0);
}

}  // namespace garst::search
