// Solving with water and batteries (docs/model.md#water-and-batteries). Every solver plans the
// fires as it always has, on the scenario without its supplies; its plan is then made flyable:
// the refill rule puts stops in (schedule/supplies.hpp), and memetic goes on with stop moves
// (search/stop_moves.hpp). exact refuses, crews are refused: neither is modelled with tanks,
// batteries or stops yet. A scenario without supplies goes straight to the solver.
#pragma once

#include <memory>

#include "garst/solvers/solver.hpp"

namespace garst {

// `solver`, made to plan stops when a scenario has supplies. `searches_stops`: stop moves after
// the refill rule (memetic); `proves`: the solver proves optima, which it cannot do here (exact);
// `crews`: it was asked to plan crews.
std::unique_ptr<Solver> with_supplies(std::unique_ptr<Solver> solver, bool searches_stops,
                                      bool proves, bool crews);

// The scenario without its tanks, batteries and refill points: UAVs at their starts.
ScenarioSpec without_supplies(ScenarioSpec spec);

}  // namespace garst
