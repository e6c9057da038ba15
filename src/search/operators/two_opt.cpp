#include "garst/search/operators/two_opt.hpp"

#include <algorithm>

namespace garst::search {

std::optional<Move> TwoOpt::evaluate(SearchPlan& plan, int u, int v) const {
  if (!in_same_route(plan, u, v)) return std::nullopt;
  const int r = plan.where(u).route;
  const int lo = std::min(plan.where(u).pos, plan.where(v).pos);
  const int hi = std::max(plan.where(u).pos, plan.where(v).pos);
  std::vector<int>& c = plan.candidate(0);
  c = plan.route(r);
  std::reverse(c.begin() + lo + 1, c.begin() + hi + 1);
  return plan.score(r, -1, 0);
}

}  // namespace garst::search
