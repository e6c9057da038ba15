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

// Greedy's rule with crews (docs/model.md#crews): the UAV free earliest takes the visit that
// leaves the plan best (by the one evaluator, crews simulated): a fire of its own, a place in a
// crew already sent, or, with the next UAVs to be free, the smallest team that can still take an
// unserved fire; it stops when no visit helps. Without crews it is greedy_routes' plan or better.
Routes greedy_crew_routes(const Scenario& scenario, InfeasiblePolicy policy);

struct GreedyParams {
  bool crews = false;  // plan crews (greedy_crew_routes); off: one UAV per fire, as before
};

class GreedySolver final : public Solver {
 public:
  using Params = GreedyParams;
  static const OptionTable<GreedyParams>& option_table();

  explicit GreedySolver(GreedyParams params = {}) : params_(params) {}
  std::string name() const override { return "greedy"; }
  SolveResult solve(const Scenario& scenario, Rng& rng, const SolveOptions& options) const override;

 private:
  GreedyParams params_;
};

}  // namespace garst
