// What a solver reports about its run beside the plan, typed (docs/formats.md#solution). It
// lives beside the schedule and the history, below the solvers, so that io, plot and the studies
// read it without depending on any solver.
#pragma once

#include <cstdint>
#include <optional>

#include <nlohmann/json.hpp>

#include "garst/schedule/history.hpp"

namespace garst {

// The facts about a run that any solver may report, typed so that studies and benchmarks read
// them by name with the compiler's help. A fact a solver does not have stays unset. The solution
// file's "info" holds these under the same names, then `extra`.
struct SolveReport {
  bool stopped_by_time_limit = false;       // the clock cut the run; the plan is the best so far
  std::optional<bool> proven_optimal;       // solvers that can prove optimality say if they did
  std::optional<std::int64_t> iterations;   // the solver's own unit of search (see its doc)
  std::optional<std::int64_t> evaluations;  // plans scored by the evaluator
  std::optional<GenerationRecord> initial_population, final_population;
  nlohmann::json extra = nlohmann::json::object();  // solver-specific facts only
  // SolveOptions::evaluation_limit cut the run (its unit: `evaluations`, see the solver's doc)
  bool stopped_by_evaluation_limit = false;
  // SolveOptions::interrupt stopped the run (Ctrl-C); the plan is the best so far. A run cut by
  // an interrupt is not also `stopped_by_time_limit`.
  bool interrupted = false;
  friend bool operator==(const SolveReport&, const SolveReport&) = default;
};

}  // namespace garst
