// Re-plan latency (docs/dynamic.md#re-plan-latency): after one new fire, how soon does a
// warm-started memetic re-plan reach the quality of a cold memetic solve of the same state?
// A driver, not a Google Benchmark: it reports quality against work, side by side in one run.
//
//   bench_replan [INSTANCES=5] [N=200] [M=20] [T_EVENT=60]
//
// Per instance: a paper-density scenario (25 fires per km²) with N fires known at t = 0 and one
// more reported at T_EVENT near a random fire; the mission runs memetic's first plan until
// T_EVENT (simulate --replan none, snapshot), then the state is re-planned cold (memetic's own
// stopping rule: E_cold plan evaluations in T_cold seconds) and warm (from the plan's remainder
// with the new fire inserted cheaply) with budgets of f·E_cold evaluations, f = 1/100 ... 1.
// Budgets in evaluations, not seconds, so that the answer does not depend on the machine's load;
// the warm run's time is printed beside. Quality is lexicographic: unserved fires, then total
// quench time. Printed per instance: the smallest f whose warm plan is at least as good as the
// cold one, and that run's time as a share of T_cold.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "garst/mission/simulator.hpp"
#include "garst/model/generator.hpp"

namespace {

using namespace garst;

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

ScenarioSpec instance(int n, int m, double t_event, std::uint64_t seed) {
  GeneratorOptions g;
  g.fires = n;
  g.uavs = m;
  g.width = g.height = 1000.0 * std::sqrt(n / 25.0);
  Rng rng(seed);
  ScenarioSpec spec = generate_scenario(g, rng);
  FireSpec late = spec.fires[rng.uniform_int(0, n - 1)];  // a spot fire near a burning one
  late.x = std::clamp(late.x + rng.uniform(-100, 100), 0.0, g.width);
  late.y = std::clamp(late.y + rng.uniform(-100, 100), 0.0, g.height);
  late.radius = rng.uniform(g.radius_min, g.radius_max);
  late.initial_area = std::numbers::pi * *late.radius * *late.radius;
  late.id = "late";
  late.appears_s = t_event;
  spec.fires.push_back(late);
  return spec;
}

Objective objective_of(const mission::ReplanResult& r) { return r.evaluation.objective(); }

}  // namespace

int main(int argc, char** argv) {
  const int instances = argc > 1 ? std::atoi(argv[1]) : 5;
  const int n = argc > 2 ? std::atoi(argv[2]) : 200, m = argc > 3 ? std::atoi(argv[3]) : 20;
  const double t_event = argc > 4 ? std::atof(argv[4]) : 60;
  const std::vector<double> fractions = {0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0};
  std::printf(
      "instance planned  cold(unserved, quench s, evals, s)  insert-only  warm@0.1   "
      "first f reaching cold (its time / T_cold)\n");
  int within_tenth = 0;
  for (int i = 0; i < instances; ++i) {
    const Scenario world(instance(n, m, t_event, 1000 + static_cast<std::uint64_t>(i)));
    mission::SimulateOptions o;
    o.replan = mission::ReplanPolicy::none;
    o.clairvoyant = false;
    o.snapshot_at_s = t_event;
    Rng rng(1);
    const mission::MissionResult before = mission::simulate(world, rng, o);
    const mission::MissionState& state = *before.snapshot;

    o.replan = mission::ReplanPolicy::reoptimise;
    Rng cold_rng(2);
    double t0 = now_s();
    const auto cold = mission::replan(world.spec(), state, cold_rng, o);
    const double t_cold = now_s() - t0;

    o.replan = mission::ReplanPolicy::insert;
    Rng insert_rng(2);
    const auto inserted = mission::replan(world.spec(), state, insert_rng, o, before.snapshot_plan);

    o.replan = mission::ReplanPolicy::reoptimise;
    double first = NAN, first_time = NAN;
    Objective at_tenth;
    for (const double f : fractions) {
      o.plan.evaluation_limit =
          std::max<std::int64_t>(1, std::llround(f * static_cast<double>(cold.evaluations)));
      Rng warm_rng(2);
      t0 = now_s();
      const auto warm = mission::replan(world.spec(), state, warm_rng, o, before.snapshot_plan);
      const double t_warm = now_s() - t0;
      if (f == 0.1) at_tenth = objective_of(warm);
      if (std::isnan(first) && !(objective_of(cold) < objective_of(warm))) {
        first = f;
        first_time = t_warm / t_cold;
      }
    }
    within_tenth += first <= 0.1;
    char reached[64] = "never (within 1.0)";
    if (!std::isnan(first))
      std::snprintf(reached, sizeof reached, "%.2f (%.3f)", first, first_time);
    std::printf("%8d %7d  (%d, %.1f, %lld, %.2f)  (%d, %.1f)  (%d, %.1f)  %s\n", i,
                cold.problem.scenario.num_fires(), objective_of(cold).infeasible,
                objective_of(cold).total_quench, static_cast<long long>(cold.evaluations), t_cold,
                objective_of(inserted).infeasible, objective_of(inserted).total_quench,
                at_tenth.infeasible, at_tenth.total_quench, reached);
  }
  std::printf("warm reached the cold solve's quality within 0.1 of its evaluations on %d of %d\n",
              within_tenth, instances);
  return 0;
}
