// Quality and speed of solver memetic against greedy on generated paper-style instances (a
// driver, not a Google Benchmark: it reports solution quality, which a timing loop does not).
//
//   bench_memetic N M INSTANCES [THREADS] [granular_k] [stop_after] [restart_after] [initial]
//
// The area is scaled to keep the paper's 25 fires per km²: width = height = 1000·sqrt(N/25) m
// for N >= 100; 1 km² otherwise (the paper's sizes). Prints per-instance lines and a summary:
// success rates, mean quench over instances both solve fully, mean time per solve and per
// local-search move (solve time / moves evaluated, so an upper bound).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "garst/model/generator.hpp"
#include "garst/solvers/greedy.hpp"
#include "garst/solvers/memetic.hpp"

static double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

int main(int argc, char** argv) {
  using namespace garst;
  if (argc < 4) {
    std::fprintf(stderr,
                 "usage: %s N M INSTANCES [THREADS] [k] [stop_after] [restart_after] [initial]\n",
                 argv[0]);
    return 2;
  }
  const int n = std::atoi(argv[1]), m = std::atoi(argv[2]), instances = std::atoi(argv[3]);
  SolveOptions options;
  options.threads = argc > 4 ? std::atoi(argv[4]) : 1;
  MemeticParams params;
  if (argc > 5) params.granular_k = std::atoi(argv[5]);
  if (argc > 6) params.stop_after = std::atoll(argv[6]);
  if (argc > 7) params.restart_after = std::atoll(argv[7]);
  if (argc > 8) params.initial = std::atoi(argv[8]);
  options.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };

  int greedy_success = 0, memetic_success = 0, both = 0, greedy_inf = 0, memetic_inf = 0;
  double greedy_q = 0, memetic_q = 0, total_time = 0, max_time = 0;
  double moves = 0, total_cpu = 0;
  std::vector<double> cpus;
  for (int i = 0; i < instances; ++i) {
    GeneratorOptions g;
    g.fires = n;
    g.uavs = m;
    g.width = g.height = n >= 100 ? 1000.0 * std::sqrt(n / 25.0) : 1000.0;
    Rng gen(1000 + static_cast<std::uint64_t>(i));
    const Scenario s(generate_scenario(g, gen));
    const Objective greedy = evaluate_objective(s, greedy_routes(s));
    Rng rng(1);
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const SolveResult r = solve_memetic(s, rng, options, params);
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const Objective got = evaluate_objective(s, r.routes);
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    total_cpu += cpu;
    cpus.push_back(cpu);
    total_time += t;
    max_time = std::max(max_time, t);
    moves += r.report.extra["local_search_moves"].get<double>();
    greedy_success += greedy.infeasible == 0;
    memetic_success += got.infeasible == 0;
    greedy_inf += greedy.infeasible;
    memetic_inf += got.infeasible;
    if (greedy.infeasible == 0 && got.infeasible == 0) {
      ++both;
      greedy_q += greedy.total_quench;
      memetic_q += got.total_quench;
    }
    std::printf(
        "instance %d: greedy (%d, %.2f) memetic (%d, %.2f) %.3f s (cpu %.3f s), %lld children, %d "
        "restarts\n",
        i, greedy.infeasible, greedy.total_quench, got.infeasible, got.total_quench, t, cpu,
        static_cast<long long>(r.report.iterations.value_or(0)),
        r.report.extra["restarts"].get<int>());
  }
  std::printf(
      "n=%d m=%d instances=%d threads=%d: success greedy %d memetic %d; infeasible greedy %d "
      "memetic %d; "
      "mean quench where both succeed (%d): greedy %.2f memetic %.2f (%.2f%% less); "
      "time mean %.3f s max %.3f s; cpu mean %.3f s median %.3f s; %.3f us cpu per move\n",
      n, m, instances, options.threads, greedy_success, memetic_success, greedy_inf, memetic_inf,
      both, both ? greedy_q / both : 0.0, both ? memetic_q / both : 0.0,
      both ? 100.0 * (1 - memetic_q / greedy_q) : 0.0, total_time / instances, max_time,
      total_cpu / instances, median(cpus), 1e6 * total_cpu / std::max(1.0, moves));
}
