// The genetic operators of the paper's GA (§IV, docs/garst-ga.md) on the two-part chromosome,
// exposed so they can be tested on their own and reused by other population-based solvers.
// Every operator draws its random numbers from the one Rng it is given and returns a valid
// chromosome (is_valid with counts_positive) for valid inputs.
#pragma once

#include <span>
#include <utility>

#include "garst/model/scenario.hpp"
#include "garst/schedule/evaluator.hpp"
#include "garst/solvers/chromosome.hpp"
#include "garst/util/random.hpp"

namespace garst::ga {

// Least count a UAV may take: 1 when there are at least as many fires as UAVs (the paper keeps
// every count positive), else 0 (some UAVs must stay idle).
int min_count(int num_fires, int num_uavs);

// A uniformly random permutation of 0..n-1 and a uniformly random composition of n into m parts
// of at least min_count(n, m): m-1 distinct cut points among the n-1 gaps of 1..n when counts are
// positive, else stars and bars (m-1 bars among n+m-1 slots).
Chromosome random_chromosome(int num_fires, int num_uavs, Rng& rng);

// Makes `counts` sum to `total` with every count >= min_count(total, counts.size()): raises any
// count below the minimum, then adds one at a time at a uniformly random position while the sum
// is short, and removes one at a time at a uniformly random position still above the minimum
// while it is over.
void repair_counts(std::vector<int>& counts, int total, Rng& rng);

// Single-point crossover with repair on each part; both children share the cuts.
//  order:  a cut c uniform in [1, n-1] (c = n when n < 2); child 1 = a.order[0, c) followed by
//          the fires it misses in b's order, child 2 symmetrically (the classic one-point
//          crossover for permutations, which keeps a's sub-routes before the cut).
//  counts: a cut d uniform in [1, m-1] (d = m when m < 2); child 1 = a.counts[0, d) followed by
//          b.counts[d, m), child 2 symmetrically, each then repaired with repair_counts.
std::pair<Chromosome, Chromosome> crossover(const Chromosome& a, const Chromosome& b, Rng& rng);

// The task the paper's mutation aims at: the infeasible task with the largest lateness
// (arrival − deadline), or, when every task is feasible, the one with the least slack
// (deadline − arrival). Ties go to the earlier position in the order.
struct MutationTarget {
  int position = -1;  // index into order
  int uav = -1;       // the UAV whose route holds it
};
MutationTarget mutation_target(const Scenario& s, const Chromosome& c, InfeasiblePolicy policy);

// Swap mutation on both parts aimed at `target`: the target gene is swapped with a uniformly
// random gene at an earlier position (a random other gene when it is first), so the fire is
// reached sooner; the count of the UAV that held it is swapped with the count of a uniformly
// random other UAV. A part with fewer than two genes is left as it is.
void swap_mutation(Chromosome& c, MutationTarget target, Rng& rng);

}  // namespace garst::ga
