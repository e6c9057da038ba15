#include "garst/search/operators/exchange_with_pool.hpp"

namespace garst::search {

std::optional<Move> ExchangeWithPool::evaluate(SearchPlan& plan, int u, int v) const {
  const Place pu = plan.where(u);
  if (pu.route < 0 || plan.where(v).route >= 0) return std::nullopt;
  std::vector<int>& c = plan.candidate(0);
  c = plan.route(pu.route);
  c[pu.pos] = v;
  // u goes to the pool, v leaves it.
  return plan.score(pu.route, -1, plan.scenario().weight(u) - plan.scenario().weight(v));
}

}  // namespace garst::search
