#include "garst/search/operators/relocate_pair.hpp"

namespace garst::search {

std::optional<Move> RelocatePair::evaluate(SearchPlan& plan, int u, int v) const {
  if (!in_different_routes(plan, u, v)) return std::nullopt;
  if (auto move = exchange_segments(plan, u, v, {2, 0, 1})) return move;
  return exchange_segments(plan, u, v, {2, 0, 0});
}

}  // namespace garst::search
