// 2-opt*: two routes exchange their tails so that u is followed by v, then so that v is followed
// by u.
#pragma once

#include "garst/search/operator.hpp"

namespace garst::search {

class SwapTails final : public Operator {
 public:
  const char* name() const override { return "swap_tails"; }
  bool handles(Relation r) const override { return r == Relation::other_routes; }
  std::optional<Move> evaluate(SearchPlan& plan, int u, int v) const override;
};

}  // namespace garst::search
