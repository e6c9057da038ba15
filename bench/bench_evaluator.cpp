// Speed of the one evaluator and of whole solves, on the paper's sizes (n = 25, m = 5).
//   build/bench/bench_evaluator --benchmark_min_time=1
// Figures are quoted in the README.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "garst/model/generator.hpp"
#include "garst/schedule/crews.hpp"
#include "garst/solvers/chromosome.hpp"
#include "garst/solvers/solver.hpp"

namespace garst {
namespace {

Scenario paper_scenario(int fires, int uavs, std::uint64_t seed) {
  Rng rng(seed);
  GeneratorOptions o;
  o.fires = fires;
  o.uavs = uavs;
  return Scenario(generate_scenario(o, rng));
}

// Random chromosomes: a uniform permutation and counts from m − 1 distinct cut points.
std::vector<Chromosome> random_chromosomes(int n, int m, int count, Rng& rng) {
  std::vector<Chromosome> out;
  for (int k = 0; k < count; ++k) {
    Chromosome c;
    for (int j = 0; j < n; ++j) c.order.push_back(j);
    rng.shuffle(std::span(c.order));
    std::vector<int> cuts;
    for (int j = 1; j < n; ++j) cuts.push_back(j);
    rng.shuffle(std::span(cuts));
    cuts.resize(m - 1);
    std::sort(cuts.begin(), cuts.end());
    int previous = 0;
    for (int cut : cuts) {
      c.counts.push_back(cut - previous);
      previous = cut;
    }
    c.counts.push_back(n - previous);
    out.push_back(std::move(c));
  }
  return out;
}

void BM_EvaluateChromosome(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), m = static_cast<int>(state.range(1));
  const Scenario s = paper_scenario(n, m, 1);
  Rng rng(2);
  const auto chromosomes = random_chromosomes(n, m, 1024, rng);
  std::size_t k = 0;
  for (auto _ : state) {
    const Chromosome& c = chromosomes[k++ & 1023];
    benchmark::DoNotOptimize(evaluate_objective(s, c.order, c.counts));
  }
  state.counters["evals_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EvaluateChromosome)->Args({25, 5})->Args({15, 5})->Args({200, 20});

void BM_EvaluateFullSchedule(benchmark::State& state) {
  const Scenario s = paper_scenario(25, 5, 1);
  Rng rng(2);
  const auto chromosomes = random_chromosomes(25, 5, 64, rng);
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(evaluate(s, to_routes(chromosomes[k++ & 63])));
}
BENCHMARK(BM_EvaluateFullSchedule);

// Crews (docs/model.md#crews): the same paper-size plans scored by evaluate_objective as they
// are (the per-route evaluation), and with 5 of their fires given a second member (the crew
// simulation), side by side in one run:
//   build/bench/bench_evaluator --benchmark_filter=Crew
// The crew plans keep only those with a schedule (no crews waiting on each other).
std::vector<Routes> paper_plans(const Scenario& s, bool crews) {
  Rng rng(3);
  std::vector<Routes> plans;
  for (const Chromosome& c : random_chromosomes(25, 5, 256, rng)) {
    Routes routes = to_routes(c);
    if (crews) {
      for (int added = 0; added < 5;) {
        const int fire = rng.uniform_int(0, 24);
        const int uav = rng.uniform_int(0, 4);
        Route& r = routes[uav];
        if (std::find(r.begin(), r.end(), fire) != r.end()) continue;
        r.insert(r.begin() + rng.uniform_int(0, static_cast<int>(r.size())), fire);
        ++added;
      }
      if (crew_deadlock(s, routes)) continue;
    }
    plans.push_back(std::move(routes));
  }
  return plans;
}

void BM_EvaluatePlan(benchmark::State& state, bool crews) {
  const Scenario s = paper_scenario(25, 5, 1);
  const std::vector<Routes> plans = paper_plans(s, crews);
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(evaluate_objective(s, plans[k++ % plans.size()]));
  state.counters["evals_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_EvaluatePlan, CrewsNone, false);
BENCHMARK_CAPTURE(BM_EvaluatePlan, CrewsOfTwoOnFiveFires, true);

// Water and batteries (docs/model.md#water-and-batteries): the same paper-size plans scored as
// they are on the scenario without supplies (the per-route evaluation), and on the scenario
// with a base at the centre of the area, a water point, 60 s tanks and 30-minute batteries and a
// stop after every second fire, side by side in one run:
//   build/bench/bench_evaluator --benchmark_filter=Supplies
Scenario supplied_paper_scenario() {
  ScenarioSpec spec = paper_scenario(25, 5, 1).spec();
  spec.bases = {{"base", 500, 500, 120}};
  spec.water_points = {{"lake", 200, 800, 30}};
  for (UavSpec& u : spec.uavs) {
    u.tank_s = 60;
    u.endurance_s = 1800;
  }
  return Scenario(spec);
}

void BM_EvaluateSupplied(benchmark::State& state, bool supplies) {
  const Scenario plain = paper_scenario(25, 5, 1);
  const Scenario supplied = supplied_paper_scenario();
  std::vector<Routes> plans = paper_plans(plain, false);
  std::size_t stops = 0;
  if (supplies)  // a stop after every second fire, at the base and the lake in turn
    for (Routes& routes : plans)
      for (Route& r : routes) {
        Route with;
        for (std::size_t k = 0; k < r.size(); ++k) {
          with.push_back(r[k]);
          if (k % 2 == 1 && k + 1 < r.size())
            with.push_back(stop_item(static_cast<int>(k / 2 % 2)));
        }
        stops += with.size() - r.size();
        r = std::move(with);
      }
  const Scenario& s = supplies ? supplied : plain;
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(evaluate_objective(s, plans[k++ % plans.size()]));
  state.counters["evals_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["stops_per_plan"] = static_cast<double>(stops) / static_cast<double>(plans.size());
}
BENCHMARK_CAPTURE(BM_EvaluateSupplied, SuppliesNone, false);
BENCHMARK_CAPTURE(BM_EvaluateSupplied, SuppliesTanksBatteriesAndStops, true);

void BM_Solve(benchmark::State& state, const char* solver_name) {
  const Scenario s = paper_scenario(static_cast<int>(state.range(0)), 5, 1);
  std::unique_ptr<Solver> solver;
  try {
    solver = make_solver(solver_name);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  std::uint64_t seed = 1;
  for (auto _ : state) {
    Rng rng(seed++);
    benchmark::DoNotOptimize(solver->solve(s, rng, {}));
  }
}
BENCHMARK_CAPTURE(BM_Solve, garst, "garst")->Arg(15)->Arg(25)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Solve, greedy, "greedy")->Arg(25)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace garst

BENCHMARK_MAIN();
