// `garst montecarlo`: the paper's Monte-Carlo protocol (Section V). For each number of fires n,
// fixed fire locations; each run draws new UAV starts and new initial radii in [5, 15] m.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "garst/mission/simulator.hpp"
#include "garst/model/generator.hpp"
#include "garst/solvers/solver.hpp"
#include "garst/study/distribute.hpp"

namespace garst {

struct MonteCarloResult;

struct MonteCarloOptions {
  std::vector<int> fires = {15, 20, 25};
  GeneratorOptions generator;  // uavs, area, rates (fires is taken from `fires`)
  // Dynamic missions: every run draws a whole new dynamic scenario from its scenario seed (its
  // spot fires depend on the fires present, so the paper's fixed layout does not carry over).
  std::optional<DynamicOptions> dynamic;
  // Run every scenario as a mission with this re-plan policy (`solve` then gives each plan's
  // budget); every run also reports the clairvoyant plan's metrics.
  std::optional<mission::ReplanPolicy> online;
  int runs = 100;
  std::uint64_t seed = 1;
  std::string solver = "garst";
  OptionMap solver_options;  // over the solver's defaults
  int threads = 1;     // runs spread over threads (per process under MPI); the result does not
                       // depend on it
  SolveOptions solve;  // per-run options (its threads stay 1 inside a run); its interrupt also
                       // stops the study (DistributeOptions::interrupt, docs/cli.md#interrupts)
  // Runs done so far, called from the worker that ended a run (one call at a time; under MPI on
  // rank 0 only).
  std::function<void(int done, int total)> progress;
  // The result over the runs finished so far, now and then while the study goes on (output
  // process only; DistributeOptions::checkpoint): what to keep should the process be killed.
  std::function<void(const MonteCarloResult& so_far)> checkpoint;
};

struct MonteCarloRun {
  int fires = 0, run = 0;
  std::uint64_t layout_seed = 0, scenario_seed = 0, solver_seed = 0;
  Metrics metrics;
  SolveReport report;  // the solver's report (garst: initial and final population records)
  std::optional<Metrics> clairvoyant;  // online runs
};

// The paper's Table I for one n: J (in minutes) of the best and mean chromosome of run 0's
// initial and final populations, and how many of their chromosomes are feasible.
struct TableOneRow {
  double J0_best_min = 0, J0_mean_min = 0, JN_best_min = 0, JN_mean_min = 0;
  int initial_feasible = 0, final_feasible = 0;
  friend bool operator==(const TableOneRow&, const TableOneRow&) = default;
};

// One row per n, like the paper's Table II; means over all runs (a failed run's quench and
// completion times cover its served fires only).
struct MonteCarloRow {
  int fires = 0, uavs = 0, runs = 0;
  double success_rate = 0;  // %
  double mean_completion_min = 0, mean_quench_min = 0, mean_fer = 0, mean_infeasible = 0;
  std::optional<TableOneRow> table1;  // run 0's, when the solver reports its populations
  // Online studies: the same means for the clairvoyant plans of the same runs.
  struct Clairvoyant {
    double success_rate = 0, mean_quench_min = 0, mean_infeasible = 0;
  };
  std::optional<Clairvoyant> clairvoyant;
};

struct MonteCarloResult {
  std::vector<MonteCarloRow> rows;
  std::vector<MonteCarloRun> runs;    // n-major, run order
  std::vector<ScenarioSpec> layouts;  // the fixed fire locations per n (radii of run 0 aside)
  // Set when a run threw: `runs` and `rows` then hold only the runs that finished.
  std::optional<StudyFailure> failure;
};

MonteCarloResult run_montecarlo(const MonteCarloOptions& options);

// The scenario of one run, from its seeds: redo any run alone.
ScenarioSpec montecarlo_scenario(const MonteCarloOptions& options, int fires,
                                 std::uint64_t layout_seed, std::uint64_t scenario_seed);

}  // namespace garst
