#include "garst/search/operator.hpp"

#include "garst/search/operators/cross_exchange.hpp"
#include "garst/search/operators/exchange_with_pool.hpp"
#include "garst/search/operators/front_of_route.hpp"
#include "garst/search/operators/insert_from_pool.hpp"
#include "garst/search/operators/relocate.hpp"
#include "garst/search/operators/relocate_pair.hpp"
#include "garst/search/operators/swap.hpp"
#include "garst/search/operators/swap_tails.hpp"
#include "garst/search/operators/two_opt.hpp"

namespace garst::search {

// The order is the move order: for u and v in different routes relocate, swap, relocate a
// pair, cross-exchange, 2-opt*; in one route relocate, swap, 2-opt; the pool moves apply
// only when u or v is unserved, where no other operator does.
std::vector<std::unique_ptr<Operator>> default_operators() {
  std::vector<std::unique_ptr<Operator>> ops;
  ops.push_back(std::make_unique<InsertFromPool>());
  ops.push_back(std::make_unique<ExchangeWithPool>());
  ops.push_back(std::make_unique<Relocate>());
  ops.push_back(std::make_unique<Swap>());
  ops.push_back(std::make_unique<RelocatePair>());
  ops.push_back(std::make_unique<CrossExchange>());
  ops.push_back(std::make_unique<TwoOpt>());
  ops.push_back(std::make_unique<SwapTails>());
  ops.push_back(std::make_unique<FrontOfRoute>());
  return ops;
}

std::optional<Move> exchange_segments(SearchPlan& plan, int u, int v, SegmentExchange e) {
  const Place pu = plan.where(u), pv = plan.where(v);
  const std::vector<int>& a = plan.route(pu.route);
  const std::vector<int>& b = plan.route(pv.route);
  if (pu.pos + e.la > static_cast<int>(a.size()) || pv.pos + e.lb > static_cast<int>(b.size()))
    return std::nullopt;
  const int at = pv.pos + e.shift;
  std::vector<int>& ca = plan.candidate(0);
  ca.clear();
  append_range(ca, a, 0, pu.pos);
  append_range(ca, b, pv.pos, pv.pos + e.lb);
  append_range(ca, a, pu.pos + e.la, kRouteEnd);
  std::vector<int>& cb = plan.candidate(1);
  cb.clear();
  append_range(cb, b, 0, at);
  append_range(cb, a, pu.pos, pu.pos + e.la);
  append_range(cb, b, at + e.lb, kRouteEnd);
  return plan.score(pu.route, pv.route, 0);
}

}  // namespace garst::search
