// Local search on complete plans: first-improvement descent over granular neighbourhoods. For
// each fire u (in random order) and each of its neighbours, the operators of
// search/operator.hpp are tried in their registered order; each move is scored incrementally
// (search/search_plan.hpp, re-simulating only from the first changed task).
//
// Cost during the search: the CostEvaluator's (search/cost_evaluator.hpp), total quench +
// penalty · (infeasible fires), with an adaptive penalty set by the memetic solver (a finite
// penalty lets the search pass through plans with more unserved fires; an infinite one is the
// lexicographic objective of evaluator.hpp).
// Fires that are unserved (in no route, or skipped under the skip policy) live in a pool and
// are offered for insertion next to their neighbours.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "garst/search/cost_evaluator.hpp"
#include "garst/search/neighbours.hpp"
#include "garst/search/operator.hpp"
#include "garst/search/search_plan.hpp"
#include "garst/util/random.hpp"
#include "garst/util/stopwatch.hpp"

namespace garst::search {

struct LocalSearchOptions {
  // Skip a (fire u, target) pair when neither u's route (or the pool) nor the target's changed
  // since u was last tried and no move was found then: the same routes would give the same
  // rejections (as in HGS and PyVRP). Off only to check that it changes nothing.
  bool skip_unchanged = true;
};

class LocalSearch {
 public:
  LocalSearch(const Scenario& s, const Neighbours& neighbours, InfeasiblePolicy policy,
              LocalSearchOptions options = {});

  // Improves `routes` in place until no move improves, `max_passes` passes are done or `clock`
  // (if given) expires; each applied move improves, so stopping anywhere leaves a plan no worse.
  // Under the skip policy the result has no skipped fire in any route (they are in the pool).
  void run(Routes& routes, Rng& rng, const CostEvaluator& cost, const Stopwatch* clock = nullptr,
           int max_passes = 1000);

  std::uint64_t moves_evaluated() const { return plan_.moves_evaluated(); }

 private:
  bool improve_fire(int u);
  bool apply_first(const std::vector<const Operator*>& ops, int u, int target);

  const Scenario* s_;
  const Neighbours* neighbours_;
  LocalSearchOptions options_;
  std::vector<std::unique_ptr<Operator>> operators_;
  // by_relation_[r]: the operators that handle relation r, in registered order
  std::array<std::vector<const Operator*>, kRelations> by_relation_;
  SearchPlan plan_;
  std::vector<std::int64_t> last_tested_;  // plan version when each fire was last tried
};

}  // namespace garst::search
