// Scenario files (docs/formats.md). Every field is validated; errors are InputError naming the
// file, the field and the value. Limits (documented in the README): at most kMaxFires fires and
// kMaxUavs UAVs, coordinates within ±1e8 m, rates, speeds and sizes in [1e-12, 1e12].
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "garst/model/scenario.hpp"

namespace garst::io {

inline constexpr std::size_t kMaxFires = 10000;  // the n×n distance matrix stays under 1 GB
inline constexpr std::size_t kMaxUavs = 1000;

class Fields;

// Refuses a UAV with a battery limit that reaches no base from its start, and one with a tank in
// a scenario with no refill point (docs/model.md#water-and-batteries); both readers ask.
void check_refills_reachable(const ScenarioSpec& spec, const std::string& file);

ScenarioSpec parse_scenario(const nlohmann::json& doc, const std::string& file);

// A UAV's optional tank_left_s and battery_left_s (docs/model.md#levels-at-the-start), each in
// [0, its tank_s or endurance_s], into `uav` (whose tank_s and endurance_s are read already);
// shared by the JSON and GeoJSON readers.
void read_levels_at_start(const Fields& fields, UavSpec& uav);

// A fire's size, spread rate and wind from its fields, shared by the JSON and GeoJSON readers:
// exactly one of radius (m) or area (m²), both > 0, an optional spread_rate > 0, and an optional
// wind (wind_speed in [0, kMaxWindSpeed] m/s, wind_from_deg in [0, 360]).
// Its priority too (docs/model.md#priorities).
FireSpec parse_fire_size(const Fields& fields);
// A fire's optional `priority`: absent, or a number in [kMinPriority, kMaxPriority].
std::optional<double> parse_priority(const Fields& fields);

// One UAV or fire in an id check: where it is in the file (for messages) and its id as given
// ("" when none: it is then set to `fallback`, the default id of its position).
struct IdSlot {
  std::string where;
  std::string* id;
  std::string fallback;
};
// The ids of `slots` (in file order) made unique, shared by the JSON and GeoJSON readers: the
// given ids are claimed first, so that of two equal ones the later is named, then the defaults
// of the others, each moved to the first free "<default>-2", "-3", ... when the file gives it to
// another. InputError, e.g. "s.json: fires[2] id "a" is already the id of fires[0]".
void settle_ids(const std::vector<IdSlot>& slots, const std::string& file);

ScenarioSpec read_scenario_file(const std::string& path);
// Ids equal to the default of their position (model/ids.hpp) are left out: they read back the same.
nlohmann::json scenario_to_json(const ScenarioSpec& spec);

}  // namespace garst::io
