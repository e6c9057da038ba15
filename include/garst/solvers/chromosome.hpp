// The paper's two-part chromosome (docs/garst-ga.md): a permutation of the fires (a giant tour),
// then one count per UAV telling how many consecutive fires of the tour it takes.
#pragma once

#include <vector>

#include "garst/schedule/evaluator.hpp"

namespace garst {

struct Chromosome {
  std::vector<int> order;   // permutation of 0..n-1
  std::vector<int> counts;  // one per UAV, summing to n

  friend bool operator==(const Chromosome&, const Chromosome&) = default;
};

Routes to_routes(const Chromosome& c);

// Routes that may leave fires out become a chromosome: the left-out fires are appended to the
// last route (under the skip policy appending never makes the objective worse: they were
// infeasible anyway, and they come after every other task of that route). Then, when n ≥ m,
// every count is made ≥ 1 (the paper's rule) by moving the last fire of the longest route to
// each empty one — that step CAN make the objective worse (the moved fire may be missed).
Chromosome to_chromosome(const Routes& routes, int num_fires);

// A permutation of all fires and counts summing to n (each ≥ 1 when n ≥ m, if `counts_positive`).
bool is_valid(const Chromosome& c, int num_fires, int num_uavs, bool counts_positive);

}  // namespace garst
