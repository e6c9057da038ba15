// Re-plan latency (docs/dynamic.md#re-plan-latency): after one new fire, how soon does a
// warm-started memetic re-plan reach the quality of a cold memetic solve of the same state?
// A driver, not a Google Benchmark: it reports quality against time, side by side in one run.
//
//   bench_replan [INSTANCES=5] [N=200] [M=20] [T_EVENT=300]
//
// Per instance: a paper-density scenario (25 fires per km²) with N fires known at t = 0 and one
// more reported at T_EVENT near a random point; the mission runs memetic's first plan until
// T_EVENT (simulate --replan none, snapshot), then the state is re-planned cold (memetic's own
// stopping rule, time T_cold) and warm (from the plan's remainder with the new fire inserted
// cheaply) with wall-clock budgets of f·T_cold. Printed: the smallest f whose warm plan is at
// least as good as the cold one (lexicographic: unserved fires, then total quench time).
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
  const double t_event = argc > 4 ? std::atof(argv[4]) : 300;
  const std::vector<double> fractions = {0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0};
  std::printf(
      "instance  cold(unserved, quench s, time s)  insert-only  warm@0.1  first f reaching cold\n");
  int within_tenth = 0;
  for (int i = 0; i < instances; ++i) {
    const Scenario world(instance(n, m, t_event, 1000 + static_cast<std::uint64_t>(i)));
    mission::SimulateOptions o;
    o.replan = mission::ReplanPolicy::none;
    o.clairvoyant = false;
    o.snapshot_at_s = t_event;
    Rng rng(1);
    const mission::MissionResult before = mission::simulate(world, rng, o);

    o.replan = mission::ReplanPolicy::reoptimise;
    Rng cold_rng(2);
    const double t0 = now_s();
    const auto cold = mission::replan(world.spec(), *before.snapshot, cold_rng, o);
    const double t_cold = now_s() - t0;

    o.replan = mission::ReplanPolicy::insert;
    Rng insert_rng(2);
    const auto inserted =
        mission::replan(world.spec(), *before.snapshot, insert_rng, o, before.snapshot_plan);

    o.replan = mission::ReplanPolicy::reoptimise;
    double first = NAN;
    Objective at_tenth;
    for (const double f : fractions) {
      o.plan_time_limit_s = f * t_cold;
      Rng warm_rng(2);
      const auto warm =
          mission::replan(world.spec(), *before.snapshot, warm_rng, o, before.snapshot_plan);
      if (f == 0.1) at_tenth = objective_of(warm);
      if (std::isnan(first) && !(objective_of(cold) < objective_of(warm))) first = f;
    }
    if (first <= 0.1) ++within_tenth;
    std::printf("%8d  (%d, %.1f, %.2f)  (%d, %.1f)  (%d, %.1f)  %s\n", i,
                objective_of(cold).infeasible, objective_of(cold).total_quench, t_cold,
                objective_of(inserted).infeasible, objective_of(inserted).total_quench,
                at_tenth.infeasible, at_tenth.total_quench,
                std::isnan(first) ? "never (within 1.0)" : std::to_string(first).c_str());
  }
  std::printf("warm reached the cold solve's quality within 0.1 of its time on %d of %d\n",
              within_tenth, instances);
  return 0;
}
