// Solver "random": the baseline that shows a GA's gain over chance. It draws random chromosomes
// with the GA's own initialisation generator (ga::random_chromosome, without the infeasibility
// filter) and keeps the best by the lexicographic objective, for the same number of evaluations
// the paper's GA is nominally given (nominal_evaluations of the default GarstParams: 4510).
#pragma once

#include <cstdint>

#include "garst/solvers/garst_ga.hpp"
#include "garst/solvers/solver.hpp"

namespace garst {

struct RandomSearchParams {
  std::int64_t evaluations = nominal_evaluations(GarstParams{});
};

// report: iterations = draws; evaluations = draws, plus one for a warm start (its incumbent).
class RandomSearchSolver final : public Solver {
 public:
  using Params = RandomSearchParams;
  static const OptionTable<RandomSearchParams>& option_table();

  explicit RandomSearchSolver(RandomSearchParams params = {}) : params_(params) {}
  std::string name() const override { return "random"; }
  SolveResult solve(const Scenario& scenario, Rng& rng, const SolveOptions& options) const override;

 private:
  RandomSearchParams params_;
};

}  // namespace garst
