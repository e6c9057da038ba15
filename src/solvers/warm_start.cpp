#include "garst/solvers/warm_start.hpp"

#include <stdexcept>

#include "garst/schedule/crews.hpp"
#include "garst/util/error.hpp"

namespace garst {

const Routes* checked_initial_routes(const Scenario& scenario, const SolveOptions& options) {
  if (!options.initial_routes) return nullptr;
  if (auto problem = validate_routes(scenario, *options.initial_routes))
    throw std::invalid_argument("SolveOptions::initial_routes: " + *problem);
  // The searches keep one UAV per fire in their plans: a plan with crews enters them only
  // through a solver's own crew moves (docs/model.md#crews).
  if (has_crews(scenario, *options.initial_routes))
    throw RefusedError(
        "the warm start has crews (a fire in several routes); solvers start from single-UAV "
        "plans only");
  return &*options.initial_routes;
}

void keep_initial_if_better(const Scenario& scenario, const SolveOptions& options,
                            SolveResult& result) {
  const Routes* initial = checked_initial_routes(scenario, options);
  if (!initial) return;
  const InfeasiblePolicy policy = options.evaluation.policy;
  if (evaluate_objective(scenario, *initial, policy) <
      evaluate_objective(scenario, result.routes, policy))
    result.routes = *initial;
}

}  // namespace garst
