// In one route, the segment after the earlier of u and v up to the later is reversed, so that they
// become consecutive (u then v when u comes first, v then u otherwise).
#pragma once

#include "garst/search/operator.hpp"

namespace garst::search {

class TwoOpt final : public Operator {
 public:
  const char* name() const override { return "two_opt"; }
  bool handles(Relation r) const override { return r == Relation::same_route; }
  std::optional<Move> evaluate(SearchPlan& plan, int u, int v) const override;
};

}  // namespace garst::search
