// The search history of a population-based solver, one record per generation: what solvers
// report, the solution file's "history" stores and the convergence plot draws. It lives beside
// the schedule so that io and plot read it without depending on the solvers.
#pragma once

namespace garst {

struct GenerationRecord {
  int generation = 0;
  double best_J = 0, mean_J = 0;
  int feasible = 0;  // chromosomes with no infeasible task
  int population = 0;
  friend bool operator==(const GenerationRecord&, const GenerationRecord&) = default;
};

}  // namespace garst
