// Solver "memetic": a hybrid genetic search in the spirit of Vidal's HGS and PyVRP. A
// population of complete plans; children by a route-based crossover that keeps each UAV's
// route whole, each improved by granular local search (search/local_search.hpp); survivors
// chosen by cost and broken-pairs diversity; restarts when the search stalls. See
// docs/memetic.md for every choice.
#pragma once

#include <cstdint>
#include <vector>

#include "garst/solvers/solver.hpp"

namespace garst {

// Measurement only (bench/bench_threads.cpp): one record per parallel batch of local searches.
struct BatchTiming {
  bool start = false;         // a (re)start population (else a batch of children)
  std::vector<double> cpu_s;  // each job's thread CPU time, in job order
};

struct MemeticParams {
  int population = 25;                    // μ: survivors after each selection
  int generation = 40;                    // λ: children added before a selection
  int initial = 25;                       // random plans built (and improved) at each (re)start
  int elite = 4;                          // individuals protected by cost in the biased fitness
  int closest = 5;                        // neighbours averaged in the diversity contribution
  int granular_k = 10;                    // nearest compatible fires per fire
  int granular_uavs = 5;                  // nearest UAV starts per fire (front-of-route moves)
  int batch = 4;                          // children made and improved together (parallel unit)
  int parallel_from_fires = 100;          // fewer fires: SolveOptions::threads is not used
  std::int64_t max_iterations = 20000;    // children in all
  std::int64_t stop_after = 300;          // children without a new best before stopping
  std::int64_t restart_after = 150;       // children without a new best before a restart
  double target_feasible = 0.5;           // target share of children as feasible as the best so far
  int chain_depth = 6;                    // ejection chains: fires placed by one chain (0 = none)
  int chain_branching = 3;                // ejection chains: links followed from each fire
  std::int64_t chain_insertions = 20000;  // ejection chains: insertions tried per plan
  int regroup_uavs = 5;                   // route groups re-optimised exactly (0 = none)
  int regroup_fires = 18;                 // route groups: candidate fires per group
  std::int64_t regroup_labels = 100000;   // route groups: Pareto labels per group
  // Crews (docs/memetic.md#crews): after the search without them (in 80 % of a time limit),
  // crew moves on the best plan in the rest. Off: one UAV per fire, the plans of before crews.
  bool crews = false;
  int crew_kicks = 200;                    // crews: random kicks of the best plan, then crew moves
  std::int64_t crew_evaluations = 200000;  // crews: plans the crew moves score at most
  double progress_every_s = 2.0;
  std::vector<BatchTiming>* timings = nullptr;  // if set, every batch's job times are appended
};

// The solver with explicit parameters (tests and benchmarks).
SolveResult solve_memetic(const Scenario& scenario, Rng& rng, const SolveOptions& options,
                          const MemeticParams& params);

// report: iterations = children made; evaluations = plans searched (greedy, warm start, start
// plans, children: the unit of SolveOptions::evaluation_limit); extra: restarts,
// local_search_moves, penalty; with crews, crew_moves and crew_evaluations.
class MemeticSolver final : public Solver {
 public:
  using Params = MemeticParams;
  static const OptionTable<MemeticParams>& option_table();

  explicit MemeticSolver(MemeticParams params = {}) : params_(params) {}
  std::string name() const override { return "memetic"; }
  SolveResult solve(const Scenario& scenario, Rng& rng,
                    const SolveOptions& options) const override {
    return solve_memetic(scenario, rng, options, params_);
  }

 private:
  MemeticParams params_;
};

}  // namespace garst
