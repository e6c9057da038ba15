// Solver "garst": the paper's genetic algorithm (Section IV, Algorithm 1; docs/garst-ga.md) as we
// read it. Every choice the paper leaves open is listed in docs/garst-ga.md and next to the code.
#pragma once

#include "garst/solvers/solver.hpp"

namespace garst {

// Every setting of the GA; the defaults are the paper's (γ is our choice, the paper gives none).
struct GarstParams {
  int population = 10;             // N: initial population size, also the number of parents P
  int generations = 50;            // N_g
  double crossover_rate = 0.8;     // probability that a pair of parents crosses
  double mutation_rate = 0.01;     // μ
  double infeasible_ratio = 0.1;   // γ: mutate every offspring with infeasible/n above it
  int elites = 5;                  // best chromosomes passed on unchanged
  int max_initial_infeasible = 4;  // a random initial chromosome is kept with at most this many
  int initial_tries = 200;         // random draws per initial slot before taking the best seen
  bool greedy_seed = true;         // seed the initial population with the greedy heuristic
  double progress_every_s = 2.0;   // between progress lines of a long run (not an option)
};

// The paper's GA evaluates, per generation, at most 2·C(P, 2) offspring (every pair of P parents
// crossing), plus the N initial chromosomes: 10 + 50·90 = 4510 at the defaults. The random
// baseline gets this many evaluations so that a GA's gain over chance is measured at equal cost.
long nominal_evaluations(const GarstParams& params);

class GarstSolver final : public Solver {
 public:
  using Params = GarstParams;
  static const OptionTable<GarstParams>& option_table();

  explicit GarstSolver(GarstParams params = {}) : params_(params) {}
  std::string name() const override { return "garst"; }
  SolveResult solve(const Scenario& scenario, Rng& rng, const SolveOptions& options) const override;

 private:
  GarstParams params_;
};

}  // namespace garst
