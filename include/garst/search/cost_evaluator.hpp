// The cost the local search minimises, with every penalty weight in one place. A route's or a
// plan's cost is its total quench time plus a penalty per infeasible fire (unserved: in no
// route, or skipped under the skip policy). A finite penalty lets the search pass through plans
// with more unserved fires (memetic adapts it: docs/memetic.md#infeasibility-and-the-adaptive-
// penalty); an infinite one is the lexicographic objective of schedule/evaluator.hpp (fewest
// infeasible fires, then least quench time). A later penalty (tank excess, endurance excess) is
// one more term of CostTerms and one more weight here; the route cache and the plan under
// search compare costs only through CostEvaluator, so they follow.
#pragma once

#include <cmath>

#include "garst/schedule/evaluator.hpp"

namespace garst::search {

// The totals a cost weighs, over a route, a part of one or a plan (or a limit on them).
struct CostTerms {
  std::int64_t unserved = 0;  // the weight of the fires not served (model/scenario.hpp)
  double quench = 0;          // s, the served fires' total quench time
};
inline CostTerms cost_terms(const RouteResult& r) { return {r.unserved_weight, r.total_quench}; }

class CostEvaluator {
 public:
  // `infeasible_penalty`: seconds of quench time one unserved fire of priority 1 weighs (≥ 0;
  // a fire of priority p weighs p times as much); infinite, the lexicographic objective.
  constexpr explicit CostEvaluator(double infeasible_penalty)
      : infeasible_penalty_(infeasible_penalty) {}
  static constexpr CostEvaluator lexicographic() { return CostEvaluator(INFINITY); }

  double infeasible_penalty() const { return infeasible_penalty_; }
  bool is_lexicographic() const { return std::isinf(infeasible_penalty_); }

  // The penalised cost, quench + penalty · unserved priority. Lexicographic, a number only when
  // every fire is served (+inf otherwise): order costs with at_least(), which compares the
  // pairs. (With every priority 1 the unserved priority is the infeasible count, exactly.)
  double cost(const CostTerms& t) const {
    if (is_lexicographic()) return t.unserved == 0 ? t.quench : INFINITY;
    return t.quench + infeasible_penalty_ * weight_as_priority(t.unserved);
  }

  // Whether `a` costs at least as much as `b`: the route cache's pruning test and, through it,
  // the plan's acceptance of a move. Lexicographic: more unserved weight, or as much and at
  // least as much quench time.
  bool at_least(const CostTerms& a, const CostTerms& b) const {
    if (is_lexicographic())
      return a.unserved > b.unserved || (a.unserved == b.unserved && a.quench >= b.quench);
    return cost(a) >= cost(b);
  }

 private:
  double infeasible_penalty_;
};

}  // namespace garst::search
