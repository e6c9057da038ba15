#include "garst/study/montecarlo.hpp"

#include <algorithm>
#include <mutex>

#include "garst/study/study_run.hpp"
#include "garst/util/stopwatch.hpp"
#include "garst/util/worker_pool.hpp"

namespace garst {
namespace {

struct RunPlan {
  int fires = 0, run = 0, layout = 0;
  std::uint64_t layout_seed = 0, scenario_seed = 0, solver_seed = 0;
};

MonteCarloRun execute(const MonteCarloOptions& o, const RunPlan& plan, const ScenarioSpec& layout) {
  GeneratorOptions g = o.generator;
  g.fires = plan.fires;
  Rng scenario_rng(plan.scenario_seed);
  const Scenario scenario(o.dynamic ? generate_dynamic_scenario(g, *o.dynamic, scenario_rng)
                                    : redraw_radii_and_uavs(layout, g, scenario_rng));
  SolveOptions solve = o.solve;
  solve.threads = 1;
  solve.progress = nullptr;
  Rng rng(plan.solver_seed);
  StudyRunResult result =
      run_study_solver(scenario, o.solver, o.solver_options, rng, solve, o.online);
  return {plan.fires,       plan.run,       plan.layout_seed,         plan.scenario_seed,
          plan.solver_seed, result.metrics, std::move(result.report), result.clairvoyant};
}

// Runs every plan on `threads` workers of the one WorkerPool; results land at their plan's
// index and each run draws only from its own seeds, so the outcome is the same for any thread
// count. Progress is reported by whichever worker ends a run, one call at a time, at most every
// 100 ms and at once when the last run ends.
std::vector<MonteCarloRun> execute_all(const MonteCarloOptions& o,
                                       const std::vector<RunPlan>& plans,
                                       const std::vector<ScenarioSpec>& layouts) {
  std::vector<MonteCarloRun> runs(plans.size());
  std::mutex progress_mutex;
  int done = 0;  // guarded by progress_mutex
  Stopwatch since_report;
  const int total = static_cast<int>(plans.size());
  WorkerPool pool(std::max(1, o.threads));
  pool.run(total, [&](int /*worker*/, int k) {
    runs[k] = execute(o, plans[k], layouts[plans[k].layout]);
    if (!o.progress) return;
    const std::lock_guard lock(progress_mutex);
    if (++done == total || since_report.report_due(0.1)) o.progress(done, total);
  });
  return runs;
}

double to_min(double s) { return s / 60.0; }

MonteCarloRow summarise(int fires, int uavs, const std::vector<MonteCarloRun>& runs) {
  MonteCarloRow row;
  row.fires = fires;
  row.uavs = uavs;
  for (const MonteCarloRun& r : runs) {
    if (r.fires != fires) continue;
    const auto& first = r.report.initial_population;
    const auto& last = r.report.final_population;
    if (row.runs == 0 && first && last)
      row.table1 = TableOneRow{to_min(first->best_J), to_min(first->mean_J), to_min(last->best_J),
                               to_min(last->mean_J),  first->feasible,       last->feasible};
    ++row.runs;
    row.success_rate += r.metrics.success;
    row.mean_completion_min += to_min(r.metrics.completion_time_s);
    row.mean_quench_min += to_min(r.metrics.total_quench_time_s);
    row.mean_fer += r.metrics.mean_fer;
    row.mean_infeasible += r.metrics.infeasible;
    if (r.clairvoyant) {
      if (!row.clairvoyant) row.clairvoyant = MonteCarloRow::Clairvoyant{};
      row.clairvoyant->success_rate += r.clairvoyant->success;
      row.clairvoyant->mean_quench_min += to_min(r.clairvoyant->total_quench_time_s);
      row.clairvoyant->mean_infeasible += r.clairvoyant->infeasible;
    }
  }
  if (row.runs > 0) {
    row.success_rate *= 100.0 / row.runs;
    for (double* v :
         {&row.mean_completion_min, &row.mean_quench_min, &row.mean_fer, &row.mean_infeasible})
      *v /= row.runs;
    if (auto& c = row.clairvoyant) {
      c->success_rate *= 100.0 / row.runs;
      c->mean_quench_min /= row.runs;
      c->mean_infeasible /= row.runs;
    }
  }
  return row;
}

}  // namespace

ScenarioSpec montecarlo_scenario(const MonteCarloOptions& o, int fires, std::uint64_t layout_seed,
                                 std::uint64_t scenario_seed) {
  GeneratorOptions g = o.generator;
  g.fires = fires;
  Rng layout_rng(layout_seed), scenario_rng(scenario_seed);
  if (o.dynamic) return generate_dynamic_scenario(g, *o.dynamic, scenario_rng);
  return redraw_radii_and_uavs(generate_scenario(g, layout_rng), g, scenario_rng);
}

MonteCarloResult run_montecarlo(const MonteCarloOptions& o) {
  make_solver(o.solver, o.solver_options);  // fail fast on an unknown name or option
  MonteCarloResult result;
  std::vector<RunPlan> plans;
  Rng seeds(o.seed);
  for (std::size_t k = 0; k < o.fires.size(); ++k) {
    GeneratorOptions g = o.generator;
    g.fires = o.fires[k];
    const std::uint64_t layout_seed = seeds.child_seed();
    Rng layout_rng(layout_seed);
    result.layouts.push_back(generate_scenario(g, layout_rng));
    for (int r = 0; r < o.runs; ++r) {
      const std::uint64_t scenario_seed = seeds.child_seed(), solver_seed = seeds.child_seed();
      plans.push_back(
          {o.fires[k], r, static_cast<int>(k), layout_seed, scenario_seed, solver_seed});
    }
  }
  result.runs = execute_all(o, plans, result.layouts);
  for (int n : o.fires) result.rows.push_back(summarise(n, o.generator.uavs, result.runs));
  return result;
}

}  // namespace garst
