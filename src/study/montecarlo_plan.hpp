// A Monte-Carlo study as a list of runs, each redoable alone from its seeds: what montecarlo and
// calibrate (many studies' runs in one list) hand to distribute_runs.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "garst/study/montecarlo.hpp"

namespace garst::detail {

struct MonteCarloRunPlan {
  int fires = 0, run = 0, layout = 0;
  std::uint64_t layout_seed = 0, scenario_seed = 0, solver_seed = 0;
};

struct MonteCarloPlan {
  std::vector<ScenarioSpec> layouts;    // the fixed fire locations per n
  std::vector<MonteCarloRunPlan> runs;  // n-major, run order
};

MonteCarloPlan plan_montecarlo(const MonteCarloOptions& options);
MonteCarloRun execute_montecarlo_run(const MonteCarloOptions& options, const MonteCarloPlan& plan,
                                     int k);
// "fires 10, run 3 (layout seed .., scenario seed .., solver seed ..), solver garst"
std::string describe_montecarlo_run(const MonteCarloOptions& options, const MonteCarloRunPlan& p);
// The result from the runs that finished (all of them unless the study failed), in plan order.
MonteCarloResult assemble_montecarlo(const MonteCarloOptions& options, MonteCarloPlan plan,
                                     std::vector<MonteCarloRun> finished);

}  // namespace garst::detail
