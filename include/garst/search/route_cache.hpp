// Incremental evaluation of one route for the local search. A move changes a route from some
// position k on; the cost of a task depends on everything before it in the route, so the move
// is scored by re-simulating only from k, starting from the cached state before position k.
// The steps are the evaluator's own advance(), taken in the same order, so every value here is
// bit-for-bit what evaluate_route() returns for the changed route (tests/search check this).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "garst/schedule/evaluator.hpp"
#include "garst/search/cost_evaluator.hpp"

namespace garst::search {

// An upper limit on a route's cost for pruning: the totals `at`, in the order of `cost`
// (search/cost_evaluator.hpp). Costs only grow along a route (quench times are
// ≥ 0, infeasible counts only rise), so a partial cost at or above the limit proves the final
// one is too.
struct CostLimit {
  CostTerms at;
  CostEvaluator cost = CostEvaluator::lexicographic();
  bool reached_by(const RouteResult& partial) const {
    return cost.at_least(cost_terms(partial), at);
  }
};

class RouteCache {
 public:
  void rebuild(const Scenario& s, int uav, std::span<const int> route, InfeasiblePolicy policy);

  int size() const { return static_cast<int>(states_.size()) - 1; }
  // Before position k, k in [0, size()]: the totals of tasks [0, k).
  RouteResult result_before(int k) const { return prefix_[k]; }
  // The whole route, as evaluate_route() gives it.
  RouteResult total() const { return prefix_.back(); }

  // The result of the route whose tasks [0, k) are this route's and whose tasks from k on are
  // `tail` (positions [k, size()) are replaced).
  RouteResult with_tail(const Scenario& s, int k, std::span<const int> tail) const;
  // The same, but nullopt as soon as the partial cost reaches `limit` (then the full cost is
  // at or above it too).
  std::optional<RouteResult> with_tail(const Scenario& s, int k, std::span<const int> tail,
                                       const CostLimit& limit) const;

 private:
  int uav_ = 0;
  InfeasiblePolicy policy_ = InfeasiblePolicy::skip;
  std::vector<RouteState> states_{RouteState{}};
  std::vector<RouteResult> prefix_{RouteResult{}};
};

}  // namespace garst::search
