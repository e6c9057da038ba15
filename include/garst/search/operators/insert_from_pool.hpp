// Unserved fire u goes into v's route, right before v, then right after it.
#pragma once

#include "garst/search/operator.hpp"

namespace garst::search {

class InsertFromPool final : public Operator {
 public:
  const char* name() const override { return "insert_from_pool"; }
  bool handles(Relation r) const override { return r == Relation::u_unserved; }
  std::optional<Move> evaluate(SearchPlan& plan, int u, int v) const override;
};

}  // namespace garst::search
