// Solver "greedy": a constructive heuristic. The UAV that becomes free earliest takes, among the
// fires still unassigned that it can reach before their deadline, the one that adds the least
// quench time; ties go to the earlier deadline, then the lower index. Fires no UAV can reach in
// time are left unassigned (they count as infeasible). It also seeds the paper's GA.
#pragma once

#include "garst/solvers/solver.hpp"

namespace garst {

Routes greedy_routes(const Scenario& scenario);
// The same rule continuing `routes` (one per UAV, kept as they are): each UAV takes its next fire
// from where its route leaves it. A mission that never re-plans hands new fires out this way.
Routes greedy_extend(const Scenario& scenario, Routes routes);

struct GreedyParams {};  // greedy takes no option

class GreedySolver final : public Solver {
 public:
  using Params = GreedyParams;
  static const OptionTable<GreedyParams>& option_table();

  explicit GreedySolver(GreedyParams = {}) {}
  std::string name() const override { return "greedy"; }
  SolveResult solve(const Scenario& scenario, Rng& rng, const SolveOptions& options) const override;
};

}  // namespace garst
