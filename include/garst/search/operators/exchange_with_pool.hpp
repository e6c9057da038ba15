// Unserved fire v takes routed fire u's place; u becomes unserved.
#pragma once

#include "garst/search/operator.hpp"

namespace garst::search {

class ExchangeWithPool final : public Operator {
 public:
  const char* name() const override { return "exchange_with_pool"; }
  bool handles(Relation r) const override { return r == Relation::v_unserved; }
  std::optional<Move> evaluate(SearchPlan& plan, int u, int v) const override;
};

}  // namespace garst::search
