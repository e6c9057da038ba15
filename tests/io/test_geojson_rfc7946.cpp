// Every GeoJSON garst writes is valid RFC 7946 (checked by a validator written here from the
// RFC's text, not from garst's writer), the mission parameters survive the GIS tools (ogr2ogr
// through GeoPackage and KML and back: the same scenario, the same plan), and a default taken
// for a value the file does not give is said on stderr.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "garst/io/firms.hpp"
#include "garst/io/geojson.hpp"
#include "garst/io/json_fields.hpp"
#include "garst/io/scenario_io.hpp"
#include "garst/solvers/solver.hpp"
#include "garst/util/random.hpp"
#include "io/geo_test_support.hpp"
#include "support/run.hpp"

namespace garst::io {
namespace {

using nlohmann::json;
using test::TempDir;

// ---- an RFC 7946 validator, for what garst's files use --------------------------------------

void check_position(const json& p, const std::string& where, std::vector<std::string>& problems) {
  // §3.1.1: longitude, latitude, optional altitude, numbers; WGS 84 ranges (§4).
  if (!p.is_array() || p.size() < 2 || p.size() > 3) {
    problems.push_back(where + ": a position has two or three numbers");
    return;
  }
  for (const json& x : p)
    if (!x.is_number() || !std::isfinite(x.get<double>()))
      problems.push_back(where + ": a position holds finite numbers");
  if (!p[0].is_number() || !p[1].is_number()) return;
  if (std::abs(p[0].get<double>()) > 180) problems.push_back(where + ": longitude beyond ±180");
  if (std::abs(p[1].get<double>()) > 90) problems.push_back(where + ": latitude beyond ±90");
}

void check_geometry(const json& g, const std::string& where, std::vector<std::string>& problems) {
  if (g.is_null()) return;  // §3.2: an unlocated feature
  if (!g.is_object() || !g.contains("type") || !g.contains("coordinates")) {
    problems.push_back(where + ": a geometry has type and coordinates");
    return;
  }
  const std::string type = g["type"].is_string() ? g["type"].get<std::string>() : "";
  const json& c = g["coordinates"];
  if (type == "Point") {
    check_position(c, where, problems);
  } else if (type == "LineString") {  // §3.1.4: two or more positions
    if (!c.is_array() || c.size() < 2)
      problems.push_back(where + ": a LineString has 2+ positions");
    for (const json& p : c) check_position(p, where, problems);
  } else {
    problems.push_back(where + ": geometry type " + type + " is not one garst writes");
  }
}

// The problems of `doc` as an RFC 7946 FeatureCollection; empty when it is valid.
std::vector<std::string> rfc7946_problems(const json& doc) {
  std::vector<std::string> problems;
  if (doc.value("type", "") != "FeatureCollection") problems.push_back("type FeatureCollection");
  // §7.1: "properties" (and "geometry") in a FeatureCollection change its semantics: forbidden.
  for (const char* member : {"properties", "geometry", "coordinates"})
    if (doc.contains(member)) problems.push_back(std::string("FeatureCollection has ") + member);
  if (!doc.contains("features") || !doc["features"].is_array()) {
    problems.push_back("features is an array");
    return problems;
  }
  for (std::size_t k = 0; k < doc["features"].size(); ++k) {
    const json& f = doc["features"][k];
    const std::string where = "features[" + std::to_string(k) + "]";
    // §3.2: type "Feature", a geometry member (object or null), a properties member (object or
    // null), and no "features" (that would make it a collection).
    if (f.value("type", "") != "Feature") problems.push_back(where + ": type Feature");
    if (!f.contains("geometry")) problems.push_back(where + ": has geometry");
    if (!f.contains("properties") || !(f["properties"].is_object() || f["properties"].is_null()))
      problems.push_back(where + ": properties is an object or null");
    if (f.contains("features")) problems.push_back(where + ": a Feature has no features");
    if (f.contains("id") && !f["id"].is_string() && !f["id"].is_number())
      problems.push_back(where + ": id is a string or a number");
    if (f.contains("geometry")) check_geometry(f["geometry"], where, problems);
  }
  return problems;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

TEST(Rfc7946Validator, RejectsWhatTheRfcForbids) {  // the validator itself can fail
  const json old_layout = json::parse(R"({"type": "FeatureCollection",
    "properties": {"spread_rate": 0.07}, "features": []})");
  EXPECT_FALSE(rfc7946_problems(old_layout).empty());
  const json bad = json::parse(R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [38.5, -122.4]}},
    {"type": "Feature", "properties": {}, "geometry": {"type": "LineString", "coordinates": [[0, 0]]}},
    {"type": "Feature", "properties": {}, "geometry": {"type": "Circle", "coordinates": [0, 0]}}]})");
  EXPECT_EQ(rfc7946_problems(bad).size(), 3u) << joined(rfc7946_problems(bad));
}

// A mission with every kind of value a scenario holds, none at its default, in the layout garst
// writes: per-UAV speed and quench rate, release and loss times, a fire given by area, one with
// its own spread rate and a report time, ids of both kinds.
json full_scenario() {
  return feature_collection(
      {test::point_feature(-122.70, 38.44, {{"role", "uav"}, {"id", "santa-rosa"}}),
       test::point_feature(-122.55, 38.50,
                           {{"role", "uav"},
                            {"id", 12},
                            {"speed", 31.5},
                            {"quench_rate", 17.25},
                            {"available_s", 40},
                            {"lost_s", 900}}),
       test::point_feature(-122.60, 38.47,
                           {{"role", "fire"}, {"radius", 9.123456789}, {"id", "glass"}}),
       test::point_feature(
           -122.58, 38.52,
           {{"role", "fire"}, {"area", 412.5}, {"spread_rate", 0.0812345}, {"appears_s", 120}}),
       test::point_feature(-122.66, 38.49, {{"role", "fire"}, {"radius", 6}, {"id", 7}}),
       test::point_feature(-122.64, 38.45, {{"role", "fire"}, {"radius", 11.5}, {"id", "f-4"}}),
       mission_feature(
           {{"name", "full"}, {"speed", 23.5}, {"quench_rate", 21.75}, {"spread_rate", 0.0531}})});
}

TEST(GeoJsonMission, TheMissionFeatureIsReadAndTheOldLayoutToo) {
  GeoContext geo;
  const ScenarioSpec spec = parse_geojson_scenario(full_scenario(), "f.geojson", &geo);
  EXPECT_EQ(spec.name, "full");
  EXPECT_EQ(spec.speed, 23.5);
  EXPECT_EQ(spec.quench_rate, 21.75);
  EXPECT_EQ(spec.spread_rate, 0.0531);
  EXPECT_EQ(spec.fires.size(), 4u);  // the mission feature is neither a fire nor a UAV
  EXPECT_TRUE(geo.warnings.empty()) << joined(geo.warnings);

  json old = full_scenario();
  old["features"].erase(old["features"].size() - 1);
  old["properties"] = {{"name", "old"}, {"speed", 24}, {"quench_rate", 19}, {"spread_rate", 0.06}};
  const ScenarioSpec o = parse_geojson_scenario(old, "old.geojson", &geo);
  EXPECT_EQ(o.name, "old");
  EXPECT_EQ(o.speed, 24);
  EXPECT_EQ(o.quench_rate, 19);
  EXPECT_EQ(o.spread_rate, 0.06);
  EXPECT_TRUE(geo.warnings.empty()) << joined(geo.warnings);
}

TEST(GeoJsonMission, EachDefaultTakenIsOneWarningNamingFileAndField) {
  json doc = full_scenario();
  doc["features"].back()["properties"].erase("spread_rate");
  GeoContext geo;
  EXPECT_EQ(parse_geojson_scenario(doc, "m.geojson", &geo).spread_rate, kDefaultSpreadRate);
  ASSERT_EQ(geo.warnings.size(), 1u) << joined(geo.warnings);
  EXPECT_EQ(geo.warnings[0],
            "m.geojson: spread_rate is not given (not in features[6].properties): using the "
            "default 0.07 m/s");

  doc["features"].erase(doc["features"].size() - 1);  // no mission at all: three defaults
  parse_geojson_scenario(doc, "m.geojson", &geo);
  ASSERT_EQ(geo.warnings.size(), 3u) << joined(geo.warnings);
  EXPECT_EQ(geo.warnings[0],
            "m.geojson: speed is not given (no mission feature): using the default 20 m/s");

  // A default nothing uses is no warning: every fire with its own spread rate, every UAV with
  // its own speed and quench rate.
  for (json& f : doc["features"]) {
    json& p = f["properties"];
    if (p["role"] == "fire") p["spread_rate"] = 0.1;
    if (p["role"] == "uav") {
      p["speed"] = 20;
      p["quench_rate"] = 20;
    }
  }
  parse_geojson_scenario(doc, "m.geojson", &geo);
  EXPECT_TRUE(geo.warnings.empty()) << joined(geo.warnings);
}

// t0_utc is provenance (docs/geo.md): read by the one scenario reader into GeoContext for the
// viewer's clock, from the mission feature or the old collection properties; a value that is
// not a UTC time is left out with one warning, never refused.
TEST(GeoJsonMission, TheWallClockOfTimeZeroIsReadOrLeftOutWithAWarning) {
  json doc = full_scenario();
  GeoContext geo;
  parse_geojson_scenario(doc, "t.geojson", &geo);
  EXPECT_EQ(geo.t0_utc, "");  // none given: none, and no warning
  EXPECT_TRUE(geo.warnings.empty()) << joined(geo.warnings);

  doc["features"].back()["properties"]["t0_utc"] = "2020-09-30T05:45Z";
  parse_geojson_scenario(doc, "t.geojson", &geo);
  EXPECT_EQ(geo.t0_utc, "2020-09-30T05:45Z");
  EXPECT_TRUE(geo.warnings.empty()) << joined(geo.warnings);

  json old = full_scenario();
  old["features"].erase(old["features"].size() - 1);
  old["properties"] = {{"name", "old"},
                       {"speed", 24},
                       {"quench_rate", 19},
                       {"spread_rate", 0.06},
                       {"t0_utc", "2021-01-02T03:04:05Z"}};
  parse_geojson_scenario(old, "old.geojson", &geo);
  EXPECT_EQ(geo.t0_utc, "2021-01-02T03:04:05Z");

  // As GDAL hands a datetime field back (GeoPackage, KML), normalised to what garst writes.
  for (const char* gis : {"2020-09-30T05:45:00", "2020/09/30 05:45:00", "2020-09-30 05:45+00"}) {
    doc["features"].back()["properties"]["t0_utc"] = gis;
    parse_geojson_scenario(doc, "t.geojson", &geo);
    EXPECT_EQ(geo.t0_utc, "2020-09-30T05:45Z") << gis;
    EXPECT_TRUE(geo.warnings.empty()) << joined(geo.warnings);
  }
  doc["features"].back()["properties"]["t0_utc"] = "2020/09/30 05:45:07";
  parse_geojson_scenario(doc, "t.geojson", &geo);
  EXPECT_EQ(geo.t0_utc, "2020-09-30T05:45:07Z");

  for (const json& bad :
       {json("2020-09-30 05:45+02"), json(1601444700), json("05:45Z"), json("2020/09-30T05:45Z")}) {
    doc["features"].back()["properties"]["t0_utc"] = bad;
    parse_geojson_scenario(doc, "t.geojson", &geo);
    EXPECT_EQ(geo.t0_utc, "") << bad;
    ASSERT_EQ(geo.warnings.size(), 1u) << joined(geo.warnings);
    EXPECT_EQ(geo.warnings[0], "t.geojson: features[6].properties.t0_utc " + bad.dump() +
                                   " is not a UTC time YYYY-MM-DDThh:mmZ; it is left out (the "
                                   "viewer shows mission time only)");
  }
}

TEST(GeoJsonMission, SolvePrintsTheWarningOnStderr) {
  TempDir dir;
  json doc = full_scenario();
  doc["features"].erase(doc["features"].size() - 1);
  doc["features"][0]["properties"]["speed"] = 20;
  doc["features"][1]["properties"].erase("speed");
  const std::string file = dir.write("m.geojson", doc.dump());
  const auto r = test::garst("solve " + file + " --solver greedy -q -o " + dir.file("s.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning: " + file + ": spread_rate is not given"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("warning: " + file + ": speed is not given"), std::string::npos) << r.err;
}

TEST(GeoJsonMission, NullPropertiesAreAbsent) {  // what GIS tools write for a missing field
  json doc = full_scenario();
  for (json& f : doc["features"])
    for (const char* key : {"radius", "area", "speed", "quench_rate", "name", "id"})
      if (!f["properties"].contains(key)) f["properties"][key] = nullptr;
  const ScenarioSpec a = parse_geojson_scenario(doc, "f.geojson");
  const ScenarioSpec b = parse_geojson_scenario(full_scenario(), "f.geojson");
  EXPECT_EQ(scenario_to_json(a), scenario_to_json(b));
}

// ---- what garst writes -----------------------------------------------------------------------

const std::string kFirmsCsv =
    std::string(GARST_SOURCE_DIR) + "/data/firms/modis_usa_2020-09-30.csv";

std::string import_norcal(const TempDir& dir) {
  const std::string out = dir.file("norcal.geojson");
  const auto r = test::garst("import-firms " + kFirmsCsv +
                             " --bbox=-123,38,-122,39 --uav=-122.435,38.578 --uav=-122.579,38.579"
                             " --uav=-122.470,38.505 -o " +
                             out);
  if (r.status != 0) throw std::runtime_error(r.err);
  return out;
}

TEST(Rfc7946, EveryGeoJsonGarstWritesIsValid) {
  TempDir dir;
  const std::string scenario = dir.write("full.geojson", full_scenario().dump());
  const auto solved = test::garst("solve " + scenario + " --solver greedy -q -o " +
                                  dir.file("s.json") + " --geojson " + dir.file("plan.geojson"));
  ASSERT_EQ(solved.status, 0) << solved.err;
  const std::string bundled =
      std::string(GARST_SOURCE_DIR) + "/data/firms-norcal-2020-09-30.geojson";
  for (const std::string& file : {dir.file("plan.geojson"), import_norcal(dir), bundled}) {
    const json doc = read_json_file(file);
    EXPECT_TRUE(rfc7946_problems(doc).empty()) << file << "\n" << joined(rfc7946_problems(doc));
  }
}

// ---- through the GIS tools and back -----------------------------------------------------------

bool near(double a, double b) {
  return std::abs(a - b) <= 1e-13 * std::max(std::abs(a), std::abs(b));
}

bool near(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || near(*a, *b));
}

// Every value of the two scenarios equal, numbers to 13 digits (KML keeps 15).
void expect_same_scenario(const ScenarioSpec& a, const ScenarioSpec& b, const std::string& via) {
  EXPECT_EQ(a.name, b.name) << via;
  EXPECT_TRUE(near(a.speed, b.speed) && near(a.quench_rate, b.quench_rate) &&
              near(a.spread_rate, b.spread_rate))
      << via;
  ASSERT_EQ(a.uavs.size(), b.uavs.size()) << via;
  ASSERT_EQ(a.fires.size(), b.fires.size()) << via;
  for (std::size_t i = 0; i < a.uavs.size(); ++i) {
    const UavSpec &u = a.uavs[i], &v = b.uavs[i];
    EXPECT_EQ(u.id, v.id) << via;
    EXPECT_TRUE(std::abs(u.x - v.x) < 1e-6 && std::abs(u.y - v.y) < 1e-6) << via << " uav " << i;
    EXPECT_TRUE(near(u.speed, v.speed) && near(u.quench_rate, v.quench_rate) &&
                near(u.available_s, v.available_s) && near(u.lost_s, v.lost_s))
        << via << " uav " << i;
  }
  for (std::size_t j = 0; j < a.fires.size(); ++j) {
    const FireSpec &f = a.fires[j], &g = b.fires[j];
    EXPECT_EQ(f.id, g.id) << via;
    EXPECT_TRUE(std::abs(f.x - g.x) < 1e-6 && std::abs(f.y - g.y) < 1e-6) << via << " fire " << j;
    EXPECT_TRUE(near(f.initial_area, g.initial_area) && near(f.radius, g.radius) &&
                near(f.spread_rate, g.spread_rate) && near(f.appears_s, g.appears_s))
        << via << " fire " << j;
  }
}

Evaluation greedy_plan(const ScenarioSpec& spec, Routes& routes) {
  const Scenario s(spec);
  Rng rng(1);
  routes = make_solver("greedy")->solve(s, rng, {}).routes;
  return evaluate(s, routes);
}

// The original and its trips through ogr2ogr: the same scenario, no warning, the same plan.
void expect_round_trips_keep_everything(const TempDir& dir, const std::string& original) {
  GeoContext geo;
  const ScenarioSpec spec = parse_geojson_scenario(read_json_file(original), "o", &geo);
  ASSERT_TRUE(geo.warnings.empty()) << joined(geo.warnings);
  const std::string t0_utc = geo.t0_utc;  // a FIRMS import's wall clock of t = 0
  Routes routes;
  const Evaluation plan = greedy_plan(spec, routes);
  const std::vector<std::pair<std::string, std::string>> trips = {{"GPKG", "gpkg"}, {"KML", "kml"}};
  for (const auto& [driver, ext] : trips) {
    const std::string there = dir.file("trip." + ext), back = dir.file("back-" + ext + ".geojson");
    const auto out = test::run("ogr2ogr -f " + driver + " " + there + " " + original);
    ASSERT_EQ(out.status, 0) << out.err;
    const auto in = test::run("ogr2ogr -f GeoJSON " + back + " " + there);
    ASSERT_EQ(in.status, 0) << in.err;
    const ScenarioSpec tripped = parse_geojson_scenario(read_json_file(back), back, &geo);
    EXPECT_TRUE(geo.warnings.empty()) << driver << "\n" << joined(geo.warnings);
    EXPECT_EQ(geo.t0_utc, t0_utc) << driver;
    expect_same_scenario(spec, tripped, driver);
    Routes tripped_routes;
    const Evaluation tripped_plan = greedy_plan(tripped, tripped_routes);
    EXPECT_EQ(tripped_routes, routes) << driver;
    EXPECT_EQ(tripped_plan.metrics.infeasible, plan.metrics.infeasible) << driver;
    EXPECT_NEAR(tripped_plan.metrics.total_quench_time_s, plan.metrics.total_quench_time_s,
                1e-9 * plan.metrics.total_quench_time_s)
        << driver;
  }
}

TEST(OgrRoundTrip, GeoPackageAndKmlKeepEveryValueOfAScenario) {
  if (!test::on_path("ogr2ogr")) GTEST_SKIP() << "ogr2ogr (gdal-bin) is not installed";
  TempDir dir;
  expect_round_trips_keep_everything(dir, dir.write("full.geojson", full_scenario().dump()));
}

// A Shapefile keeps 10 characters of a field's name: spread_rate comes back as spread_rat
// (issue 24: a fire's own spread rate was silently lost). Read under its full name, with one
// warning naming every such field, the trip gives back the same plan.
TEST(OgrRoundTrip, AShapefilesCutNamesAreReadAsTheFieldsTheyCut) {
  if (!test::on_path("ogr2ogr")) GTEST_SKIP() << "ogr2ogr (gdal-bin) is not installed";
  TempDir dir;
  const std::string original = dir.write("full.geojson", full_scenario().dump());
  GeoContext geo;
  const ScenarioSpec spec = parse_geojson_scenario(read_json_file(original), "o", &geo);
  ASSERT_TRUE(std::any_of(spec.fires.begin(), spec.fires.end(),
                          [](const FireSpec& f) { return f.spread_rate.has_value(); }));
  const std::string shp = dir.file("trip.shp"), back = dir.file("back.geojson");
  ASSERT_EQ(test::run("ogr2ogr -f 'ESRI Shapefile' " + shp + " " + original).status, 0);
  ASSERT_EQ(test::run("ogr2ogr -f GeoJSON " + back + " " + shp).status, 0);
  const json tripped_doc = read_json_file(back);
  ASSERT_TRUE(tripped_doc["features"][0]["properties"].contains("spread_rat"));
  const ScenarioSpec tripped = parse_geojson_scenario(tripped_doc, "back.geojson", &geo);
  ASSERT_EQ(geo.warnings.size(), 1u) << joined(geo.warnings);
  EXPECT_NE(geo.warnings[0].find("spread_rat as spread_rate"), std::string::npos)
      << geo.warnings[0];
  EXPECT_NE(geo.warnings[0].find("cut to 10 characters"), std::string::npos) << geo.warnings[0];
  ASSERT_EQ(tripped.fires.size(), spec.fires.size());
  for (std::size_t j = 0; j < spec.fires.size(); ++j)
    EXPECT_EQ(tripped.fires[j].spread_rate.has_value(), spec.fires[j].spread_rate.has_value()) << j;
  Routes routes, tripped_routes;
  greedy_plan(spec, routes);
  greedy_plan(tripped, tripped_routes);
  EXPECT_EQ(tripped_routes, routes);
}

// The case of issue 12: a FIRMS import at a spread rate other than the default kept 156 fires
// unserved; after GDAL dropped the collection's properties it read back at 0.07 m/s.
TEST(OgrRoundTrip, AFirmsImportAtItsOwnSpreadRateKeepsItsPlan) {
  if (!test::on_path("ogr2ogr")) GTEST_SKIP() << "ogr2ogr (gdal-bin) is not installed";
  TempDir dir;
  json doc = read_json_file(import_norcal(dir));
  json& mission = doc["features"].back()["properties"];
  ASSERT_EQ(mission["role"], "mission");
  ASSERT_TRUE(mission.contains("t0_utc"));  // the trips must keep the viewer's wall clock too
  mission["spread_rate"] = 0.05;
  expect_round_trips_keep_everything(dir, dir.write("norcal-005.geojson", doc.dump()));
}

}  // namespace
}  // namespace garst::io
