// Options shared by several subcommands.
#pragma once

#include <cstdint>
#include <map>

#include <CLI/CLI.hpp>

#include "garst/schedule/evaluator.hpp"

namespace garst::cli {

inline void add_evaluation_options(CLI::App& cmd, EvaluationOptions& e) {
  const std::map<std::string, InfeasiblePolicy> policies = {{"skip", InfeasiblePolicy::skip},
                                                            {"visit", InfeasiblePolicy::visit}};
  cmd.add_option("--policy", e.policy,
                 "What a UAV does with a task it reaches too late: skip (default) or visit")
      ->transform(CLI::CheckedTransformer(policies, CLI::ignore_case));
  cmd.add_option("--kappa", e.kappa, "Penalty per infeasible task in J, s")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e12));  // keeps J = Q + κ·(infeasible) finite
}

// --width and --height of generated scenarios.
inline void add_area_options(CLI::App& cmd, double& width, double& height) {
  cmd.add_option("--width", width, "Area width, m")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1e7));
  cmd.add_option("--height", height, "Area height, m")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1e7));
}

// --evaluation-limit N: a solver's budget in plans scored (SolveOptions::evaluation_limit).
inline void add_evaluation_limit_option(CLI::App& cmd, std::int64_t& limit) {
  cmd.add_option("--evaluation-limit", limit,
                 "Stop after about this many plans scored (0 = none); unlike the clock, the "
                 "same on every machine")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{1'000'000'000'000}));
}

}  // namespace garst::cli
