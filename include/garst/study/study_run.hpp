// One run of a study (compare, montecarlo): a static solve, or, with `online`, the scenario run
// as a mission (docs/dynamic.md) with the solver re-planning; scored the same way, so that a
// study reports the online result beside the clairvoyant one.
#pragma once

#include <optional>
#include <string>

#include "garst/mission/simulator.hpp"
#include "garst/solvers/solver.hpp"

namespace garst {

struct StudyRunResult {
  Routes routes;  // the plan (online: what each UAV put out, in order)
  SolveReport report;
  Metrics metrics;
  std::optional<Metrics> clairvoyant;  // online only
};

// Online, `options` gives each plan's budget (time_limit_s, evaluation_limit) and threads.
StudyRunResult run_study_solver(const Scenario& scenario, const std::string& solver,
                                const OptionMap& solver_options, Rng& rng,
                                const SolveOptions& options,
                                std::optional<mission::ReplanPolicy> online);

}  // namespace garst
