// The plan under local search, as the operators (search/operator.hpp) see it: the routes, where
// each fire is, one RouteCache per route, and the scoring and applying of a move. A move is
// the routes it produces (at most two change); operators build them in the candidate buffers
// and score() re-simulates them incrementally with RouteCache.
//
// Cost: the CostEvaluator's (search/cost_evaluator.hpp) over the plan's totals, pool included:
// total quench + penalty · (unserved priority), or the lexicographic objective of evaluator.hpp.
// Fires in no route (or skipped under the skip policy, after strip_skipped()) are in the pool.
//
// Change stamps: every applied move (and every route strip_skipped() changes) raises version()
// and stamps the routes it changed, and the pool when a fire entered or left it. A move's
// score depends only on the routes it changes, the pool membership of the fires it moves and
// the cost evaluator, so a (fire, neighbour) pair whose containers were not stamped since it was
// last tried without success would be rejected again (LocalSearch skips it).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "garst/schedule/evaluator.hpp"
#include "garst/search/cost_evaluator.hpp"
#include "garst/search/route_cache.hpp"

namespace garst::search {

struct Place {
  int route = -1, pos = -1;  // route -1: in the pool
};

// A scored move: route r1 becomes candidate(0) and, if r2 >= 0, route r2 becomes candidate(1);
// the weight of the pool's fires grows by pool_change (model/scenario.hpp).
struct Move {
  int r1 = -1, r2 = -1;
  std::int64_t pool_change = 0;
  RouteResult after1, after2;       // the new routes, as evaluate_route() gives them
  std::int64_t delta_unserved = 0;  // change of the plan's unserved weight (pool included)
  double delta_quench = 0;          // change of the plan's total quench
};

class SearchPlan {
 public:
  SearchPlan(const Scenario& s, InfeasiblePolicy policy) : s_(&s), policy_(policy) {}

  void load(const Routes& routes, const CostEvaluator& cost);
  // Under the skip policy, moves skipped fires to the pool (no change of cost: a skipped task
  // changes nothing after it). Does nothing under the visit policy.
  void strip_skipped();

  const Scenario& scenario() const { return *s_; }
  const Routes& routes() const { return routes_; }
  const std::vector<int>& route(int r) const { return routes_[r]; }
  int num_routes() const { return static_cast<int>(routes_.size()); }
  Place where(int fire) const { return where_[fire]; }
  const CostEvaluator& cost() const { return cost_; }

  // The routes of the move being built: candidate(0) for r1, candidate(1) for r2.
  std::vector<int>& candidate(int i) { return cand_[i]; }

  // Scores replacing route r1 by candidate(0) (and r2 by candidate(1) when r2 >= 0) with the
  // pool's weight growing by `pool_change` (−weight(f) when fire f leaves the pool): the move if it
  // improves the penalised cost by more than a relative margin of 1e-9 (so rounding noise cannot
  // cycle), nullopt otherwise (the routes are re-simulated only as far as needed to prove that).
  std::optional<Move> score(int r1, int r2, std::int64_t pool_change);
  // Applies a move that score() just returned (the candidate buffers still hold its routes).
  void apply(const Move& move);

  std::uint64_t moves_evaluated() const { return moves_evaluated_; }

  // Change stamps (see the file comment). A container is a route index or pool().
  int pool() const { return num_routes(); }
  int container_of(int fire) const { return where_[fire].route < 0 ? pool() : where_[fire].route; }
  std::int64_t version() const { return version_; }
  std::int64_t modified_at(int container) const { return modified_[container]; }

 private:
  void refresh_route(int r);
  int first_change(int r, const std::vector<int>& candidate) const;
  void replace_route(int r, std::vector<int>& candidate);

  const Scenario* s_;
  InfeasiblePolicy policy_;
  CostEvaluator cost_ = CostEvaluator::lexicographic();
  Routes routes_;
  std::vector<RouteCache> caches_;
  std::vector<Place> where_;
  std::vector<int> cand_[2];
  std::uint64_t moves_evaluated_ = 0;
  std::int64_t version_ = 0;
  std::vector<std::int64_t> modified_;
};

}  // namespace garst::search
