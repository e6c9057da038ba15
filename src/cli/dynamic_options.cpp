#include "dynamic_options.hpp"

#include <utility>

#include "garst/io/scenario_io.hpp"
#include "garst/util/error.hpp"
#include "options.hpp"

namespace garst::cli {

namespace {

// A field as its flag: late_fires → --late-fires.
std::string flag_of(const std::string& field) {
  std::string flag = "--" + field;
  for (char& c : flag)
    if (c == '_') c = '-';
  return flag;
}

}  // namespace

std::optional<DynamicOptions> DynamicArgs::chosen(const GeneratorOptions& g) const {
  bool dynamic = flag;
  for (const CLI::Option* o : given) dynamic = dynamic || o->count() > 0;
  if (!dynamic) return std::nullopt;
  check_dynamic_options(options, g, static_cast<int>(io::kMaxFires), flag_of);
  return options;
}

void add_dynamic_options(CLI::App& cmd, DynamicArgs& args) {
  const std::string group = "Dynamic missions (docs/model.md#dynamic-scenarios)";
  cmd.add_flag("--dynamic", args.flag,
               "Spot fires appear after t = 0 (implied by every option below); --fires are "
               "those at t = 0")
      ->group(group);
  DynamicOptions& d = args.options;
  const std::pair<const char*, const char*> help[] = {
      {"--late-fires", "Spot fires reported after t = 0"},
      {"--appear-window", "Spot fires appear at uniform times in (0, SECONDS]"},
      {"--spot-distance", "Mean distance (m, exponential) of a spot fire from its parent"},
      {"--uav-losses", "UAVs lost during the mission (distinct, at random)"},
      {"--loss-window", "A lost UAV leaves at a uniform time in (0, SECONDS]"}};
  args.given = {cmd.add_option(help[0].first, d.late_fires, help[0].second),
                cmd.add_option(help[1].first, d.appear_window, help[1].second),
                cmd.add_option(help[2].first, d.spot_distance, help[2].second),
                cmd.add_option(help[3].first, d.uav_losses, help[3].second),
                cmd.add_option(help[4].first, d.loss_window, help[4].second)};
  // The counts must be whole numbers; chosen() checks the ranges, which depend on the other
  // options (--late-fires against --fires), and refuses NaN in the others.
  args.given[0]->check(whole_number<int>());
  args.given[3]->check(whole_number<int>());
  for (CLI::Option* o : args.given) o->capture_default_str()->group(group);
}

void add_online_option(CLI::App& cmd, std::optional<mission::ReplanPolicy>& online) {
  cmd.add_option("--online", online,
                 "Run every scenario as a mission (docs/dynamic.md) re-planning with POLICY: "
                 "reoptimise, insert or none; --time-limit is then each plan's budget")
      ->transform(one_of(mission::kReplanPolicies));
}

}  // namespace garst::cli
