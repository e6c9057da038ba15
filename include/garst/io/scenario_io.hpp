// Scenario files (docs/formats.md). Every field is validated; errors are InputError naming the
// file, the field and the value. Limits (documented in the README): at most kMaxFires fires and
// kMaxUavs UAVs, coordinates within ±1e8 m, rates, speeds and sizes in [1e-12, 1e12].
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "garst/model/scenario.hpp"

namespace garst::io {

inline constexpr std::size_t kMaxFires = 10000;  // the n×n distance matrix stays under 1 GB
inline constexpr std::size_t kMaxUavs = 1000;

class Fields;

ScenarioSpec parse_scenario(const nlohmann::json& doc, const std::string& file);

// A fire's size and spread rate from its fields, shared by the JSON and GeoJSON readers:
// exactly one of radius (m) or area (m²), both > 0, and an optional spread_rate > 0.
FireSpec parse_fire_size(const Fields& fields);
ScenarioSpec read_scenario_file(const std::string& path);
nlohmann::json scenario_to_json(const ScenarioSpec& spec);

}  // namespace garst::io
