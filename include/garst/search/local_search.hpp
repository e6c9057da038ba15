// Local search on complete plans: first-improvement descent over granular neighbourhoods, every
// move scored incrementally with RouteCache (re-simulating only from the first changed task).
//
// Cost during the search: total quench + penalty · (infeasible fires), with an adaptive
// penalty set by the memetic solver (a finite penalty lets the search pass through plans with
// more unserved fires; an infinite one is the lexicographic objective of evaluator.hpp).
// Fires that are unserved (in no route, or skipped under the skip policy) live in a pool and
// are offered for insertion next to their neighbours.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "garst/schedule/evaluator.hpp"
#include "garst/search/neighbours.hpp"
#include "garst/search/route_cache.hpp"
#include "garst/util/random.hpp"
#include "garst/util/stopwatch.hpp"

namespace garst::search {

class LocalSearch {
 public:
  LocalSearch(const Scenario& s, const Neighbours& neighbours, InfeasiblePolicy policy);

  // Improves `routes` in place until no move improves, `max_passes` passes are done or `clock`
  // (if given) expires; each applied move improves, so stopping anywhere leaves a plan no worse.
  // Under the skip policy the result has no skipped fire in any route (they are in the pool).
  void run(Routes& routes, Rng& rng, double penalty, const Stopwatch* clock = nullptr, int max_passes = 1000);

  std::uint64_t moves_evaluated() const { return moves_evaluated_; }

 private:
  struct Place {
    int route = -1, pos = -1;  // route -1: in the pool
  };

  void load(const Routes& routes);
  void refresh_route(int r);
  void strip_skipped();
  bool improve_fire(int u);
  bool try_pair(int u, int v);
  bool try_front(int u, int r);
  bool try_intra(int u, int v);
  bool try_inter(int u, int v);
  bool try_insert(int u, int v);

  // Scores replacing route r1 by cand_[0] (and r2 by cand_[1] when r2 >= 0); `pool_change` is
  // the change in the pool size. Applies the move and returns true when it improves the
  // penalised cost by more than a relative margin of 1e-9 (so rounding noise cannot cycle).
  bool consider(int r1, int r2, int pool_change);
  int first_change(int r, const std::vector<int>& candidate) const;
  void apply_route(int r, std::vector<int>& candidate);

  const Scenario* s_;
  const Neighbours* neighbours_;
  InfeasiblePolicy policy_;
  double penalty_ = 0;
  Routes routes_;
  std::vector<RouteCache> caches_;
  std::vector<Place> where_;
  std::vector<int> cand_[2];
  std::uint64_t moves_evaluated_ = 0;
};

}  // namespace garst::search
