// How much a second thread can give solver memetic, measured without a second core (a driver,
// not a Google Benchmark). On a machine shared with other jobs, wall times of a 2-thread run
// say more about the neighbours' load than about the solver; this driver runs the solve on one
// thread, records every local search's thread CPU time, and replays the batches on T workers:
//
//   bench_threads SCENARIO.json [SEED] [T]
//
// predicted time = serial part (process CPU − all local searches) + Σ over batches of the
// batch's makespan on T workers. Two hand-out rules are replayed: "pool" (what the solver does
// now: a free worker takes the next job; a start population is one batch) and "static" (before:
// job j on worker j mod T; start populations in batches of 4). Assumes a job costs the same
// CPU on any worker and that waking a worker is free (so an upper bound on the speed-up).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

#include "garst/io/scenario_io.hpp"
#include "garst/solvers/memetic.hpp"

namespace {

double makespan_pool(const std::vector<double>& jobs, int workers) {
  std::vector<double> free_at(workers, 0.0);
  for (const double job : jobs) *std::min_element(free_at.begin(), free_at.end()) += job;
  return *std::max_element(free_at.begin(), free_at.end());
}

double makespan_static(const std::vector<double>& jobs, int workers) {
  std::vector<double> load(workers, 0.0);
  for (std::size_t j = 0; j < jobs.size(); ++j) load[j % workers] += jobs[j];
  return *std::max_element(load.begin(), load.end());
}

double replay(const std::vector<garst::BatchTiming>& batches, int workers, bool pool) {
  double total = 0;
  for (const auto& batch : batches) {
    if (pool || !batch.start) {
      total += pool ? makespan_pool(batch.cpu_s, workers) : makespan_static(batch.cpu_s, workers);
      continue;
    }
    for (std::size_t begin = 0; begin < batch.cpu_s.size(); begin += 4) {  // old batches of 4
      const auto end = std::min(batch.cpu_s.size(), begin + 4);
      total += makespan_static({batch.cpu_s.begin() + begin, batch.cpu_s.begin() + end}, workers);
    }
  }
  return total;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace garst;
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCENARIO.json [SEED] [T]\n", argv[0]);
    return 2;
  }
  const Scenario scenario(io::read_scenario_file(argv[1]));
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  const int workers = argc > 3 ? std::atoi(argv[3]) : 2;
  std::vector<BatchTiming> batches;
  MemeticParams params;
  params.timings = &batches;
  SolveOptions options;  // one thread: the replay supplies the others
  Rng rng(seed);
  const std::clock_t begin = std::clock();
  const SolveResult result = solve_memetic(scenario, rng, options, params);
  const double cpu = static_cast<double>(std::clock() - begin) / CLOCKS_PER_SEC;
  double jobs = 0;
  std::size_t count = 0;
  for (const auto& b : batches) {
    for (const double t : b.cpu_s) jobs += t;
    count += b.cpu_s.size();
  }
  const double serial = cpu - jobs;
  const double pool = serial + replay(batches, workers, true);
  const double old = serial + replay(batches, workers, false);
  std::printf(
      "%s seed %llu: %zu batches, %zu local searches, CPU %.2f s (local search %.2f s, serial %.2f "
      "s, %.1f %%)\n",
      argv[1], static_cast<unsigned long long>(seed), batches.size(), count, cpu, jobs, serial,
      100.0 * serial / cpu);
  std::printf("predicted on %d idle cores: pool %.2f s (x%.2f), static j mod T %.2f s (x%.2f)\n",
              workers, pool, cpu / pool, old, cpu / old);
  std::printf("iterations %lld\n", static_cast<long long>(result.report.iterations.value_or(0)));
  return 0;
}
