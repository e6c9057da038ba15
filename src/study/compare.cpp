#include "garst/study/compare.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include "garst/study/study_run.hpp"
#include "garst/util/error.hpp"
#include "run_codec.hpp"

namespace garst {
namespace {

struct Instance {
  std::string name;
  Scenario scenario;
};

std::vector<Instance> load_instances(const CompareOptions& o) {
  std::vector<Instance> out;
  if (!o.scenarios.empty()) {
    for (const NamedScenario& given : o.scenarios)
      out.push_back({given.name, Scenario(given.spec)});
    return out;
  }
  Rng rng(o.seed);
  for (int k = 0; k < o.instances; ++k) {
    Rng instance_rng(rng.child_seed());
    out.push_back(
        {"instance-" + std::to_string(k),
         Scenario(o.dynamic ? generate_dynamic_scenario(o.generator, *o.dynamic, instance_rng)
                            : generate_scenario(o.generator, instance_rng))});
  }
  return out;
}

CompareRun run_one(const Scenario& s, const std::string& solver, const OptionMap& solver_options,
                   std::uint64_t seed, const CompareOptions& o) {
  CompareRun run;
  run.solver = solver;
  run.seed = seed;
  Rng rng(seed);
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  try {
    StudyRunResult result = run_study_solver(s, solver, solver_options, rng, o.solve, o.online);
    run.cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    run.runtime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    run.routes = std::move(result.routes);
    run.report = std::move(result.report);
    run.metrics = result.metrics;
    run.clairvoyant = result.clairvoyant;
    run.ran = true;
  } catch (const InputError& e) {
    run.refusal = e.what();
  }
  return run;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : (v[h - 1] + v[h]) / 2;
}

CompareRow summarise(const std::string& solver, const CompareResult& r) {
  CompareRow row;
  row.solver = solver;
  std::vector<double> runtimes, cpu_times;
  double gap_sum = 0;
  for (const CompareRun& run : r.runs) {
    if (run.solver != solver || !run.ran) continue;
    ++row.ran;
    row.successes += run.metrics.success;
    row.mean_infeasible += run.metrics.infeasible;
    row.mean_quench_s += run.metrics.total_quench_time_s;
    runtimes.push_back(run.runtime_s);
    cpu_times.push_back(run.cpu_s);
    if (run.clairvoyant) {
      if (!row.clairvoyant) row.clairvoyant = CompareRow::Clairvoyant{};
      row.clairvoyant->successes += run.clairvoyant->success;
      row.clairvoyant->mean_infeasible += run.clairvoyant->infeasible;
      row.clairvoyant->mean_quench_s += run.clairvoyant->total_quench_time_s;
    }
    const double gap = gap_pct(run.objective(), r.best_known[run.instance]);
    if (!std::isnan(gap)) {
      ++row.gap_defined;
      gap_sum += gap;
      row.best_hits += gap <= 1e-7;
    }
  }
  if (row.ran > 0) {
    row.mean_infeasible /= row.ran;
    row.mean_quench_s /= row.ran;
    if (row.clairvoyant) {
      row.clairvoyant->mean_infeasible /= row.ran;
      row.clairvoyant->mean_quench_s /= row.ran;
    }
  }
  row.mean_gap_pct = row.gap_defined > 0 ? gap_sum / row.gap_defined : NAN;
  row.median_runtime_s = median(runtimes);
  row.median_cpu_s = median(cpu_times);
  return row;
}

// The best objective of instance k's runs (in solver order), and whether it is a proven optimum:
// a proven run's objective stands, else the lowest.
std::pair<Objective, bool> best_known(const std::vector<CompareRun>& runs, int k,
                                      const Scenario& s) {
  Objective best{s.num_fires() + 1, 0};
  bool proven = false;
  for (const CompareRun& run : runs)
    if (run.instance == k && run.ran && !proven &&
        (run.proven_optimal() || run.objective() < best)) {
      best = run.objective();
      proven = run.proven_optimal();
    }
  return {best, proven};
}

// The comparison's result over the runs in `results` (by run index; null: not finished).
CompareResult result_of(const CompareOptions& o, const std::vector<Instance>& instances,
                        const FinishedRuns& results) {
  CompareResult r;
  for (const Instance& instance : instances) r.instance_names.push_back(instance.name);
  for (const auto& bytes : results)
    if (bytes) r.runs.push_back(codec::decode_compare_run(*bytes));
  for (std::size_t k = 0; k < instances.size(); ++k) {
    const auto [best, proven] = best_known(r.runs, static_cast<int>(k), instances[k].scenario);
    r.best_known.push_back(best);
    r.best_proven.push_back(proven);
  }
  for (const auto& solver : o.solvers) r.rows.push_back(summarise(solver, r));
  return r;
}

}  // namespace

double gap_pct(const Objective& run, const Objective& best) {
  if (run.infeasible != best.infeasible) return NAN;
  if (best.total_quench <= 0) return run.total_quench <= 0 ? 0.0 : INFINITY;
  return 100.0 * (run.total_quench - best.total_quench) / best.total_quench;
}

CompareResult run_comparison(const CompareOptions& o) {
  if (o.solvers.empty()) throw InputError("compare needs at least one solver");
  std::vector<OptionMap> options;  // per solver of the list
  for (const auto& name : o.solvers) {
    if (std::count(o.solvers.begin(), o.solvers.end(), name) > 1)
      throw InputError("compare: the solver list names " + name + " twice");
    const auto given = o.solver_options.find(name);
    options.push_back(given == o.solver_options.end() ? OptionMap{} : given->second);
    make_solver(name, options.back());  // fail fast on an unknown name or option
  }
  const std::vector<Instance> instances = load_instances(o);
  std::vector<std::uint64_t> seeds;  // solver seeds, one per instance, drawn in order
  Rng seed_rng(o.seed ^ 0x5eed5eedULL);
  for (std::size_t k = 0; k < instances.size(); ++k) seeds.push_back(seed_rng.child_seed());

  // Run r is instance r / solvers, solver r % solvers: instance-major, solver order as given.
  const auto solvers = static_cast<int>(o.solvers.size());
  const auto run = [&](int r) {
    const int k = r / solvers, v = r % solvers;
    CompareRun one = run_one(instances[k].scenario, o.solvers[v], options[v], seeds[k], o);
    one.instance = k;
    return codec::encode(one);
  };
  DistributeOptions d;  // one run at a time per process: o.solve.threads work inside each solve
  d.interrupt = o.solve.interrupt;
  d.describe = [&](int r) {
    const int k = r / solvers;
    return "instance " + instances[k].name + " (seed " + std::to_string(seeds[k]) + "), solver " +
           o.solvers[r % solvers];
  };
  if (o.progress)
    d.progress = [&](int done, int total) {
      o.progress("compare: " + std::to_string(done) + "/" + std::to_string(total) + " runs done");
    };
  if (o.checkpoint)
    d.checkpoint = [&](const FinishedRuns& so_far) {
      o.checkpoint(result_of(o, instances, so_far));
    };
  const DistributedRuns done =
      distribute_runs(static_cast<int>(instances.size()) * solvers, run, d);
  CompareResult r = result_of(o, instances, done.results);
  r.failure = done.failure;
  return r;
}

}  // namespace garst
