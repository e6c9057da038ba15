// The one small interface every solver implements: it proposes routes; the evaluator alone
// turns them into a schedule and metrics.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "garst/model/scenario.hpp"
#include "garst/schedule/evaluator.hpp"
#include "garst/solvers/options.hpp"
#include "garst/util/random.hpp"

namespace garst {

struct SolveOptions {
  double time_limit_s = INFINITY;  // wall-clock budget; solvers return their best so far
  int threads = 1;                 // results must not depend on it
  EvaluationOptions evaluation;
  // Progress lines for stderr on long runs; may be empty.
  std::function<void(const std::string&)> progress;
};

// One generation of a population-based solver (the solution file's "history").
struct GenerationRecord {
  int generation = 0;
  double best_J = 0, mean_J = 0;
  int feasible = 0;  // chromosomes with no infeasible task
  int population = 0;
  friend bool operator==(const GenerationRecord&, const GenerationRecord&) = default;
};

// The facts about a run that any solver may report, typed so that studies and benchmarks read
// them by name with the compiler's help. A fact a solver does not have stays unset. The solution
// file's "info" holds these under the same names, then `extra`.
struct SolveReport {
  bool stopped_by_time_limit = false;          // the clock cut the run; the plan is the best so far
  std::optional<bool> proven_optimal;          // solvers that can prove optimality say if they did
  std::optional<std::int64_t> iterations;      // the solver's own unit of search (see its doc)
  std::optional<std::int64_t> evaluations;     // plans scored by the evaluator
  std::optional<GenerationRecord> initial_population, final_population;
  nlohmann::json extra = nlohmann::json::object();  // solver-specific facts only
  friend bool operator==(const SolveReport&, const SolveReport&) = default;
};

struct SolveResult {
  Routes routes;
  std::vector<GenerationRecord> history;  // population solvers: one record per generation
  SolveReport report;
};

class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;
  // `rng` is the run's one random generator: a solver draws every random number from it.
  virtual SolveResult solve(const Scenario& scenario, Rng& rng, const SolveOptions& options) const = 0;
};

// The registry: the solvers `garst solve --solver` knows, each with the options it takes.
struct SolverInfo {
  std::string name;
  std::string summary;
  std::vector<OptionInfo> options;
};
std::vector<SolverInfo> solver_catalogue();
std::vector<std::string> solver_names();
// The solver `name` with `options` set over its defaults. Throws InputError naming an unknown
// solver, an option it does not take, or a value out of range.
std::unique_ptr<Solver> make_solver(std::string_view name, const OptionMap& options = {});

}  // namespace garst
