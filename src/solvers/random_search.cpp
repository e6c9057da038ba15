#include "garst/solvers/random_search.hpp"

#include <optional>

#include "garst/solvers/budget.hpp"
#include "garst/solvers/ga_operators.hpp"
#include "garst/solvers/warm_start.hpp"

namespace garst {

SolveResult RandomSearchSolver::solve(const Scenario& s, Rng& rng,
                                      const SolveOptions& options) const {
  SolveBudget budget(options);
  // The incumbent: the warm start if there is one (scored: one evaluation), else the first draw.
  // A draw replaces it only when strictly better.
  Routes best(s.num_uavs());
  std::optional<Objective> best_objective;
  if (const Routes* warm_start = checked_initial_routes(s, options)) {
    best = *warm_start;
    best_objective = evaluate_objective(s, best, options.evaluation.policy);
    budget.count();
  }
  std::int64_t done = 0;
  for (; done < params_.evaluations; ++done) {
    // The clock is read every 256 draws: often enough for a time limit, rarely enough to cost
    // nothing next to the evaluations. The evaluation limit before each draw: never past it.
    if (done > 0 && done % 256 == 0 && budget.out_of_time()) break;
    if (budget.out_of_evaluations()) break;
    Chromosome c = ga::random_chromosome(s.num_fires(), s.num_uavs(), rng);
    const Objective o = evaluate_objective(s, c.order, c.counts, options.evaluation.policy);
    budget.count();
    if (!best_objective || o < *best_objective) {
      best = to_routes(c);
      best_objective = o;
    }
  }
  SolveResult result;
  result.routes = std::move(best);
  result.report.iterations = done;
  result.report.evaluations = budget.evaluations();
  budget.record(result.report);
  return result;
}

const OptionTable<RandomSearchParams>& RandomSearchSolver::option_table() {
  static const auto table =
      OptionTable<RandomSearchParams>().add("evaluations", &RandomSearchParams::evaluations, 0,
                                            1e12, "random chromosomes drawn and scored");
  return table;
}

}  // namespace garst
