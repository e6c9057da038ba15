// Measures solver "exact" on the paper's random instances (not a test: no assertions).
//   ./build/bench/bench_exact [fires] [uavs] [first seed] [last seed] [spread rate]
// One line per instance: proven?, labels, feasible sets, work, objective, wall time. Peak memory:
// run it under /usr/bin/time -v (one instance per run to get per-instance peaks).
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "garst/model/generator.hpp"
#include "garst/solvers/exact.hpp"

int main(int argc, char** argv) {
  garst::GeneratorOptions o;
  o.fires = argc > 1 ? std::atoi(argv[1]) : 20;
  o.uavs = argc > 2 ? std::atoi(argv[2]) : 5;
  const int first = argc > 3 ? std::atoi(argv[3]) : 1;
  const int last = argc > 4 ? std::atoi(argv[4]) : first;
  o.spread_rate = argc > 5 ? std::atof(argv[5]) : 0.07;
  for (int seed = first; seed <= last; ++seed) {
    garst::Rng rng(static_cast<std::uint64_t>(seed));
    const garst::Scenario scenario(garst::generate_scenario(o, rng));
    const auto t0 = std::chrono::steady_clock::now();
    const garst::SolveResult r = garst::ExactSolver().solve(scenario, rng, {});
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const garst::Objective obj = garst::evaluate_objective(scenario, r.routes);
    std::printf(
        "n=%d m=%d seed=%d proven=%d labels=%lld sets=%lld work=%lld infeasible=%d quench=%.6f s "
        "wall=%.2f s\n",
        o.fires, o.uavs, seed, r.report.proven_optimal.value_or(false) ? 1 : 0,
        r.report.extra["labels"].get<long long>(), r.report.extra["feasible_sets"].get<long long>(),
        r.report.extra["work"].get<long long>(), obj.infeasible, obj.total_quench, wall);
  }
}
