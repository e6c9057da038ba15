#include "garst/solvers/random_search.hpp"

#include "garst/solvers/ga_operators.hpp"
#include "garst/util/stopwatch.hpp"

namespace garst {

SolveResult RandomSearchSolver::solve(const Scenario& s, Rng& rng,
                                      const SolveOptions& options) const {
  const Stopwatch clock(options.time_limit_s);
  // The clock is read every 256 draws: often enough for a time limit, rarely enough to cost
  // nothing next to the evaluations.
  auto out_of_time = [&](std::int64_t i) { return i % 256 == 0 && clock.expired(); };
  Chromosome best;
  Objective best_objective;
  std::int64_t done = 0;
  for (; done < params_.evaluations && !(done > 0 && out_of_time(done)); ++done) {
    Chromosome c = ga::random_chromosome(s.num_fires(), s.num_uavs(), rng);
    const Objective o = evaluate_objective(s, c.order, c.counts, options.evaluation.policy);
    if (done == 0 || o < best_objective) {
      best = std::move(c);
      best_objective = o;
    }
  }
  SolveResult result;
  result.routes = done > 0 ? to_routes(best) : Routes(s.num_uavs());
  result.report.iterations = done;
  result.report.evaluations = done;
  result.report.stopped_by_time_limit = done < params_.evaluations;
  return result;
}

const OptionTable<RandomSearchParams>& RandomSearchSolver::option_table() {
  static const auto table =
      OptionTable<RandomSearchParams>().add("evaluations", &RandomSearchParams::evaluations, 0,
                                            1e12, "random chromosomes drawn and scored");
  return table;
}

}  // namespace garst
