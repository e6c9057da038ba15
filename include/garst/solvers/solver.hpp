// The one small interface every solver implements: it proposes routes; the evaluator alone
// turns them into a schedule and metrics.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "garst/model/scenario.hpp"
#include "garst/schedule/evaluator.hpp"
#include "garst/schedule/history.hpp"
#include "garst/util/random.hpp"

namespace garst {

struct SolveOptions {
  double time_limit_s = INFINITY;  // wall-clock budget; solvers return their best so far
  int threads = 1;                 // results must not depend on it
  EvaluationOptions evaluation;
  // Progress lines for stderr on long runs; may be empty.
  std::function<void(const std::string&)> progress;
};

struct SolveResult {
  Routes routes;
  std::vector<GenerationRecord> history;
  nlohmann::json info = nlohmann::json::object();  // solver-specific facts for the solution file
};

class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;
  // `rng` is the run's one random generator: a solver draws every random number from it.
  virtual SolveResult solve(const Scenario& scenario, Rng& rng, const SolveOptions& options) const = 0;
};

// The registry: names accepted by `garst solve --solver`.
std::vector<std::string> solver_names();
// Throws InputError naming the unknown solver.
std::unique_ptr<Solver> make_solver(std::string_view name);

}  // namespace garst
