#include "garst/study/compare.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include "garst/study/study_run.hpp"
#include "garst/util/error.hpp"
#include "run_codec.hpp"

namespace garst {
namespace {

// The instances of a study, built when a run first needs one and dropped when no run in this
// process needs it any more (docs/limits.md#studies-and-solvers-at-their-maxima), so that memory
// grows with the runs in progress, not with the number of instances. Instance k is a function of
// its seed (or its given spec) alone, so building it twice (e.g. on two MPI processes, each doing
// one solver's run) gives the same scenario.
class InstanceStore {
 public:
  InstanceStore(const CompareOptions& o, int runs_per_instance)
      : options_(o), runs_per_instance_(runs_per_instance) {
    Rng rng(o.seed);  // one child seed per instance, drawn in order (docs/cli.md#compare)
    if (o.scenarios.empty())
      for (int k = 0; k < o.instances; ++k) seeds_.push_back(rng.child_seed());
  }

  int size() const {
    return options_.scenarios.empty() ? options_.instances
                                      : static_cast<int>(options_.scenarios.size());
  }

  std::string name(int k) const {
    return options_.scenarios.empty() ? "instance-" + std::to_string(k)
                                      : options_.scenarios[k].name;
  }

  // Instance k for a run about to start. Runs are handed out in increasing order
  // (distribute_runs), so no run of an instance below k comes after this one: those no run holds
  // are dropped first. Were the order ever different, a dropped instance would only be rebuilt.
  std::shared_ptr<const Scenario> acquire(int k) {
    const std::lock_guard lock(mutex_);
    for (auto it = held_.begin(); it != held_.end() && it->first < k;)
      it = it->second.running == 0 ? held_.erase(it) : std::next(it);
    Held& h = held_[k];
    // Built under the lock: compare does one run at a time per process (DistributeOptions::slots
    // is 1), so no other run waits on it.
    if (!h.scenario) h.scenario = std::make_shared<const Scenario>(spec(k));
    ++h.running;
    peak_ = std::max(peak_, static_cast<int>(held_.size()));
    return h.scenario;
  }

  // A run of instance k ended: drop the instance once every run of it has ended here.
  void release(int k) {
    const std::lock_guard lock(mutex_);
    Held& h = held_.at(k);
    --h.running;
    if (++h.finished == runs_per_instance_) held_.erase(k);
  }

  // Instance k held for one run: acquired when made, released when gone (a run that throws too).
  class Lease {
   public:
    Lease(InstanceStore& store, int k) : store_(store), k_(k), scenario_(store.acquire(k)) {}
    ~Lease() { store_.release(k_); }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    const Scenario& get() const { return *scenario_; }

   private:
    InstanceStore& store_;
    int k_ = 0;
    std::shared_ptr<const Scenario> scenario_;
  };

  int peak() const { return peak_; }  // most instances held at once in this process

  // What a Scenario of instance k would report as its number of fires, without building its
  // distance table (only the spec is drawn).
  int fire_count(int k) const {
    if (!options_.scenarios.empty())
      return static_cast<int>(options_.scenarios[k].spec.fires.size());
    if (!options_.dynamic) return options_.generator.fires;  // a static instance has exactly these
    return static_cast<int>(spec(k).fires.size());           // spot fires vary
  }

 private:
  struct Held {
    std::shared_ptr<const Scenario> scenario;
    int running = 0, finished = 0;
  };

  ScenarioSpec spec(int k) const {
    if (!options_.scenarios.empty()) return options_.scenarios[k].spec;
    Rng instance_rng(seeds_[k]);
    return options_.dynamic
               ? generate_dynamic_scenario(options_.generator, *options_.dynamic, instance_rng)
               : generate_scenario(options_.generator, instance_rng);
  }

  const CompareOptions& options_;
  int runs_per_instance_ = 1;
  std::vector<std::uint64_t> seeds_;  // of the generated instances
  std::mutex mutex_;
  std::map<int, Held> held_;  // by instance
  int peak_ = 0;
};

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
  } catch (const RefusedError& e) {  // any other error stops the study (garst/util/error.hpp)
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

// The best objective of one instance's runs (in solver order), and whether it is a proven
// optimum: a proven run's objective stands, else the lowest. With no run that ran, more
// infeasible fires than the instance has.
std::pair<Objective, bool> best_known(const CompareRun* first, const CompareRun* last,
                                      const std::function<int()>& fire_count) {
  std::optional<Objective> best;
  bool proven = false;
  for (const CompareRun* run = first; run != last; ++run)
    if (run->ran && !proven && (run->proven_optimal() || !best || run->objective() < *best)) {
      best = run->objective();
      proven = run->proven_optimal();
    }
  if (!best)
    return {Objective{std::numeric_limits<std::int64_t>::max(), fire_count() + 1, 0}, false};
  return {*best, proven};
}

// The comparison's result over the runs in `results` (by run index; null: not finished), for a
// checkpoint while the study runs as for its end. Called from the checkpoint thread too: it only
// reads the store's names and fire counts, which build nothing.
CompareResult result_of(const CompareOptions& o, const InstanceStore& instances,
                        const FinishedRuns& results) {
  const int count = instances.size();
  CompareResult r;
  for (int k = 0; k < count; ++k) r.instance_names.push_back(instances.name(k));
  for (const auto& bytes : results)
    if (bytes) r.runs.push_back(codec::decode_compare_run(*bytes));
  // r.runs is instance-major: each instance's runs are one stretch of it.
  const CompareRun* next = r.runs.data();
  const CompareRun* const end = r.runs.data() + r.runs.size();
  for (int k = 0; k < count; ++k) {
    const CompareRun* last = next;
    while (last != end && last->instance == k) ++last;
    const auto [best, proven] = best_known(next, last, [&] { return instances.fire_count(k); });
    r.best_known.push_back(best);
    r.best_proven.push_back(proven);
    next = last;
  }
  for (const auto& solver : o.solvers) r.rows.push_back(summarise(solver, r));
  return r;
}

}  // namespace

double gap_pct(const Objective& run, const Objective& best) {
  if (run.unserved_weight != best.unserved_weight) return NAN;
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
  const auto solvers = static_cast<int>(o.solvers.size());
  InstanceStore instances(o, solvers);
  const int count = instances.size();
  std::vector<std::uint64_t> seeds;  // solver seeds, one per instance, drawn in order
  Rng seed_rng(o.seed ^ 0x5eed5eedULL);
  for (int k = 0; k < count; ++k) seeds.push_back(seed_rng.child_seed());

  // Run r is instance r / solvers, solver r % solvers: instance-major, solver order as given.
  const auto run = [&](int r) {
    const int k = r / solvers, v = r % solvers;
    const InstanceStore::Lease scenario(instances, k);
    CompareRun one = run_one(scenario.get(), o.solvers[v], options[v], seeds[k], o);
    one.instance = k;
    return codec::encode(one);
  };
  DistributeOptions d;  // one run at a time per process: o.solve.threads work inside each solve
  d.interrupt = o.solve.interrupt;
  d.describe = [&](int r) {
    const int k = r / solvers;
    return "instance " + instances.name(k) + " (seed " + std::to_string(seeds[k]) + "), solver " +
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
  const DistributedRuns done = distribute_runs(count * solvers, run, d);
  CompareResult r = result_of(o, instances, done.results);
  r.failure = done.failure;
  r.instances_held_at_most = instances.peak();
  return r;
}

}  // namespace garst
