#include "garst/io/geojson.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <numbers>
#include <regex>
#include <set>
#include <tuple>

#include "garst/io/json_fields.hpp"
#include "garst/io/scenario_io.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/model/ids.hpp"
#include "garst/util/error.hpp"

namespace garst::io {

using nlohmann::json;

namespace {

constexpr std::size_t kMaxFeatures = kMaxFires + kMaxUavs;

std::string feature_path(std::size_t k) { return "features[" + std::to_string(k) + "]"; }

std::string format_number(double value, const char* format) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

// A Point feature as read, before projection.
struct GeoPoint {
  std::size_t feature = 0;  // index in "features", for messages
  LonLat at;
};

std::string required_string(const Fields& f, std::string_view key) {
  if (!f.has(key)) f.fail(key, "is missing");
  return *f.optional_string(key);
}

double bounded(const Fields& f, const json& value, std::string_view key, double limit,
               const char* what) {
  if (!value.is_number()) f.fail(key, "must be a number (got " + show(value) + ")");
  const double d = value.get<double>();
  if (!std::isfinite(d) || std::abs(d) > limit)
    f.fail(key, std::string("must be a ") + what + " in [" + format_number(-limit, "%g") + ", " +
                    format_number(limit, "%g") + "] (got " + show(value) + ")");
  return d;
}

LonLat parse_point_geometry(const Fields& feature, const std::string& file,
                            const std::string& where) {
  const Fields geometry(feature.object("geometry"), file, where + ".geometry");
  const std::string type = required_string(geometry, "type");
  if (type != "Point") geometry.fail("type", "must be \"Point\" (got " + show(type) + ")");
  const json& coordinates = geometry.array("coordinates", 3);
  if (coordinates.size() < 2)
    geometry.fail("coordinates",
                  "must be [longitude, latitude] or [longitude, latitude, altitude] (got " +
                      show(coordinates) + ")");
  LonLat at;
  at.lon = bounded(geometry, coordinates[0], "coordinates[0]", 180, "longitude");
  at.lat = bounded(geometry, coordinates[1], "coordinates[1]", 90, "latitude");
  if (coordinates.size() == 3 &&
      !(coordinates[2].is_number() && std::isfinite(coordinates[2].get<double>())))
    geometry.fail("coordinates[2]", "must be a finite altitude (got " + show(coordinates[2]) + ")");
  return at;
}

// properties.id, else the Feature's own "id" (RFC 7946 §3.2); "" when neither is given.
std::string parse_id(const Fields& feature, const Fields& properties) {
  return (properties.has("id") ? properties : feature).optional_id("id").value_or("");
}

UavSpec parse_uav_properties(const Fields& p) {
  UavSpec uav;
  uav.speed = p.optional_positive("speed");
  uav.quench_rate = p.optional_positive("quench_rate");
  uav.available_s = p.time_or_zero("available_s");
  uav.lost_s = p.optional_loss_time("lost_s", "available_s");
  uav.tank_s = p.optional_positive("tank_s");
  uav.endurance_s = p.optional_positive("endurance_s");
  read_levels_at_start(p, uav);
  uav.base = p.optional_id("base");
  return uav;
}

// The mission parameters as the file gives them: the "mission" feature's properties (written
// by garst since RFC 7946 §7.1 forbids collection properties), else, for files written before,
// the collection's "properties". Values the file leaves out take the mission defaults, each with
// a warning when the scenario uses it (docs/geo.md).
struct MissionValues {
  std::optional<std::string> name;
  std::optional<double> speed, quench_rate, spread_rate;
  std::string t0_utc;          // GeoContext::t0_utc
  std::string t0_utc_warning;  // why a t0_utc the file gives is left out ("" if none)
  std::string where;           // "features[7].properties" or "properties", for the warnings
};

// `t0_utc`, the wall-clock time of t = 0 that a FIRMS import records, is provenance, not a
// parameter (docs/geo.md): read as "YYYY-MM-DDThh:mm[:ss]Z", and also as GIS tools hand a
// datetime field back after a round trip (GeoPackage: "2020-09-30T05:45:00", no zone; KML:
// "2020/09/30 05:45:00"), which garst wrote in UTC. It is normalised to
// "YYYY-MM-DDThh:mm[:ss]Z" without ":00" seconds, so a round trip gives back what was written.
// Any other value is left out with a warning rather than refused: no plan depends on it.
void read_t0_utc(const json& mission, const std::string& file, MissionValues& m) {
  if (!mission.is_object() || !mission.contains("t0_utc")) return;
  const json& value = mission.at("t0_utc");
  static const std::regex utc(
      R"((\d{4})([-/])(\d{2})\2(\d{2})[T ](\d{2}):(\d{2})(:(\d{2}))?(Z|\+00(:?00)?)?)");
  std::smatch part;
  const std::string text = value.is_string() ? value.get<std::string>() : std::string();
  if (value.is_string() && std::regex_match(text, part, utc)) {
    const std::string seconds = part[8].matched && part[8] != "00" ? ":" + part[8].str() : "";
    m.t0_utc = part[1].str() + "-" + part[3].str() + "-" + part[4].str() + "T" + part[5].str() +
               ":" + part[6].str() + seconds + "Z";
    return;
  }
  m.t0_utc_warning = file + ": " + m.where + ".t0_utc " + value.dump() +
                     " is not a UTC time YYYY-MM-DDThh:mmZ; it is left out (the viewer shows "
                     "mission time only)";
}

MissionValues parse_mission_fields(const Fields& mission, const json& raw, const std::string& file,
                                   std::string where) {
  MissionValues m;
  // GDAL's KML reader hands a Placemark's <name> back as "Name".
  m.name = mission.optional_string(mission.has("name") ? "name" : "Name");
  m.speed = mission.optional_positive("speed");
  m.quench_rate = mission.optional_positive("quench_rate");
  m.spread_rate = mission.optional_positive("spread_rate");
  m.where = std::move(where);
  read_t0_utc(raw, file, m);
  return m;
}

// GIS tools fill every field of their table on every feature, with null where a feature has no
// value (ogr2ogr via GeoPackage): a null property is read as an absent one.
json without_nulls(const json& properties) {
  if (!properties.is_object()) return properties;
  json out = json::object();
  for (const auto& [key, value] : properties.items())
    if (!value.is_null()) out[key] = value;
  return out;
}

std::optional<MissionValues> parse_collection_properties(const json& doc, const Fields& top,
                                                         const std::string& file) {
  if (!top.has("properties") || doc.at("properties").is_null()) return std::nullopt;
  top.object("properties");  // an object, or the error names it
  const json properties = without_nulls(doc.at("properties"));
  return parse_mission_fields(Fields(properties, file, "properties"), properties, file,
                              "properties");
}

void warn_default(std::vector<std::string>& warnings, const std::string& file,
                  const MissionValues& m, const char* field, double value, const char* unit) {
  warnings.push_back(file + ": " + field + " is not given (" +
                     (m.where.empty() ? std::string("no mission feature") : "not in " + m.where) +
                     "): using the default " + format_number(value, "%g") + " " + unit);
}

void apply_mission(const MissionValues& m, const std::string& file, ScenarioSpec& spec,
                   std::vector<std::string>& warnings) {
  spec.name = m.name.value_or(std::filesystem::path(file).stem().string());
  spec.speed = m.speed.value_or(kDefaultSpeed);
  spec.quench_rate = m.quench_rate.value_or(kDefaultQuenchRate);
  spec.spread_rate = m.spread_rate.value_or(kDefaultSpreadRate);
  // A default no UAV or fire uses (each sets its own) changes nothing and is not worth a warning.
  auto any = [](const auto& list, auto has_own) {
    return std::any_of(list.begin(), list.end(), [&](const auto& x) { return !has_own(x); });
  };
  if (!m.speed && any(spec.uavs, [](const UavSpec& u) { return u.speed.has_value(); }))
    warn_default(warnings, file, m, "speed", kDefaultSpeed, "m/s");
  if (!m.quench_rate && any(spec.uavs, [](const UavSpec& u) { return u.quench_rate.has_value(); }))
    warn_default(warnings, file, m, "quench_rate", kDefaultQuenchRate, "m^2/s");
  if (!m.spread_rate &&
      any(spec.fires, [](const FireSpec& f) { return f.spread_rate.has_value(); }))
    warn_default(warnings, file, m, "spread_rate", kDefaultSpreadRate, "m/s");
}

// Ids are unique over all the features, fires and UAVs alike (RFC 7946 makes an id name a
// feature): the file's own, then "fire-<k>" / "uav-<k>" (model/ids.hpp) for those without one.
void settle_feature_ids(ScenarioSpec& spec, const std::vector<GeoPoint>& fires,
                        const std::vector<GeoPoint>& uavs, const std::vector<GeoPoint>& bases,
                        const std::vector<GeoPoint>& waters, const std::string& file) {
  std::vector<std::pair<std::size_t, IdSlot>> slots;  // by feature index
  for (std::size_t k = 0; k < bases.size(); ++k)
    slots.push_back(
        {bases[k].feature,
         {feature_path(bases[k].feature), &spec.bases[k].id, "base-" + std::to_string(k)}});
  for (std::size_t k = 0; k < waters.size(); ++k)
    slots.push_back({waters[k].feature,
                     {feature_path(waters[k].feature), &spec.water_points[k].id,
                      "water-" + std::to_string(k)}});
  for (std::size_t k = 0; k < fires.size(); ++k)
    slots.push_back({fires[k].feature,
                     {feature_path(fires[k].feature), &spec.fires[k].id, default_fire_id(k)}});
  for (std::size_t k = 0; k < uavs.size(); ++k)
    slots.push_back(
        {uavs[k].feature, {feature_path(uavs[k].feature), &spec.uavs[k].id, default_uav_id(k)}});
  std::sort(slots.begin(), slots.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<IdSlot> in_file_order;
  for (auto& [feature, slot] : slots) in_file_order.push_back(std::move(slot));
  settle_ids(in_file_order, file);
}

// Projects every point; rejects points too far from the centre for the plane to be accurate.
std::vector<PlanePoint> project_all(const LocalProjection& projection,
                                    const std::vector<const GeoPoint*>& points,
                                    const std::string& file) {
  std::vector<PlanePoint> out;
  for (const GeoPoint* p : points) {
    PlanePoint xy{};
    double r = INFINITY;
    try {
      xy = projection.forward(p->at);
      r = std::hypot(xy.x, xy.y);
    } catch (const std::runtime_error&) {
    }
    if (!(r <= LocalProjection::kMaxRadius))
      throw InputError(file + ": " + feature_path(p->feature) + ".geometry.coordinates is " +
                       format_number(r / 1000, "%.0f") + " km from the centre of the data (" +
                       format_number(projection.centre().lon, "%.4f") + ", " +
                       format_number(projection.centre().lat, "%.4f") + "); garst plans within " +
                       format_number(LocalProjection::kMaxRadius / 1000, "%.0f") +
                       " km of it, where its local projection keeps distances within 0.04 %");
    out.push_back(xy);
  }
  return out;
}

}  // namespace

namespace {

struct ReadFeatures {
  ScenarioSpec& spec;
  std::vector<GeoPoint> fires, uavs;  // parallel to spec.fires / spec.uavs
  std::optional<MissionValues> mission;
  std::size_t mission_feature = 0;
  std::set<std::string> cut_names;          // properties read under their Shapefile-cut names
  std::vector<GeoPoint> bases{}, waters{};  // parallel to spec.bases / spec.water_points
};

// A Shapefile's table keeps 10 characters of a field's name, so a scenario taken through one
// and back comes with "spread_rat" for spread_rate. Such a name, where the full one is absent,
// is read as the full one and named in a warning (docs/geo.md): silently ignored, it turned a
// fire's own spread rate into the mission's.
json with_full_names(json properties, std::set<std::string>& cut_names) {
  for (const char* full : {"spread_rate", "wind_from_deg", "quench_rate", "available_s"}) {
    const std::string cut = std::string(full).substr(0, 10);
    if (properties.contains(cut) && !properties.contains(full)) {
      properties[full] = properties[cut];
      properties.erase(cut);
      cut_names.insert(cut + " as " + full);
    }
  }
  return properties;
}

void read_mission_feature(const Fields& properties, const json& raw, const std::string& file,
                          const std::string& where, std::size_t k, ReadFeatures& out) {
  if (out.mission && out.mission->where != "properties")
    properties.fail("role", "\"mission\" is given twice (also by " +
                                feature_path(out.mission_feature) + ")");
  out.mission = parse_mission_fields(properties, raw, file, where + ".properties");
  out.mission_feature = k;
}

void read_feature(const json& j, const std::string& file, std::size_t k, ReadFeatures& out) {
  const std::string where = feature_path(k);
  const Fields feature(j, file, where);
  const std::string type = required_string(feature, "type");
  if (type != "Feature") feature.fail("type", "must be \"Feature\" (got " + show(type) + ")");
  const json properties_json =
      with_full_names(without_nulls(feature.object("properties")), out.cut_names);
  const Fields properties(properties_json, file, where + ".properties");
  const std::string role = required_string(properties, "role");
  if (role == "mission")
    return read_mission_feature(properties, properties_json, file, where, k, out);
  const GeoPoint point{k, parse_point_geometry(feature, file, where)};
  if (role == "fire") {
    out.spec.fires.push_back(parse_fire_size(properties));
    out.spec.fires.back().id = parse_id(feature, properties);
    out.spec.fires.back().appears_s = properties.time_or_zero("appears_s");
    out.fires.push_back(point);
  } else if (role == "uav") {
    out.spec.uavs.push_back(parse_uav_properties(properties));
    out.spec.uavs.back().id = parse_id(feature, properties);
    out.uavs.push_back(point);
  } else if (role == "base" || role == "water_point") {  // docs/geo.md#bases-and-water-points
    const bool base = role == "base";
    (base ? out.spec.bases : out.spec.water_points)
        .push_back({parse_id(feature, properties), 0, 0, properties.time_or_zero("refill_s")});
    (base ? out.bases : out.waters).push_back(point);
  } else {
    properties.fail("role",
                    "must be \"fire\", \"uav\", \"base\", \"water_point\" or \"mission\" (got " +
                        show(role) + ")");
  }
}

void check_counts(const Fields& top, const ReadFeatures& r) {
  if (r.fires.empty())
    top.fail("features", "has no fire (a Point feature with properties.role \"fire\")");
  if (r.uavs.empty())
    top.fail("features", "has no UAV (a Point feature with properties.role \"uav\")");
  if (r.fires.size() > kMaxFires)
    top.fail("features", "has " + std::to_string(r.fires.size()) + " fires, more than the limit " +
                             std::to_string(kMaxFires));
  if (r.uavs.size() > kMaxUavs)
    top.fail("features", "has " + std::to_string(r.uavs.size()) + " UAVs, more than the limit " +
                             std::to_string(kMaxUavs));
}

// Centres the projection on all the points and sets the fires' and UAVs' plane positions.
LocalProjection place_on_plane(ReadFeatures& r, const std::string& file) {
  std::vector<LonLat> positions;
  std::vector<const GeoPoint*> all;
  for (const auto* list : {&r.fires, &r.uavs, &r.bases, &r.waters})
    for (const GeoPoint& p : *list) {
      positions.push_back(p.at);
      all.push_back(&p);
    }
  LocalProjection projection(centre_of(positions));
  const std::vector<PlanePoint> xy = project_all(projection, all, file);
  const std::size_t n = r.spec.fires.size();
  for (std::size_t k = 0; k < n; ++k)
    std::tie(r.spec.fires[k].x, r.spec.fires[k].y) = std::tie(xy[k].x, xy[k].y);
  const std::size_t m = r.spec.uavs.size();
  for (std::size_t k = 0; k < m; ++k)
    std::tie(r.spec.uavs[k].x, r.spec.uavs[k].y) = std::tie(xy[n + k].x, xy[n + k].y);
  std::size_t next = n + m;
  for (auto* points : {&r.spec.bases, &r.spec.water_points})
    for (RefillPointSpec& p : *points)
      std::tie(p.x, p.y) = std::tie(xy[next].x, xy[next].y), ++next;
  return projection;
}

// A UAV that names its base starts there: its point must be the base's, to within 1 m.
void place_uavs_at_bases(ScenarioSpec& spec, const std::vector<GeoPoint>& uavs,
                         const std::string& file) {
  for (std::size_t k = 0; k < spec.uavs.size(); ++k) {
    UavSpec& u = spec.uavs[k];
    if (!u.base) continue;
    const auto base = std::find_if(spec.bases.begin(), spec.bases.end(),
                                   [&](const RefillPointSpec& b) { return b.id == *u.base; });
    const std::string where = feature_path(uavs[k].feature);
    if (base == spec.bases.end())
      throw InputError(file + ": " + where + ".properties.base names no base (got " +
                       show(json(*u.base)) + ")");
    if (std::hypot(base->x - u.x, base->y - u.y) > kAtBaseTolerance_m)
      throw InputError(file + ": " + where + ".geometry.coordinates is not the position of base " +
                       show(json(base->id)) + " (" +
                       format_number(std::hypot(base->x - u.x, base->y - u.y), "%.0f") +
                       " m away)");
    u.x = base->x;
    u.y = base->y;
  }
}

}  // namespace

ScenarioSpec parse_geojson_scenario(const json& doc, const std::string& file, GeoContext* geo) {
  const Fields top(doc, file, "");
  const std::string type = required_string(top, "type");
  if (type != "FeatureCollection")
    top.fail("type", "must be \"FeatureCollection\" (got " + show(type) + ")");
  ScenarioSpec spec;
  ReadFeatures read{spec, {}, {}, parse_collection_properties(doc, top, file), 0, {}};
  const json& features = top.array("features", kMaxFeatures);
  for (std::size_t k = 0; k < features.size(); ++k) read_feature(features[k], file, k, read);
  check_counts(top, read);
  std::vector<std::string> warnings;
  const MissionValues mission = read.mission.value_or(MissionValues{});
  apply_mission(mission, file, spec, warnings);
  if (!mission.t0_utc_warning.empty()) warnings.push_back(mission.t0_utc_warning);
  if (!read.cut_names.empty()) {
    std::string names;
    for (const std::string& n : read.cut_names) names += (names.empty() ? "" : ", ") + n;
    warnings.push_back(file + ": read " + names +
                       " (names a Shapefile cut to 10 characters; docs/geo.md)");
  }
  settle_feature_ids(spec, read.fires, read.uavs, read.bases, read.waters, file);
  LocalProjection projection = place_on_plane(read, file);
  place_uavs_at_bases(spec, read.uavs, file);
  check_refills_reachable(spec, file);
  if (geo) {
    geo->projection = std::move(projection);
    geo->warnings = std::move(warnings);
    geo->t0_utc = mission.t0_utc;
  }
  return spec;
}

namespace {

// parse_geojson_scenario, its warnings printed on stderr (into `geo` too, when given).
ScenarioSpec parse_geojson_warning(const json& doc, const std::string& label, GeoContext* geo) {
  GeoContext local;
  GeoContext& context = geo ? *geo : local;
  ScenarioSpec spec = parse_geojson_scenario(doc, label, &context);
  for (const std::string& w : context.warnings) std::cerr << "warning: " << one_line(w) << "\n";
  return spec;
}

// The extension of `path`, lower case (".geojson", ".gpkg", ...).
std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

ScenarioSpec read_geojson_scenario(const std::string& path, GeoContext* geo) {
  return parse_geojson_warning(read_json_file(path), input_label(path), geo);
}

std::vector<Asset> parse_assets(const json& doc, const std::string& file) {
  const Fields top(doc, file, "");
  const std::string type = required_string(top, "type");
  if (type != "FeatureCollection")
    top.fail("type", "must be \"FeatureCollection\" (got " + show(type) + ")");
  const json& features = top.array("features", kMaxFeatures);
  if (features.empty()) top.fail("features", "has no asset (a Point feature with a weight)");
  std::vector<Asset> assets;
  for (std::size_t k = 0; k < features.size(); ++k) {
    const std::string where = feature_path(k);
    const Fields feature(features[k], file, where);
    const json properties_json = without_nulls(feature.object("properties"));
    const Fields properties(properties_json, file, where + ".properties");
    Asset a;
    a.at = parse_point_geometry(feature, file, where);
    a.weight = properties.positive("weight");
    if (a.weight > kMaxAssetWeight)
      properties.fail("weight",
                      "must be at most 1e5 (got " + show(properties_json["weight"]) + ")");
    a.radius_m = properties.positive("radius");
    a.name = properties.has("name") ? properties.optional_id("name").value_or("") : "";
    assets.push_back(std::move(a));
  }
  return assets;
}

std::vector<Asset> read_assets_file(const std::string& path) {
  return parse_assets(read_json_file(path), input_label(path));
}

std::vector<GeoRefillPoint> parse_water_points(const json& doc, const std::string& file) {
  const Fields top(doc, file, "");
  const std::string type = required_string(top, "type");
  if (type != "FeatureCollection")
    top.fail("type", "must be \"FeatureCollection\" (got " + show(type) + ")");
  const json& features = top.array("features", kMaxFeatures);
  std::vector<GeoRefillPoint> points;
  for (std::size_t k = 0; k < features.size(); ++k) {
    const std::string where = feature_path(k);
    const Fields feature(features[k], file, where);
    const json properties_json =
        feature.has("properties") && !features[k].at("properties").is_null()
            ? without_nulls(feature.object("properties"))
            : json::object();
    const Fields properties(properties_json, file, where + ".properties");
    GeoRefillPoint p;
    p.at = parse_point_geometry(feature, file, where);
    p.id = parse_id(feature, properties);
    if (properties.has("refill_s")) p.refill_s = properties.time_or_zero("refill_s");
    points.push_back(std::move(p));
  }
  return points;
}

std::vector<GeoRefillPoint> read_water_points_file(const std::string& path) {
  return parse_water_points(read_json_file(path), input_label(path));
}

bool is_geojson_path(const std::string& path) { return lower_extension(path) == ".geojson"; }

namespace {

// A FeatureCollection is GeoJSON, whatever the file is called: stdin has no name to tell the
// formats apart, and a GeoJSON file saved as .json (GIS tools offer that name) is still one.
ScenarioSpec scenario_from_document(const json& doc, const std::string& label, GeoContext* geo) {
  if (doc.is_object() && doc.value("type", json()) == "FeatureCollection")
    return parse_geojson_warning(doc, label, geo);
  if (geo) *geo = GeoContext{};
  return parse_scenario(doc, label);
}

// A scenario in a GIS format garst does not read (a GeoPackage, a Shapefile, KML, a CSV) is
// refused by its name with the conversion that makes it readable, before a JSON parser calls
// its first byte a syntax error.
void check_json_like(const std::string& path) {
  if (is_stdio(path)) return;
  const std::string ext = lower_extension(path);
  const std::string stem = std::filesystem::path(path).replace_extension(".geojson").string();
  if (ext == ".gpkg" || ext == ".shp" || ext == ".kml" || ext == ".kmz" || ext == ".gml")
    throw InputError(one_line(path) + ": garst reads scenarios as JSON or GeoJSON, not " + ext +
                     "; convert it first: ogr2ogr -f GeoJSON " + one_line(stem) + " " +
                     one_line(path) + " (docs/geo.md)");
  if (ext == ".csv")
    throw InputError(
        one_line(path) +
        ": a CSV is not a scenario; for NASA FIRMS detections run garst import-firms " +
        one_line(path) + " --uav LON,LAT -o scenario.geojson (docs/geo.md)");
}

}  // namespace

ScenarioSpec read_any_scenario(const std::string& path, GeoContext* geo) {
  if (is_geojson_path(path)) return read_geojson_scenario(path, geo);
  check_json_like(path);
  return scenario_from_document(read_json_file(path), input_label(path), geo);
}

// ---- the plan ------------------------------------------------------------------------------

namespace {

json position(const LocalProjection& projection, double x, double y) {
  return map_position(projection, {x, y});
}

json point_geometry(json coordinates) {
  return {{"type", "Point"}, {"coordinates", std::move(coordinates)}};
}

json feature(json geometry, json properties) {
  return {{"type", "Feature"},
          {"geometry", std::move(geometry)},
          {"properties", std::move(properties)}};
}

json route_feature(const Scenario& s, const LocalProjection& projection, const Evaluation& e,
                   int uav) {
  const UavSpec& base = s.spec().uavs[uav];
  json line = json::array({position(projection, base.x, base.y)});
  json served = json::array(), skipped = json::array(), stops = json::array();
  double end = 0, quench = 0;
  for (const Task& t : e.schedule) {  // the evaluator lists each UAV's tasks in route order
    if (t.uav != uav) continue;
    if (!t.feasible) {
      skipped.push_back(s.spec().fires[t.fire].id);
      continue;
    }
    const FireSpec& f = s.spec().fires[t.fire];
    if (!s.has_supplies()) line.push_back(position(projection, f.x, f.y));
    served.push_back(f.id);
    end = t.end_s;
    quench += t.quench_s;
  }
  if (s.has_supplies()) {  // the line through every place flown to, stops included, in order
    for (const Leg& leg : e.legs_of(uav)) {
      const auto [x, y] = place_position(s, uav, leg.to);
      line.push_back(position(projection, x, y));
      if (leg.to.is_point()) stops.push_back(s.point(leg.to.index).id);
    }
  }
  json properties = {{"role", "route"},
                     {"uav", base.id},
                     {"uav_index", uav},
                     {"start_s", s.available(uav)},
                     {"end_s", end},
                     {"quench_s", quench},
                     {"served_count", served.size()},
                     {"fires", served},
                     {"skipped", skipped}};
  if (s.has_supplies()) properties["stops"] = stops;
  // RFC 7946 wants two or more positions in a LineString: a UAV that serves nothing is its base.
  json geometry = line.size() >= 2 ? json{{"type", "LineString"}, {"coordinates", line}}
                                   : point_geometry(line[0]);
  return feature(std::move(geometry), std::move(properties));
}

json fire_feature(const Scenario& s, const LocalProjection& projection, const Task* task,
                  int fire) {
  const FireSpec& f = s.spec().fires[fire];
  json p = {{"role", "fire"},
            {"id", f.id},
            {"fire_index", fire},
            {"appears_s", f.appears_s},
            {"initial_area_m2", f.initial_area},
            {"initial_radius_m", std::sqrt(f.initial_area / std::numbers::pi)},
            {"served", task != nullptr && task->feasible},
            {"status", task == nullptr  ? "unassigned"
                       : task->feasible ? "served"
                                        : "too_late"},
            {"uav", task ? json(s.spec().uavs[task->uav].id) : json(nullptr)},
            {"deadline_s", task ? json(s.deadline(task->uav, fire)) : json(nullptr)}};
  const bool served = task != nullptr && task->feasible;
  p["arrival_s"] = served ? json(task->start_s) : json(nullptr);
  p["quench_s"] = served ? json(task->quench_s) : json(nullptr);
  p["end_s"] = served ? json(task->end_s) : json(nullptr);
  p["arrival_area_m2"] = served ? json(task->start_area_m2) : json(nullptr);
  if (f.wind_speed) p["wind_speed"] = *f.wind_speed;  // as the scenario gave them
  if (f.wind_from_deg) p["wind_from_deg"] = *f.wind_from_deg;
  if (f.priority) p["priority"] = *f.priority;
  return feature(point_geometry(position(projection, f.x, f.y)), std::move(p));
}

// A plan with crews (docs/model.md#crews): the fire as its crew saw it, from the evaluator's own
// record of it. `uav` is the first member to spray, `crew` every member in that order; the times
// run from the first spray to the fire out; the reason says why nobody put it out. A fire's
// deadline is one UAV's: given for a crew of one, null for a larger crew.
void describe_crew_fire(const Scenario& s, const FireOutcome& outcome, const Task* task, json& p) {
  json crew = json::array();
  for (const int u : outcome.crew) crew.push_back(s.spec().uavs[u].id);
  const bool sent = task != nullptr;
  p["served"] = outcome.served;
  p["status"] = outcome.served ? "served" : sent ? "too_late" : "unassigned";
  p["uav"] = crew.empty() ? json(nullptr) : crew[0];
  p["crew"] = crew;
  p["crew_size"] = crew.size();
  p["smallest_team"] = outcome.smallest_team;
  p["reason"] =
      outcome.served ? json(nullptr) : json(std::string(name_of(kUnservedReasons, outcome.reason)));
  p["deadline_s"] =
      sent && outcome.crew.size() <= 1 ? json(s.deadline(task->uav, task->fire)) : json(nullptr);
  const bool sprayed = outcome.served && !outcome.spray_changes.empty();
  p["arrival_s"] = outcome.served ? json(outcome.first_spray_s) : json(nullptr);
  p["quench_s"] = outcome.served ? json(outcome.out_s - outcome.first_spray_s) : json(nullptr);
  p["end_s"] = outcome.served ? json(outcome.out_s) : json(nullptr);
  p["arrival_area_m2"] = sprayed ? json(outcome.spray_changes.front().area_m2) : json(nullptr);
}

}  // namespace

json map_position(const LocalProjection& projection, PlanePoint p) {
  const LonLat q = projection.inverse(p);
  return json::array({round_degrees(q.lon), round_degrees(q.lat)});
}

json mission_feature(json properties) {
  properties["role"] = "mission";
  return {{"type", "Feature"}, {"geometry", nullptr}, {"properties", std::move(properties)}};
}

json feature_collection(json features) {
  return {{"type", "FeatureCollection"}, {"features", std::move(features)}};
}

json plan_to_geojson(const Scenario& s, const GeoContext& geo, const Evaluation& evaluation,
                     const PlanInfo& info) {
  std::vector<const Task*> task_of(s.num_fires(), nullptr);
  for (const Task& t : evaluation.schedule) task_of[t.fire] = &t;
  json features = json::array();
  for (int i = 0; i < s.num_uavs(); ++i)
    features.push_back(route_feature(s, *geo.projection, evaluation, i));
  for (int k = 0; k < s.num_points(); ++k) {  // docs/geo.md#bases-and-water-points
    const RefillPointSpec& p = s.point(k);
    features.push_back(feature(
        point_geometry(position(*geo.projection, p.x, p.y)),
        {{"role", s.is_base(k) ? "base" : "water_point"}, {"id", p.id}, {"refill_s", p.refill_s}}));
  }
  for (int j = 0; j < s.num_fires(); ++j) {
    features.push_back(fire_feature(s, *geo.projection, task_of[j], j));
    if ((evaluation.crews || s.has_supplies()) && !evaluation.fires.empty())
      describe_crew_fire(s, evaluation.fires[j], task_of[j], features.back()["properties"]);
  }
  // Flat properties (GIS tables have no nested fields): the mission, then the metrics.
  json mission = {{"name", s.spec().name},
                  {"speed", s.spec().speed},
                  {"quench_rate", s.spec().quench_rate},
                  {"spread_rate", s.spec().spread_rate},
                  {"solver", info.solver},
                  {"seed", seed_to_json(info.seed)},
                  {"projection", geo.projection->definition()}};
  mission.update(metrics_to_json(evaluation.metrics));
  features.push_back(mission_feature(std::move(mission)));
  return feature_collection(std::move(features));
}

void require_projection(const GeoContext& geo, const std::string& option) {
  if (!geo.projection)
    throw InputError(option +
                     " needs a .geojson scenario: a plain JSON scenario has no longitude/latitude "
                     "to draw the plan with");
}

}  // namespace garst::io
