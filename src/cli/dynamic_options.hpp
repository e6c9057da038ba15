// Command-line options for missions that change while they run, shared by generate, compare,
// montecarlo and simulate: the dynamic scenario generator's options and the re-plan policy.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "garst/mission/simulator.hpp"
#include "garst/model/generator.hpp"

namespace garst::cli {

struct DynamicArgs {
  DynamicOptions options;
  bool flag = false;                // --dynamic
  std::vector<CLI::Option*> given;  // any of them given makes the scenarios dynamic
  // The dynamic options when asked for, checked against `g` (InputError naming the flag and
  // the value); nullopt for static scenarios.
  std::optional<DynamicOptions> chosen(const GeneratorOptions& g) const;
};

// Adds --dynamic, --late-fires, --appear-window, --spot-distance, --uav-losses, --loss-window.
void add_dynamic_options(CLI::App& cmd, DynamicArgs& args);

// Adds --online POLICY: run every scenario as a mission with that re-plan policy.
void add_online_option(CLI::App& cmd, std::optional<mission::ReplanPolicy>& online);

}  // namespace garst::cli
