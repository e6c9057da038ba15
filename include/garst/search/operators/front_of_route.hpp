// Fire u (routed or unserved) goes to the front of the route of a UAV whose start is near it.
#pragma once

#include "garst/search/operator.hpp"

namespace garst::search {

class FrontOfRoute final : public Operator {
 public:
  const char* name() const override { return "front_of_route"; }
  bool handles(Relation r) const override { return r == Relation::uav; }
  std::optional<Move> evaluate(SearchPlan& plan, int u, int uav) const override;
};

}  // namespace garst::search
