#include "garst/search/operators/cross_exchange.hpp"

namespace garst::search {

std::optional<Move> CrossExchange::evaluate(SearchPlan& plan, int u, int v) const {
  if (!in_different_routes(plan, u, v)) return std::nullopt;
  for (const SegmentExchange e : {SegmentExchange{2, 2, 0}, {2, 1, 0}, {1, 2, 0}})
    if (auto move = exchange_segments(plan, u, v, e)) return move;
  return std::nullopt;
}

}  // namespace garst::search
