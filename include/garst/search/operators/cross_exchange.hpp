// Segments starting at u and at v, in different routes, trade places; lengths (2, 2), (2, 1), (1,
// 2).
#pragma once

#include "garst/search/operator.hpp"

namespace garst::search {

class CrossExchange final : public Operator {
 public:
  const char* name() const override { return "cross_exchange"; }
  bool handles(Relation r) const override { return r == Relation::other_routes; }
  std::optional<Move> evaluate(SearchPlan& plan, int u, int v) const override;
};

}  // namespace garst::search
