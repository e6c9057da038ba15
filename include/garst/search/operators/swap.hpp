// Fires u and v trade places (in one route or between two).
#pragma once

#include "garst/search/operator.hpp"

namespace garst::search {

class Swap final : public Operator {
 public:
  const char* name() const override { return "swap"; }
  bool handles(Relation r) const override {
    return r == Relation::same_route || r == Relation::other_routes;
  }
  std::optional<Move> evaluate(SearchPlan& plan, int u, int v) const override;
};

}  // namespace garst::search
