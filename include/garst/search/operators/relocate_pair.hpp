// Fires u and its successor move together into another route, right after, then right before, fire
// v.
#pragma once

#include "garst/search/operator.hpp"

namespace garst::search {

class RelocatePair final : public Operator {
 public:
  const char* name() const override { return "relocate_pair"; }
  bool handles(Relation r) const override { return r == Relation::other_routes; }
  std::optional<Move> evaluate(SearchPlan& plan, int u, int v) const override;
};

}  // namespace garst::search
