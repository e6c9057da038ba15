// The cheapest insertion of a fire into a plan: the `--replan insert` baseline of a mission, and
// the warm start of every re-plan (docs/dynamic.md#warm-start).
#pragma once

#include "garst/model/scenario.hpp"
#include "garst/schedule/evaluator.hpp"

namespace garst::mission {

// Puts `fire` (in no route yet) where the plan's objective (unserved priority first, then total
// quench time) becomes least, over every UAV and position, scored by the evaluator; ties go to
// the lower UAV, then the earlier position. Leaves the plan as it is when no place serves the
// fire without costing another one. Returns whether it inserted.
bool insert_cheapest(const Scenario& scenario, Routes& routes, int fire);

}  // namespace garst::mission
