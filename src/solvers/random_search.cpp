#include "garst/solvers/random_search.hpp"

#include <optional>

#include "garst/solvers/ga_operators.hpp"
#include "garst/solvers/warm_start.hpp"
#include "garst/util/stopwatch.hpp"

namespace garst {

SolveResult RandomSearchSolver::solve(const Scenario& s, Rng& rng,
                                      const SolveOptions& options) const {
  const Stopwatch clock = solve_clock(options);
  // The clock is read every 256 draws: often enough for a time limit, rarely enough to cost
  // nothing next to the evaluations.
  auto out_of_time = [&](std::int64_t i) { return i % 256 == 0 && clock.expired(); };
  // The incumbent: the warm start if there is one (scored: one evaluation), else the first draw.
  // A draw replaces it only when strictly better.
  Routes best(s.num_uavs());
  std::optional<Objective> best_objective;
  std::int64_t evaluations = 0;
  if (const Routes* warm_start = checked_initial_routes(s, options)) {
    best = *warm_start;
    best_objective = evaluate_objective(s, best, options.evaluation.policy);
    ++evaluations;
  }
  std::int64_t done = 0;
  bool timed_out = false, budget_spent = false;
  for (; done < params_.evaluations; ++done) {
    if (done > 0 && out_of_time(done)) {
      timed_out = true;
      break;
    }
    if (evaluation_budget_spent(options, evaluations)) {  // exact: never past the limit
      budget_spent = true;
      break;
    }
    Chromosome c = ga::random_chromosome(s.num_fires(), s.num_uavs(), rng);
    const Objective o = evaluate_objective(s, c.order, c.counts, options.evaluation.policy);
    ++evaluations;
    if (!best_objective || o < *best_objective) {
      best = to_routes(c);
      best_objective = o;
    }
  }
  SolveResult result;
  result.routes = std::move(best);
  result.report.iterations = done;
  result.report.evaluations = evaluations;
  record_cut(result.report, timed_out, clock);
  result.report.stopped_by_evaluation_limit = budget_spent;
  return result;
}

const OptionTable<RandomSearchParams>& RandomSearchSolver::option_table() {
  static const auto table =
      OptionTable<RandomSearchParams>().add("evaluations", &RandomSearchParams::evaluations, 0,
                                            1e12, "random chromosomes drawn and scored");
  return table;
}

}  // namespace garst
