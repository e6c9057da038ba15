// Solver "exact": proves the lexicographic optimum (least unserved priority, then least total
// quench time of the served fires) by dynamic programming; with crews (ExactLimits::crews) by a
// branch and bound over plans with crews, on small instances. See docs/exact.md and exact.cpp for
// the method and the proof that its pruning is safe.
//
//  1. Per UAV, a label DP over (served set S, last fire j) keeping Pareto labels
//     (cost, completion) gives f_i(S), the least quench time of UAV i serving exactly S.
//  2. With COIN-OR CBC (the default when built with it): the sets are the columns of a
//     set-packing integer program (a row per fire and per UAV; most fires, then least cost),
//     solved by CLP column generation, reduced-cost fixing and CBC (src/solvers/exact_packing.*).
//  3. Without it (or ExactLimits::combination = 1): the UAVs but the last are split into two
//     groups, each with a dense table over all 2^n sets, and every feasible set of the last UAV
//     is tried against the best split of the remaining fires between the two groups.
//
// Out of reach (more than ExactLimits allow) it throws InputError, unless a finite time limit
// was given: then it returns greedy's plan (the DP's partial tables hold no complete plan) with
// report.proven_optimal = false and the reason in report.extra. Deterministic; the Rng is not
// used.
#pragma once

#include <cstdint>
#include <vector>

#include "garst/solvers/solver.hpp"

namespace garst {

struct ExactLimits {
  int max_fires = 26;                        // dense tables have 2^n entries
  std::int64_t max_labels = 20'000'000;      // Pareto labels kept over all UAVs (~32 B each)
  std::int64_t max_candidates = 60'000'000;  // labels generated for one DP layer
  std::int64_t max_work = 20'000'000'000;    // elementary steps (table updates, subset probes)
  // How the per-UAV sets are combined (docs/exact.md#method): 0 = the integer program when built
  // with COIN-OR CBC, else the dense tables; 1 = the dense tables; 2 = the integer program.
  int combination = 0;
  // Crews (docs/exact.md#crews): also plans where several UAVs name a fire, by a branch and bound
  // over every plan, on small instances: refused (without a time limit) past max_crew_plans
  // plans, (Σ_k n!/(n−k)!)^m. Off: one UAV per fire, the plans of before.
  bool crews = false;
  std::int64_t max_crew_plans = 4'000'000;
  // Tanks, batteries and stops (docs/exact.md#tanks-batteries-and-stops): the optimum over plans
  // that visit each fire at most max_visits times; refused (without a time limit) when the routes
  // with one visit per fire outnumber max_supplied_routes, and stopped when the walk does.
  int max_visits = 2;
  std::int64_t max_supplied_routes = 20'000'000;
};

// Step 1 alone, for tests and tools: every non-empty set (bit mask of fires) UAV `uav` can serve
// with all tasks feasible, with f_i(set), its least total quench time. Sorted by mask.
struct UavSetCost {
  std::uint32_t mask = 0;
  double cost = 0;
};
std::vector<UavSetCost> exact_uav_sets(const Scenario& scenario, int uav,
                                       const ExactLimits& limits = {});

class ExactSolver final : public Solver {
 public:
  using Params = ExactLimits;
  static const OptionTable<ExactLimits>& option_table();

  explicit ExactSolver(ExactLimits limits = {}) : limits_(limits) {}
  std::string name() const override { return "exact"; }
  // report: proven_optimal; extra: labels, feasible_sets, work, infeasible, total_quench_s
  // (the objective the DP claims; the evaluator reproduces it), unserved_priority with
  // priorities. With crews: evaluations (plans scored); extra: crews, plans, set_nodes, pruned,
  // single_uav_proven, infeasible, total_quench_s, and reason when stopped.
  SolveResult solve(const Scenario& scenario, Rng& rng, const SolveOptions& options) const override;
  // A proof has no useful midpoint under a default clock: exact refuses what is out of its reach
  // at once and runs to the proof otherwise (docs/exact.md#reach-refusals-time-limit).
  bool takes_default_budget() const override { return false; }

 private:
  SolveResult solve_with_crews(const Scenario& scenario, Rng& rng,
                               const SolveOptions& options) const;
  SolveResult solve_with_supplies(const Scenario& scenario, const SolveOptions& options) const;
  ExactLimits limits_;
};

}  // namespace garst
