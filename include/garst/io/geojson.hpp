// GeoJSON (RFC 7946) scenarios in, plans out. See docs/geo.md for the format and the choices.
//
// A scenario is a FeatureCollection of Point features whose properties.role is "fire"
// (radius or area, optional spread_rate, id) or "uav" (optional speed, quench_rate, id); the
// collection's "properties" may give the mission's speed, quench_rate, spread_rate and name.
// Positions are projected to a local metric plane (projection.hpp); the GeoContext keeps the
// projection so that a plan can be written back in longitude/latitude. Ids go to the scenario
// (UavSpec::id, FireSpec::id; model/ids.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "garst/io/projection.hpp"
#include "garst/model/scenario.hpp"
#include "garst/schedule/evaluator.hpp"

namespace garst::io {

// Mission parameters a GeoJSON file may leave out (the JSON format requires them) take the
// mission defaults (kDefaultSpeed, ... in model/scenario.hpp): a map drawn in a GIS editor
// often cannot set collection properties at all.

struct GeoContext {
  std::optional<LocalProjection> projection;
};

ScenarioSpec parse_geojson_scenario(const nlohmann::json& doc, const std::string& file,
                                    GeoContext* geo = nullptr);
ScenarioSpec read_geojson_scenario(const std::string& path, GeoContext* geo = nullptr);

// By extension: ".geojson" (any case) is GeoJSON, anything else the JSON scenario format.
// `geo`, when given, is filled for GeoJSON and left without a projection for JSON.
ScenarioSpec read_any_scenario(const std::string& path, GeoContext* geo = nullptr);
bool is_geojson_path(const std::string& path);

struct PlanInfo {
  std::string solver;
  std::uint64_t seed = 0;
};

// The plan as a FeatureCollection: one feature per UAV (role "route": a LineString from its
// base through the fires it serves, or a Point at its base when it serves none) and one Point
// per fire (role "fire") with its schedule. `geo` must hold a projection.
nlohmann::json plan_to_geojson(const Scenario& scenario, const GeoContext& geo,
                               const Evaluation& evaluation, const PlanInfo& info);

}  // namespace garst::io

namespace garst::io {

// plan_to_geojson written whole or not at all to `path`; InputError when `geo` has no
// projection (the scenario was not GeoJSON, so there is nothing to put the plan on a map with).
void write_plan_geojson(const std::string& path, const Scenario& scenario, const GeoContext& geo,
                        const Evaluation& evaluation, const PlanInfo& info);

}  // namespace garst::io
