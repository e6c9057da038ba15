// `garst compare`: every solver on every instance, side by side in one process, so that ratios
// between solvers are fair on a noisy machine.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "garst/mission/simulator.hpp"
#include "garst/model/generator.hpp"
#include "garst/solvers/solver.hpp"
#include "garst/study/distribute.hpp"

namespace garst {

// An instance given by the caller (e.g. read from a file by the CLI), with the name it is
// reported under.
struct NamedScenario {
  std::string name;
  ScenarioSpec spec;
};

struct CompareResult;

struct CompareOptions {
  GeneratorOptions generator;             // used when `scenarios` is empty
  std::optional<DynamicOptions> dynamic;  // generated instances are dynamic missions
  int instances = 30;
  std::uint64_t seed = 1;
  std::vector<std::string> solvers;
  std::map<std::string, OptionMap> solver_options;  // by solver name; a solver not named: defaults
  std::vector<NamedScenario> scenarios;  // solved in this order instead of generated instances
  SolveOptions
      solve;  // time limit, threads, evaluation options for each solve; its interrupt
              // also stops the study (DistributeOptions::interrupt, docs/cli.md#interrupts)
  // Run every scenario as a mission (docs/dynamic.md) with this re-plan policy, `solve`'s budget
  // for each plan; every run then reports the clairvoyant plan's metrics too.
  std::optional<mission::ReplanPolicy> online;
  std::function<void(const std::string&)> progress;  // "compare: 3/12 runs done"
  // The result over the runs finished so far, now and then while the study goes on (output
  // process only; DistributeOptions::checkpoint): what to keep should the process be killed.
  std::function<void(const CompareResult& so_far)> checkpoint;
};

struct CompareRun {
  int instance = 0;
  std::string solver;
  std::uint64_t seed = 0;
  bool ran = false;     // false when the solver refused the instance (e.g. too large for exact)
  std::string refusal;  // its message
  Metrics metrics;
  std::optional<Metrics> clairvoyant;  // online runs: the plan that knew every event
  double runtime_s = 0;                // wall clock
  double cpu_s = 0;    // process CPU time (std::clock) of the solve: robust to a loaded machine
                       // with --threads 1; with more threads it sums them
  Routes routes;       // the plan returned
  SolveReport report;  // the solver's own report (e.g. exact's proof, memetic's moves)
  Objective objective() const {
    return {metrics.unserved_weight, metrics.infeasible, metrics.total_quench_time_s};
  }
  bool proven_optimal() const { return report.proven_optimal.value_or(false); }
};

// Gap of a run to the best known objective of its instance: the relative excess of total
// quench time, in %, defined only when the run leaves as much unserved (weight: as many fires,
// with every priority 1) as the best known.
struct CompareRow {
  std::string solver;
  int ran = 0, successes = 0;
  double mean_infeasible = 0, mean_quench_s = 0;
  int gap_defined = 0;      // instances where the run matched the best infeasible count
  double mean_gap_pct = 0;  // over those
  int best_hits = 0;        // instances where it equals the best known (to 1e-9 relative)
  double median_runtime_s = 0;
  double median_cpu_s = 0;
  // Online studies: the same figures for the clairvoyant plans of the same runs.
  struct Clairvoyant {
    int successes = 0;
    double mean_infeasible = 0, mean_quench_s = 0;
  };
  std::optional<Clairvoyant> clairvoyant;
};

struct CompareResult {
  std::vector<std::string> instance_names;
  std::vector<Objective> best_known;  // per instance
  std::vector<bool> best_proven;      // per instance: best_known is a proven optimum
  std::vector<CompareRun> runs;       // instance-major, solver order as given
  std::vector<CompareRow> rows;       // one per solver
  // Set when a run threw: `runs`, `best_known` and `rows` then cover the runs that finished.
  std::optional<StudyFailure> failure;
  // The most instances this process held built at once: instances are built when their first
  // run starts here and dropped when none of their runs is left here (docs/limits.md), so this
  // stays at the runs in progress (1 per process), whatever the number of instances.
  int instances_held_at_most = 0;
};

CompareResult run_comparison(const CompareOptions& options);

double gap_pct(const Objective& run, const Objective& best);  // NaN when undefined

}  // namespace garst
