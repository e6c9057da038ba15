// Ejection chains aimed at the first objective, the number of unserved fires (memetic's repair
// for tight deadlines, docs/memetic.md#ejection-chains-for-the-count).
//
// On tight deadlines, serving one more fire often means putting it where it pushes another fire
// past its deadline, moving that one to where it pushes out a third, and so on, until the last
// one fits without pushing any out. Every link of such a chain but the last leaves the count as
// it was and usually adds much quench time (the fires that end routes are quenched close to
// their deadlines, when they are large), so a descent that accepts only improving moves, with a
// finite penalty or the lexicographic objective, never takes the first link.
#pragma once

#include <cstdint>

#include "garst/schedule/evaluator.hpp"
#include "garst/search/neighbours.hpp"
#include "garst/util/random.hpp"

namespace garst {

struct EjectionChainParams {
  int depth = 6;      // fires placed by one chain, the unserved fire it starts from included
  int branching = 3;  // links followed from each fire (those adding least quench time first)
  std::int64_t max_insertions = 20000;  // insertions tried per call, over all chains: bounds the
                                        // work on large plans with many unserved fires
};

// Applies chains to `routes` while one succeeds: each serves one more fire (its quench time may
// grow by any amount). A chain starts from an unserved fire (in the order `rng` shuffles
// them); each link inserts the fire it carries before or after one of its granular neighbours
// or at the front of one of its nearest UAVs' routes, pushing out at most one fire not moved by
// the chain yet, which the next link carries. Returns the number of fires it made served. Under
// the visit policy it does nothing (a late task there still takes the UAV's time).
int serve_more_by_chains(const Scenario& s, const search::Neighbours& neighbours, Routes& routes,
                         InfeasiblePolicy policy, Rng& rng, const EjectionChainParams& params);

}  // namespace garst
