#include "garst/study/montecarlo.hpp"

#include "garst/study/distribute.hpp"
#include "garst/study/study_run.hpp"
#include "montecarlo_plan.hpp"
#include "run_codec.hpp"

namespace garst {
namespace {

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

namespace detail {

MonteCarloPlan plan_montecarlo(const MonteCarloOptions& o) {
  MonteCarloPlan plan;
  Rng seeds(o.seed);
  for (std::size_t k = 0; k < o.fires.size(); ++k) {
    GeneratorOptions g = o.generator;
    g.fires = o.fires[k];
    const std::uint64_t layout_seed = seeds.child_seed();
    Rng layout_rng(layout_seed);
    plan.layouts.push_back(generate_scenario(g, layout_rng));
    for (int r = 0; r < o.runs; ++r) {
      const std::uint64_t scenario_seed = seeds.child_seed(), solver_seed = seeds.child_seed();
      plan.runs.push_back(
          {o.fires[k], r, static_cast<int>(k), layout_seed, scenario_seed, solver_seed});
    }
  }
  return plan;
}

// Each run draws only from its own seeds, so it comes out the same on any thread or process.
MonteCarloRun execute_montecarlo_run(const MonteCarloOptions& o, const MonteCarloPlan& plan,
                                     int k) {
  const MonteCarloRunPlan& p = plan.runs[k];
  GeneratorOptions g = o.generator;
  g.fires = p.fires;
  Rng scenario_rng(p.scenario_seed);
  const Scenario scenario(o.dynamic
                              ? generate_dynamic_scenario(g, *o.dynamic, scenario_rng)
                              : redraw_radii_and_uavs(plan.layouts[p.layout], g, scenario_rng));
  SolveOptions solve = o.solve;
  solve.threads = 1;
  solve.progress = nullptr;
  Rng rng(p.solver_seed);
  StudyRunResult result =
      run_study_solver(scenario, o.solver, o.solver_options, rng, solve, o.online);
  return {p.fires,
          p.run,
          p.layout_seed,
          p.scenario_seed,
          p.solver_seed,
          result.metrics,
          std::move(result.report),
          result.clairvoyant};
}

std::string describe_montecarlo_run(const MonteCarloOptions& o, const MonteCarloRunPlan& p) {
  return "fires " + std::to_string(p.fires) + ", run " + std::to_string(p.run) + " (layout seed " +
         std::to_string(p.layout_seed) + ", scenario seed " + std::to_string(p.scenario_seed) +
         ", solver seed " + std::to_string(p.solver_seed) + "), solver " + o.solver;
}

MonteCarloResult assemble_montecarlo(const MonteCarloOptions& o, MonteCarloPlan plan,
                                     std::vector<MonteCarloRun> finished) {
  MonteCarloResult result;
  result.layouts = std::move(plan.layouts);
  result.runs = std::move(finished);
  for (int n : o.fires) result.rows.push_back(summarise(n, o.generator.uavs, result.runs));
  return result;
}

}  // namespace detail

namespace {

// The study's result over the runs in `results` (by run index; null: not finished).
MonteCarloResult result_of(const MonteCarloOptions& o, detail::MonteCarloPlan plan,
                           const FinishedRuns& results) {
  std::vector<MonteCarloRun> finished;
  for (const auto& bytes : results)
    if (bytes) finished.push_back(codec::decode_montecarlo_run(*bytes));
  return detail::assemble_montecarlo(o, std::move(plan), std::move(finished));
}

}  // namespace

MonteCarloResult run_montecarlo(const MonteCarloOptions& o) {
  make_solver(o.solver, o.solver_options);  // fail fast on an unknown name or option
  detail::MonteCarloPlan plan = detail::plan_montecarlo(o);
  DistributeOptions d;
  d.slots = o.threads;
  d.progress = o.progress;
  d.interrupt = o.solve.interrupt;
  d.describe = [&](int k) { return detail::describe_montecarlo_run(o, plan.runs[k]); };
  if (o.checkpoint)
    d.checkpoint = [&](const FinishedRuns& so_far) { o.checkpoint(result_of(o, plan, so_far)); };
  const DistributedRuns done = distribute_runs(
      static_cast<int>(plan.runs.size()),
      [&](int k) { return codec::encode(detail::execute_montecarlo_run(o, plan, k)); }, d);
  MonteCarloResult result = result_of(o, std::move(plan), done.results);
  result.failure = done.failure;
  return result;
}

}  // namespace garst
