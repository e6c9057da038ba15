#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "garst/io/scenario_io.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/model/generator.hpp"
#include "garst/util/error.hpp"

namespace garst::cli {

namespace {

std::string shortest(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// The dynamic options' values (docs/cli.md#generate); InputError names the flag and the value.
void check_dynamic(const DynamicOptions& d, const GeneratorOptions& g) {
  if (d.late_fires < 0 || d.late_fires > static_cast<int>(io::kMaxFires) - g.fires)
    throw InputError("--late-fires must be a count in [0, " +
                     std::to_string(io::kMaxFires - g.fires) + "] (with --fires " +
                     std::to_string(g.fires) + "; got " + std::to_string(d.late_fires) + ")");
  auto check_window = [](double v, const char* option) {
    if (!(v > 0 && v <= 1e9))
      throw InputError(std::string(option) + " must be a time in (0, 1e9] s (got " + shortest(v) +
                       ")");
  };
  check_window(d.appear_window, "--appear-window");
  check_window(d.loss_window, "--loss-window");
  if (!(d.spot_distance > 0 && d.spot_distance <= 1e7))
    throw InputError("--spot-distance must be a distance in (0, 1e7] m (got " +
                     shortest(d.spot_distance) + ")");
  if (d.uav_losses < 0 || d.uav_losses > g.uavs)
    throw InputError("--uav-losses must be a count in [0, " + std::to_string(g.uavs) +
                     "] (the --uavs; got " + std::to_string(d.uav_losses) + ")");
}

// The options of DynamicOptions, in `group`; any of them given makes the scenario dynamic.
std::vector<CLI::Option*> add_dynamic_options(CLI::App& cmd, DynamicOptions& d,
                                              const std::string& group) {
  const std::pair<const char*, const char*> help[] = {
      {"--late-fires", "Spot fires reported after t = 0"},
      {"--appear-window", "Spot fires appear at uniform times in (0, SECONDS]"},
      {"--spot-distance", "Mean distance (m, exponential) of a spot fire from its parent"},
      {"--uav-losses", "UAVs lost during the mission (distinct, at random)"},
      {"--loss-window", "A lost UAV leaves at a uniform time in (0, SECONDS]"}};
  std::vector<CLI::Option*> options = {
      cmd.add_option(help[0].first, d.late_fires, help[0].second),
      cmd.add_option(help[1].first, d.appear_window, help[1].second),
      cmd.add_option(help[2].first, d.spot_distance, help[2].second),
      cmd.add_option(help[3].first, d.uav_losses, help[3].second),
      cmd.add_option(help[4].first, d.loss_window, help[4].second)};
  for (CLI::Option* o : options) o->capture_default_str()->group(group);
  return options;
}

}  // namespace

void add_generate(CLI::App& app) {
  struct Args {
    GeneratorOptions gen;
    DynamicOptions dynamic;
    bool dynamic_flag = false;
    std::uint64_t seed = 1;
    std::string output;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("generate", "Generate a random scenario like the paper's (JSON)");
  cmd->add_option("--fires", args->gen.fires, "Number of fires")
      ->required()
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--uavs", args->gen.uavs, "Number of UAVs")
      ->required()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--seed", args->seed, "Random seed")->capture_default_str();
  cmd->add_option("--spread-rate", args->gen.spread_rate, "Radial spread rate, m/s")
      ->capture_default_str()
      ->check(CLI::Range(1e-6, 1e3));
  cmd->add_option("--width", args->gen.width, "Area width, m")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1e7));
  cmd->add_option("--height", args->gen.height, "Area height, m")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1e7));
  const char* dynamic = "Dynamic missions (docs/model.md#dynamic-scenarios)";
  cmd->add_flag("--dynamic", args->dynamic_flag,
                "Spot fires appear after t = 0 (implied by every option below); --fires are "
                "those at t = 0")
      ->group(dynamic);
  const std::vector<CLI::Option*> dynamic_options =
      add_dynamic_options(*cmd, args->dynamic, dynamic);
  cmd->add_option("-o,--output", args->output, "Output file (default: stdout)");
  cmd->callback([args, dynamic_options] {
    Rng rng(args->seed);
    bool is_dynamic = args->dynamic_flag;
    for (const CLI::Option* o : dynamic_options) is_dynamic = is_dynamic || o->count() > 0;
    if (is_dynamic) check_dynamic(args->dynamic, args->gen);
    const ScenarioSpec spec = is_dynamic ? generate_dynamic_scenario(args->gen, args->dynamic, rng)
                                         : generate_scenario(args->gen, rng);
    const std::string text = io::scenario_to_json(spec).dump(2) + "\n";
    if (args->output.empty())
      std::cout << text;
    else
      io::write_file_atomic(args->output, text);
  });
}

}  // namespace garst::cli
