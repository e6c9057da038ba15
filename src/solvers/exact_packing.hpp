// Solver "exact", step 3 as an integer program (docs/exact.md#method): choose at most one of
// each UAV's feasible sets (columns from step 1's label DP), the chosen sets disjoint, with the
// most fires served, then the least total quench time. Solved with COIN-OR CLP (the LP by
// column generation over the given columns) and CBC (branch and bound over the columns that
// reduced-cost fixing keeps). Internal to the solver; built only with CBC (GARST_HAVE_CBC).
#pragma once

#include <cstdint>
#include <vector>

namespace garst::exact_detail {

// One UAV's columns: every non-empty set it can serve (bit masks of fires) with f_i(set).
struct PackingColumns {
  const std::vector<std::uint32_t>* masks = nullptr;
  const std::vector<double>* costs = nullptr;
};

// A plan: one set per UAV (0 = serves nothing), with its served count and summed cost.
struct PackingPlan {
  int served = 0;           // fires served
  std::int64_t weight = 0;  // their weight in the units of solve_packing
  double cost = 0;
  std::vector<std::uint32_t> sets;
};

struct PackingStats {
  int lp_rounds = 0;             // column-generation rounds over both stages
  std::int64_t mip_columns = 0;  // columns handed to CBC, summed over its runs
  int mip_runs = 0;              // CBC runs (0 when the LP bound alone proved the incumbent)
};

// True when garst was built with CBC/CLP (else exact combines with its dense tables).
bool packing_available();

// The lexicographic optimum over the columns (most weight served, then least cost), given a
// valid `incumbent` (its sets must be columns of their UAVs, or 0). `units`: per fire, its
// weight in whole units (all 1 when every priority is 1: the count). Returns the incumbent itself
// when nothing beats it by more than the tolerance of docs/exact.md#what-proven-means. Throws
// std::logic_error when built without CBC or when the LP/MIP solver reports a failure.
PackingPlan solve_packing(const std::vector<PackingColumns>& uavs,
                          const std::vector<std::int64_t>& units, const PackingPlan& incumbent,
                          PackingStats& stats);

}  // namespace garst::exact_detail
