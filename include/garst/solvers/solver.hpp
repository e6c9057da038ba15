// The one small interface every solver implements: it proposes routes; the evaluator alone
// turns them into a schedule and metrics.
#pragma once

#include <atomic>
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
#include "garst/schedule/history.hpp"
#include "garst/schedule/report.hpp"
#include "garst/solvers/options.hpp"
#include "garst/util/random.hpp"
#include "garst/util/stopwatch.hpp"

namespace garst {

struct PlanBound;  // garst/solvers/bound.hpp

struct SolveOptions {
  double time_limit_s = INFINITY;  // wall-clock budget; solvers return their best so far
  int threads = 1;                 // results must not depend on it
  EvaluationOptions evaluation;
  // Progress lines for stderr on long runs; may be empty.
  std::function<void(const std::string&)> progress;
  // A plan to start from (a warm start, docs/dynamic.md#warm-start), valid for the scenario
  // (validate_routes): a searching solver takes it into its first population or as its
  // incumbent, and never returns a plan worse than it. Empty = a cold start.
  std::optional<Routes> initial_routes;
  // A work budget that does not depend on the machine: stop once this many plans have been
  // evaluated (0 = no such limit). Unlike the clock it gives the same result on every run.
  std::int64_t evaluation_limit = 0;
  // When set and raised (by another thread), every solver stops as at the time limit and returns
  // its best plan so far, marked `interrupted` (docs/cli.md#interrupts). Not owned.
  const std::atomic<bool>* interrupt = nullptr;
  // When set, progress lines give the best plan's gap to this bound (docs/bound.md), as the
  // certificate of the finished plan will. Not owned.
  const PlanBound* bound = nullptr;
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
  virtual SolveResult solve(const Scenario& scenario, Rng& rng,
                            const SolveOptions& options) const = 0;
  // Whether `solve` gives it the default budget when the user sets none
  // (garst/solvers/budget.hpp): searching solvers do; `exact` proves or refuses by its own rules.
  virtual bool takes_default_budget() const { return true; }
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
