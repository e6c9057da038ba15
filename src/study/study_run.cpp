#include "garst/study/study_run.hpp"

namespace garst {

StudyRunResult run_study_solver(const Scenario& s, const std::string& solver,
                                const OptionMap& solver_options, Rng& rng,
                                const SolveOptions& options,
                                std::optional<mission::ReplanPolicy> online) {
  StudyRunResult out;
  if (!online) {
    SolveResult r = make_solver(solver, solver_options)->solve(s, rng, options);
    out.routes = std::move(r.routes);
    out.report = std::move(r.report);
    EvaluationOptions metrics_only = options.evaluation;
    metrics_only.fire_outcomes = false;
    out.metrics = evaluate(s, out.routes, metrics_only).metrics;
    return out;
  }
  mission::SimulateOptions m;
  m.solver = solver;
  m.solver_options = solver_options;
  m.replan = *online;
  m.plan = options;
  const mission::MissionResult r = mission::simulate(s, rng, m);
  out.routes = r.executed_routes(s.num_uavs());
  out.metrics = r.metrics;
  out.clairvoyant = r.clairvoyant;
  return out;
}

}  // namespace garst
