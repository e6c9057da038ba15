// Fire u moves right after, then right before, fire v (in v's route, whether or not it is u's).
#pragma once

#include "garst/search/operator.hpp"

namespace garst::search {

class Relocate final : public Operator {
 public:
  const char* name() const override { return "relocate"; }
  bool handles(Relation r) const override {
    return r == Relation::same_route || r == Relation::other_routes;
  }
  std::optional<Move> evaluate(SearchPlan& plan, int u, int v) const override;
};

}  // namespace garst::search
