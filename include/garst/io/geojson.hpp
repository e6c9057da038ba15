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

#include "garst/io/firms.hpp"
#include "garst/io/projection.hpp"
#include "garst/model/scenario.hpp"
#include "garst/schedule/evaluator.hpp"

namespace garst::io {

// Mission parameters (name, speed, quench_rate, spread_rate) are the properties of the feature
// whose properties.role is "mission" (null geometry), or, in files written before garst followed
// RFC 7946 §7.1, of the collection. Those a file leaves out (the JSON format requires them) take
// the mission defaults (kDefaultSpeed, ... in model/scenario.hpp), with a warning: a map drawn
// in a GIS editor often has no mission feature at all. Null properties count as absent (GIS
// tools write null for every field a feature lacks). See docs/geo.md.

struct GeoContext {
  std::optional<LocalProjection> projection;
  // One line per mission value the file does not give and the scenario takes a default for
  // ("f.geojson: spread_rate is not given (no mission feature): using the default 0.07 m/s").
  // read_geojson_scenario also prints them on stderr.
  std::vector<std::string> warnings;
  // The wall-clock time of t = 0 ("2020-09-30T05:45Z") the mission records (a FIRMS import's
  // `t0_utc`, docs/geo.md), "" when it gives none or none that reads as one (then a warning).
  std::string t0_utc;
};

ScenarioSpec parse_geojson_scenario(const nlohmann::json& doc, const std::string& file,
                                    GeoContext* geo = nullptr);
ScenarioSpec read_geojson_scenario(const std::string& path, GeoContext* geo = nullptr);

// A file of assets for import-firms (docs/geo.md#assets): a FeatureCollection of Point
// features whose properties give `weight` (> 0, at most kMaxAssetWeight), `radius` (m, > 0) and
// an optional `name`. InputError naming the feature and field otherwise.
std::vector<Asset> parse_assets(const nlohmann::json& doc, const std::string& file);
std::vector<Asset> read_assets_file(const std::string& path);

// A file of water points: a FeatureCollection of Point features with an optional `id` and
// `refill_s` (s, ≥ 0). InputError naming the feature and field otherwise.
std::vector<GeoRefillPoint> parse_water_points(const nlohmann::json& doc, const std::string& file);
std::vector<GeoRefillPoint> read_water_points_file(const std::string& path);

// By extension: ".geojson" (any case) is GeoJSON, anything else the JSON scenario format.
// `geo`, when given, is filled for GeoJSON and left without a projection for JSON.
ScenarioSpec read_any_scenario(const std::string& path, GeoContext* geo = nullptr);
bool is_geojson_path(const std::string& path);

// The feature that carries a collection's mission parameters: null geometry (RFC 7946 §3.2),
// `properties` plus "role": "mission".
nlohmann::json mission_feature(nlohmann::json properties);
// An RFC 7946 FeatureCollection: "type" and "features", no "properties" member (§7.1).
nlohmann::json feature_collection(nlohmann::json features);

// A point of the scenario's plane as a GeoJSON position, [lon, lat] in round_degrees.
nlohmann::json map_position(const LocalProjection& projection, PlanePoint p);

struct PlanInfo {
  std::string solver;
  std::uint64_t seed = 0;
};

// The plan as a FeatureCollection: one feature per UAV (role "route": a LineString from its
// base through the fires it serves, or a Point at its base when it serves none) and one Point
// per fire (role "fire") with its schedule, then the mission feature (the mission, solver,
// seed, projection and metrics). `geo` must hold a projection.
nlohmann::json plan_to_geojson(const Scenario& scenario, const GeoContext& geo,
                               const Evaluation& evaluation, const PlanInfo& info);

}  // namespace garst::io

namespace garst::io {

// InputError "<option> needs a .geojson scenario ..." when `geo` has no projection (the scenario
// was not GeoJSON, so there is nothing to put a plan on a map with).
void require_projection(const GeoContext& geo, const std::string& option);

}  // namespace garst::io
