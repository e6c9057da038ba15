// Solving with water and batteries (docs/model.md#water-and-batteries). Every solver plans the
// fires as it always has, on the scenario without its supplies; its plan is then made flyable:
// the refill rule puts stops in (schedule/supplies.hpp), and memetic goes on with stop moves
// (search/stop_moves.hpp). exact plans its stops itself (docs/exact.md#tanks-batteries-and-stops);
// crews are refused: they are not modelled with tanks, batteries or stops yet. A scenario
// without supplies goes straight to the solver.
#pragma once

#include <memory>

#include "garst/solvers/solver.hpp"

namespace garst {

// `solver`, made to plan stops when a scenario has supplies. `searches_stops`: stop moves after
// the refill rule (memetic); `plans_stops`: the solver plans stops itself and gets the scenario
// as it is (exact); `crews`: it was asked to plan crews.
std::unique_ptr<Solver> with_supplies(std::unique_ptr<Solver> solver, bool searches_stops,
                                      bool plans_stops, bool crews);

// Drops each visit to a fire the plan never puts out (it runs dry and nobody comes back in
// time), then each stop, unless that makes the plan worse; a stop between two visits of one
// fire stays. Every solver's plan with supplies goes through it.
void drop_wasted_items(const Scenario& s, Routes& routes, InfeasiblePolicy policy);

// The scenario without its tanks, batteries and refill points: UAVs at their starts.
ScenarioSpec without_supplies(ScenarioSpec spec);

}  // namespace garst
