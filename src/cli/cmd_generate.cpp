#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "dynamic_options.hpp"
#include "garst/io/scenario_io.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/model/generator.hpp"
#include "garst/util/error.hpp"
#include "options.hpp"

namespace garst::cli {

void add_generate(CLI::App& app) {
  struct Args {
    GeneratorOptions gen;
    DynamicArgs dynamic;
    std::uint64_t seed = 1;
    std::string output;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("generate", "Generate a random scenario like the paper's (JSON)");
  cmd->add_option("--fires", args->gen.fires, "Number of fires")
      ->required()
      ->check(finite_range(options::kFires));
  cmd->add_option("--uavs", args->gen.uavs, "Number of UAVs")
      ->required()
      ->check(finite_range(options::kUavs));
  cmd->add_option("--seed", args->seed, "Random seed")->capture_default_str()->check(seed_value());
  cmd->add_option("--spread-rate", args->gen.spread_rate, "Radial spread rate, m/s")
      ->capture_default_str()
      ->check(finite_range(options::kSpreadRate));
  add_area_options(*cmd, args->gen.width, args->gen.height);
  add_dynamic_options(*cmd, args->dynamic);
  cmd->add_option("-o,--output", args->output, "Output file (default and - : stdout)");
  cmd->callback([args] {
    io::check_output_paths({args->output});
    Rng rng(args->seed);
    const std::optional<DynamicOptions> dynamic = args->dynamic.chosen(args->gen);
    const ScenarioSpec spec = dynamic ? generate_dynamic_scenario(args->gen, *dynamic, rng)
                                      : generate_scenario(args->gen, rng);
    const std::string text = io::scenario_to_json(spec).dump(2) + "\n";
    io::write_file_atomic(args->output.empty() ? "-" : args->output, text);
  });
}

}  // namespace garst::cli
