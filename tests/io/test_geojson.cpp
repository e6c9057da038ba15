// GeoJSON scenarios and plans: parsing against hand-written files, errors in the one-line
// style, projection accuracy against an independent geodesic (Vincenty), position round trips,
// and a real GIS client (ogrinfo) reading the plan that `garst solve --geojson` writes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "garst/io/geojson.hpp"
#include "garst/io/kml.hpp"
#include "garst/util/error.hpp"
#include "io/geo_test_support.hpp"

namespace garst::io::geojson_test {  // named: the unity build batches io tests together
namespace {

using nlohmann::json;
using test::TempDir;

// Two UAV bases and three fires near Santa Rosa, California, tens of kilometres apart.
json norcal() {
  return {
      {"type", "FeatureCollection"},
      {"properties", {{"name", "norcal"}, {"speed", 25}, {"spread_rate", 0.05}}},
      {"features",
       {test::point_feature(-122.70, 38.44, {{"role", "uav"}, {"id", "santa-rosa"}}),
        test::point_feature(-122.29, 38.30, {{"role", "uav"}, {"speed", 30}, {"quench_rate", 15}}),
        test::point_feature(-122.50, 38.60, {{"role", "fire"}, {"radius", 10}, {"id", "glass"}}),
        test::point_feature(-122.10, 38.55,
                            {{"role", "fire"}, {"area", 500}, {"spread_rate", 0.08}}),
        test::point_feature(-122.90, 38.20, {{"role", "fire"}, {"radius", 5}, {"id", 7}})}}};
}

std::string error_of(const json& doc) {
  try {
    parse_geojson_scenario(doc, "f.geojson");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(GeoJsonScenario, ReadsFiresUavsMissionAndIds) {
  GeoContext geo;
  const ScenarioSpec spec = parse_geojson_scenario(norcal(), "f.geojson", &geo);
  EXPECT_EQ(spec.name, "norcal");
  EXPECT_EQ(spec.speed, 25);
  EXPECT_EQ(spec.quench_rate, kDefaultQuenchRate);  // not given: the documented default
  EXPECT_EQ(spec.spread_rate, 0.05);
  ASSERT_EQ(spec.uavs.size(), 2u);
  ASSERT_EQ(spec.fires.size(), 3u);
  EXPECT_FALSE(spec.uavs[0].speed);
  EXPECT_EQ(spec.uavs[1].speed, 30);
  EXPECT_EQ(spec.uavs[1].quench_rate, 15);
  EXPECT_DOUBLE_EQ(spec.fires[0].initial_area, std::numbers::pi * 100);
  EXPECT_EQ(spec.fires[1].initial_area, 500);
  EXPECT_EQ(spec.fires[1].spread_rate, 0.08);
  // The ids as the file gives them (an integer as its text), the defaults where it gives none.
  EXPECT_EQ(spec.fires[0].id, "glass");
  EXPECT_EQ(spec.fires[1].id, "fire-1");
  EXPECT_EQ(spec.fires[2].id, "7");
  EXPECT_EQ(spec.uavs[0].id, "santa-rosa");
  EXPECT_EQ(spec.uavs[1].id, "uav-1");
  // A default the file gives to another feature moves to the next free "-2", "-3", ...
  json taken = norcal();
  taken["features"][0]["properties"]["id"] = "fire-1";
  taken["features"][4]["properties"]["id"] = "uav-1";
  const ScenarioSpec moved = parse_geojson_scenario(taken, "f.geojson", nullptr);
  EXPECT_EQ(moved.fires[1].id, "fire-1-2");
  EXPECT_EQ(moved.uavs[1].id, "uav-1-2");
  EXPECT_EQ(moved.uavs[0].id, "fire-1");
  EXPECT_EQ(moved.fires[2].id, "uav-1");
  ASSERT_TRUE(geo.projection);
  // Centred on the data: the plane's origin lies inside the points' bounding box.
  EXPECT_GT(geo.projection->centre().lon, -122.9);
  EXPECT_LT(geo.projection->centre().lon, -122.1);
  EXPECT_GT(geo.projection->centre().lat, 38.2);
  EXPECT_LT(geo.projection->centre().lat, 38.6);
}

// A fire's wind (docs/model.md#wind-driven-fires) is read as in the JSON format, and the plan
// GeoJSON carries it back for the fires that have one.
TEST(GeoJsonScenario, ReadsAFiresWindAndThePlanCarriesIt) {
  json doc = norcal();
  doc["features"][3]["properties"]["wind_speed"] = 7;
  doc["features"][3]["properties"]["wind_from_deg"] = 90;
  GeoContext geo;
  const Scenario s(parse_geojson_scenario(doc, "f.geojson", &geo));
  EXPECT_EQ(s.spec().fires[1].wind_speed, 7);
  EXPECT_EQ(s.spec().fires[1].wind_from_deg, 90);
  EXPECT_FALSE(s.spec().fires[0].wind_speed.has_value());
  const json plan = plan_to_geojson(s, geo, evaluate(s, {{0}, {1, 2}}), {});
  int windy = 0;
  for (const json& f : plan["features"]) {
    if (f["properties"]["role"] != "fire") continue;
    if (f["properties"].contains("wind_speed")) {
      ++windy;
      EXPECT_EQ(f["properties"]["fire_index"], 1);
      EXPECT_EQ(f["properties"]["wind_speed"], 7.0);
      EXPECT_EQ(f["properties"]["wind_from_deg"], 90.0);
    }
  }
  EXPECT_EQ(windy, 1);
  doc["features"][3]["properties"]["wind_from_deg"] = -10;
  EXPECT_EQ(
      error_of(doc),
      "f.geojson: features[3].properties.wind_from_deg must be in [0, 360] degrees (got -10)");
}

TEST(GeoJsonScenario, MissionDefaultsWithoutCollectionProperties) {
  json doc = norcal();
  doc.erase("properties");
  const ScenarioSpec spec = parse_geojson_scenario(doc, "dir/map.geojson");
  EXPECT_EQ(spec.speed, 20);
  EXPECT_EQ(spec.quench_rate, 20);
  EXPECT_EQ(spec.spread_rate, 0.07);
  EXPECT_EQ(spec.name, "map");  // the file's stem
}

// Vincenty's published example (Survey Review 1975, geodesic "Flinders Peak to Buninyong"):
// 54 972.271 m. It checks the test's own geodesic before the projection is checked against it.
TEST(GeoJsonScenario, VincentyHelperMatchesPublishedExample) {
  const double lat1 = -(37 + 57 / 60.0 + 3.72030 / 3600), lon1 = 144 + 25 / 60.0 + 29.52440 / 3600;
  const double lat2 = -(37 + 39 / 60.0 + 10.15610 / 3600), lon2 = 143 + 55 / 60.0 + 35.38390 / 3600;
  EXPECT_NEAR(test::vincenty_distance(lon1, lat1, lon2, lat2), 54972.271, 0.001);
}

// Planar distances between every pair of points (10–80 km apart) agree with the geodesic to
// 0.1 % (the requirement); the projection's theory says about 1e-4 at these distances.
TEST(GeoJsonScenario, PlanarDistancesMatchGeodesicsToATenthOfAPercent) {
  const json doc = norcal();
  const ScenarioSpec spec = parse_geojson_scenario(doc, "f.geojson");
  std::vector<std::pair<double, double>> plane;  // uavs then fires, as in the file
  for (const auto& u : spec.uavs) plane.emplace_back(u.x, u.y);
  for (const auto& f : spec.fires) plane.emplace_back(f.x, f.y);
  std::vector<std::pair<double, double>> lonlat;
  for (const auto& f : doc["features"])
    lonlat.emplace_back(f["geometry"]["coordinates"][0], f["geometry"]["coordinates"][1]);
  double worst = 0;
  for (std::size_t a = 0; a < plane.size(); ++a)
    for (std::size_t b = a + 1; b < plane.size(); ++b) {
      const double planar =
          std::hypot(plane[a].first - plane[b].first, plane[a].second - plane[b].second);
      const double geodesic = test::vincenty_distance(lonlat[a].first, lonlat[a].second,
                                                      lonlat[b].first, lonlat[b].second);
      ASSERT_GT(geodesic, 10e3);
      worst = std::max(worst, std::abs(planar - geodesic) / geodesic);
    }
  EXPECT_LT(worst, 1e-3);
  EXPECT_LT(worst, 2e-4);  // what the (r/R)²/6 bound predicts for r ≤ 50 km, with margin
}

// A wider mission (points up to ~300 km from the centre) still stays within 0.1 %.
TEST(GeoJsonScenario, DistancesStayWithinATenthOfAPercentAt300Km) {
  json doc = {{"type", "FeatureCollection"},
              {"features",
               {test::point_feature(-124.0, 40.0, {{"role", "uav"}}),
                test::point_feature(-118.0, 40.0, {{"role", "fire"}, {"radius", 1}}),
                test::point_feature(-121.0, 42.5, {{"role", "fire"}, {"radius", 1}}),
                test::point_feature(-121.0, 37.5, {{"role", "fire"}, {"radius", 1}})}}};
  const ScenarioSpec spec = parse_geojson_scenario(doc, "f.geojson");
  const double planar =
      std::hypot(spec.fires[1].x - spec.fires[2].x, spec.fires[1].y - spec.fires[2].y);
  const double geodesic = test::vincenty_distance(-121.0, 42.5, -121.0, 37.5);
  EXPECT_NEAR(planar / geodesic, 1.0, 1e-3);
  const double across =
      std::hypot(spec.uavs[0].x - spec.fires[0].x, spec.uavs[0].y - spec.fires[0].y);
  EXPECT_NEAR(across / test::vincenty_distance(-124.0, 40.0, -118.0, 40.0), 1.0, 1e-3);
}

TEST(GeoJsonScenario, ProjectThenUnprojectReturnsThePositions) {
  const json doc = norcal();
  GeoContext geo;
  const ScenarioSpec spec = parse_geojson_scenario(doc, "f.geojson", &geo);
  const auto& features = doc["features"];
  for (std::size_t k = 0; k < 2; ++k) {
    const LonLat back = geo.projection->inverse({spec.uavs[k].x, spec.uavs[k].y});
    EXPECT_NEAR(back.lon, features[k]["geometry"]["coordinates"][0].get<double>(), 1e-9);
    EXPECT_NEAR(back.lat, features[k]["geometry"]["coordinates"][1].get<double>(), 1e-9);
  }
  for (std::size_t k = 0; k < 3; ++k) {
    const LonLat back = geo.projection->inverse({spec.fires[k].x, spec.fires[k].y});
    EXPECT_NEAR(back.lon, features[k + 2]["geometry"]["coordinates"][0].get<double>(), 1e-9);
    EXPECT_NEAR(back.lat, features[k + 2]["geometry"]["coordinates"][1].get<double>(), 1e-9);
  }
}

TEST(GeoJsonScenario, CentreOfPointsAcrossTheAntimeridianIsBetweenThem) {
  const std::vector<LonLat> points = {{179.5, -17.0}, {-179.5, -17.0}};
  const LonLat c = centre_of(points);
  EXPECT_NEAR(std::abs(c.lon), 180.0, 1e-9);  // not 0, which a plain mean would give
  EXPECT_NEAR(c.lat, -17.0, 0.01);
}

// Fires at 179.9° E and 179.9° W, a UAV between them: about 21 km apart on the ground (0.2° of
// longitude at 17° S: 0.2 · 111.3 km · cos 17° = 21.3 km), not the 38 000 km of their plain
// longitude difference.
json across_the_antimeridian() {
  return {{"type", "FeatureCollection"},
          {"features",
           {test::point_feature(179.9, -17.0, {{"role", "fire"}, {"radius", 10}}),
            test::point_feature(-179.9, -17.0, {{"role", "fire"}, {"radius", 10}}),
            test::point_feature(179.99, -17.02, {{"role", "uav"}}),
            {{"type", "Feature"},
             {"geometry", nullptr},
             {"properties",
              {{"role", "mission"},
               {"name", "fiji"},
               {"speed", 20},
               {"quench_rate", 20},
               {"spread_rate", 0.05}}}}}}};
}

TEST(GeoJsonScenario, FiresAcrossTheAntimeridianAreTheirGroundDistanceApart) {
  const ScenarioSpec spec = parse_geojson_scenario(across_the_antimeridian(), "f.geojson", nullptr);
  const double plane =
      std::hypot(spec.fires[0].x - spec.fires[1].x, spec.fires[0].y - spec.fires[1].y);
  EXPECT_NEAR(plane, 21.3e3, 0.1e3);
  EXPECT_NEAR(plane, test::vincenty_distance(179.9, -17.0, -179.9, -17.0), 1.0);
  // The UAV sits between the fires, nearer the eastern one (179.99° is 0.11° from -179.9°).
  EXPECT_LT(std::hypot(spec.uavs[0].x - spec.fires[1].x, spec.uavs[0].y - spec.fires[1].y), plane);
}

TEST(GeoJsonPlan, SolvePlansAScenarioAcrossTheAntimeridian) {
  TempDir dir;
  const std::string scenario = dir.write("fiji.geojson", across_the_antimeridian().dump());
  const auto r = test::garst("solve " + scenario + " --solver greedy -q -o " + dir.file("s.json") +
                             " --geojson " + dir.file("plan.geojson"));
  ASSERT_EQ(r.status, 0) << r.err;
  // The plan's positions come back in [-180, 180], on the side each fire was given.
  const json plan = json::parse(test::read_text(dir.file("plan.geojson")));
  std::vector<double> fire_lons;
  for (const json& f : plan["features"])
    if (f["properties"]["role"] == "fire") fire_lons.push_back(f["geometry"]["coordinates"][0]);
  EXPECT_EQ(fire_lons, (std::vector<double>{179.9, -179.9}));
}

struct BadCase {
  const char* what;
  std::function<void(json&)> edit;
  const char* message;
};

TEST(GeoJsonScenario, RejectsBadInputWithOneLineMessages) {
  const std::vector<BadCase> cases = {
      {"negative radius", [](json& d) { d["features"][4]["properties"]["radius"] = -2; },
       "f.geojson: features[4].properties.radius must be > 0 (got -2)"},
      {"longitude", [](json& d) { d["features"][2]["geometry"]["coordinates"][0] = 200; },
       "f.geojson: features[2].geometry.coordinates[0] must be a longitude in [-180, 180] (got "
       "200)"},
      {"latitude", [](json& d) { d["features"][0]["geometry"]["coordinates"][1] = -91.5; },
       "f.geojson: features[0].geometry.coordinates[1] must be a latitude in [-90, 90] (got "
       "-91.5)"},
      {"not a number", [](json& d) { d["features"][0]["geometry"]["coordinates"][1] = "38"; },
       "f.geojson: features[0].geometry.coordinates[1] must be a number (got \"38\")"},
      {"one coordinate", [](json& d) { d["features"][1]["geometry"]["coordinates"] = {1.0}; },
       "f.geojson: features[1].geometry.coordinates must be [longitude, latitude] or [longitude, "
       "latitude, altitude] (got [1.0])"},
      {"polygon", [](json& d) { d["features"][4]["geometry"]["type"] = "Polygon"; },
       "f.geojson: features[4].geometry.type must be \"Point\" (got \"Polygon\")"},
      {"null geometry", [](json& d) { d["features"][4]["geometry"] = nullptr; },
       "f.geojson: features[4].geometry must be an object (got null)"},
      {"duplicate id", [](json& d) { d["features"][4]["properties"]["id"] = "glass"; },
       "f.geojson: features[4] id \"glass\" is already the id of features[2]"},
      {"fire and uav share an id", [](json& d) { d["features"][1]["properties"]["id"] = "glass"; },
       "f.geojson: features[2] id \"glass\" is already the id of features[1]"},
      {"bad id", [](json& d) { d["features"][1]["properties"]["id"] = 1.5; },
       "f.geojson: features[1].properties.id must be a non-empty string or a whole number (got "
       "1.5)"},
      {"unknown role", [](json& d) { d["features"][1]["properties"]["role"] = "tree"; },
       "f.geojson: features[1].properties.role must be \"fire\", \"uav\", \"base\", "
       "\"water_point\" or \"mission\" (got \"tree\")"},
      {"no role", [](json& d) { d["features"][1]["properties"].erase("role"); },
       "f.geojson: features[1].properties.role is missing"},
      {"radius and area", [](json& d) { d["features"][2]["properties"]["area"] = 3; },
       "f.geojson: features[2].properties.radius and area are both given: give one"},
      {"no size", [](json& d) { d["features"][2]["properties"].erase("radius"); },
       "f.geojson: features[2].properties.radius is missing (give radius or area)"},
      {"bad uav speed", [](json& d) { d["features"][1]["properties"]["speed"] = 0; },
       "f.geojson: features[1].properties.speed must be > 0 (got 0)"},
      {"bad mission", [](json& d) { d["properties"]["spread_rate"] = "fast"; },
       "f.geojson: properties.spread_rate must be a number (got \"fast\")"},
      {"no uavs",
       [](json& d) {
         d["features"].erase(0);
         d["features"].erase(0);
       },
       "f.geojson: features has no UAV (a Point feature with properties.role \"uav\")"},
      {"no fires", [](json& d) { d["features"] = json::array({d["features"][0]}); },
       "f.geojson: features has no fire (a Point feature with properties.role \"fire\")"},
      {"not a collection", [](json& d) { d["type"] = "Feature"; },
       "f.geojson: type must be \"FeatureCollection\" (got \"Feature\")"},
      {"features not a list",
       [](json& d) {
         d["features"] = {{"a", 1}};
       },
       "f.geojson: features must be a list (got {\"a\":1})"},
      {"too far",
       [](json& d) {
         d["features"][4]["geometry"]["coordinates"] = {-112.0, 38.2};
       },
       "f.geojson: features[4].geometry.coordinates is"},
  };
  for (const BadCase& c : cases) {
    json doc = norcal();
    c.edit(doc);
    const std::string message = error_of(doc);
    EXPECT_EQ(message.rfind(c.message, 0), 0u) << c.what << ": " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << c.what;
  }
}

TEST(GeoJsonScenario, DispatchesOnTheExtension) {
  TempDir dir;
  const std::string geo_path = dir.write("m.GeoJSON", norcal().dump());
  GeoContext geo;
  EXPECT_EQ(read_any_scenario(geo_path, &geo).fires.size(), 3u);
  EXPECT_TRUE(geo.projection);
  const std::string json_path = dir.write(
      "m.json",
      R"({"speed":20,"quench_rate":20,"spread_rate":0.1,"uavs":[{"x":0,"y":0}],"fires":[{"x":5,"y":5,"radius":1}]})");
  EXPECT_EQ(read_any_scenario(json_path, &geo).fires.size(), 1u);
  EXPECT_FALSE(geo.projection);
}

// One UAV, one fire 5 km away: the plan's arrival is the geodesic distance over the speed (the
// evaluator flies straight lines in the plane, which match geodesics to 1e-4 here).
json one_fire_scenario() {
  return {
      {"type", "FeatureCollection"},
      {"properties", {{"speed", 20}, {"quench_rate", 20}, {"spread_rate", 0.07}}},
      {"features",
       {test::point_feature(-122.50, 38.50, {{"role", "uav"}, {"id", "base"}}),
        test::point_feature(-122.45, 38.53, {{"role", "fire"}, {"radius", 5}, {"id", "near"}}),
        test::point_feature(-121.50, 38.50, {{"role", "fire"}, {"radius", 5}, {"id", "far"}})}}};
}

TEST(GeoJsonPlan, SchedulesAndRoutesOnTheMap) {
  GeoContext geo;
  const Scenario s(parse_geojson_scenario(one_fire_scenario(), "f.geojson", &geo));
  const Evaluation e = evaluate(s, {{0, 1}});
  const json plan = plan_to_geojson(s, geo, e, {"greedy", 3});
  ASSERT_EQ(plan["features"].size(), 4u);  // one route, two fires, the mission
  const json& route = plan["features"][0];
  EXPECT_EQ(route["geometry"]["type"], "LineString");
  // The far fire (87 km, 4350 s of flight) is far past its deadline (~600 s): skipped, so the
  // line goes base -> near only.
  EXPECT_EQ(route["geometry"]["coordinates"], json::parse("[[-122.5,38.5],[-122.45,38.53]]"));
  EXPECT_EQ(route["properties"]["uav"], "base");
  EXPECT_EQ(route["properties"]["fires"], json::array({"near"}));
  EXPECT_EQ(route["properties"]["skipped"], json::array({"far"}));

  const json& near = plan["features"][1]["properties"];
  const double d = test::vincenty_distance(-122.50, 38.50, -122.45, 38.53);
  EXPECT_NEAR(near["arrival_s"].get<double>(), d / 20, d / 20 * 2e-4);
  EXPECT_EQ(near["served"], true);
  EXPECT_EQ(near["status"], "served");
  EXPECT_EQ(near["uav"], "base");
  EXPECT_NEAR(near["end_s"].get<double>() - near["arrival_s"].get<double>(),
              near["quench_s"].get<double>(), 1e-9);
  const json& far = plan["features"][2]["properties"];
  EXPECT_EQ(far["served"], false);
  EXPECT_EQ(far["status"], "too_late");
  EXPECT_TRUE(far["arrival_s"].is_null());
  EXPECT_FALSE(plan.contains("properties"));  // RFC 7946 §7.1
  const json& mission = plan["features"][3];
  EXPECT_TRUE(mission["geometry"].is_null());
  EXPECT_EQ(mission["properties"]["role"], "mission");
  EXPECT_EQ(mission["properties"]["solver"], "greedy");
  EXPECT_EQ(mission["properties"]["seed"], 3);
  EXPECT_EQ(mission["properties"]["spread_rate"], 0.07);
  EXPECT_EQ(mission["properties"]["infeasible"], 1);
}

// A plan with crews (docs/model.md#crews): each fire says its crew, why it is unserved, and its
// times from the first spray to the fire out; KML carries the same in ExtendedData. Two UAVs at
// one base; "big" (r = 60 m) is past one UAV's critical radius (45.5 m), not two's.
TEST(GeoJsonPlan, ACrewFireSaysItsCrewAndTimesAndAnUnservedOneWhy) {
  const json doc = {
      {"type", "FeatureCollection"},
      {"properties", {{"speed", 20}, {"quench_rate", 20}, {"spread_rate", 0.07}}},
      {"features",
       {test::point_feature(-122.50, 38.50, {{"role", "uav"}, {"id", "u1"}}),
        test::point_feature(-122.50, 38.50, {{"role", "uav"}, {"id", "u2"}}),
        test::point_feature(-122.49, 38.50, {{"role", "fire"}, {"radius", 60}, {"id", "big"}}),
        test::point_feature(-121.50, 38.50, {{"role", "fire"}, {"radius", 5}, {"id", "far"}}),
        test::point_feature(-122.51, 38.50, {{"role", "fire"}, {"radius", 5}, {"id", "idle"}})}}};
  GeoContext geo;
  const Scenario s(parse_geojson_scenario(doc, "c.geojson", &geo));
  const Evaluation e = evaluate(s, {{0, 1}, {0}});
  ASSERT_TRUE(e.crews);
  const json plan = plan_to_geojson(s, geo, e, {"hand", 1});
  const json& big = plan["features"][2]["properties"];
  EXPECT_EQ(big["served"], true);
  EXPECT_EQ(big["status"], "served");
  EXPECT_EQ(big["crew"], json::array({"u1", "u2"}));
  EXPECT_EQ(big["crew_size"], 2);
  EXPECT_EQ(big["smallest_team"], 2);
  EXPECT_TRUE(big["deadline_s"].is_null());  // one UAV's deadline says nothing of a crew's
  EXPECT_EQ(big["arrival_s"], e.fires[0].first_spray_s);
  EXPECT_EQ(big["end_s"], e.fires[0].out_s);
  EXPECT_EQ(big["quench_s"], e.fires[0].out_s - e.fires[0].first_spray_s);
  // Both arrive together, 0.01° of longitude (870 m) at 20 m/s: the spray starts then.
  const double d = test::vincenty_distance(-122.50, 38.50, -122.49, 38.50);
  EXPECT_NEAR(big["arrival_s"].get<double>(), d / 20, d / 20 * 2e-4);
  const json& far = plan["features"][3]["properties"];
  EXPECT_EQ(far["served"], false);
  EXPECT_EQ(far["status"], "too_late");  // sent, and out of reach
  EXPECT_EQ(far["reason"], "out_of_reach");
  const json& idle = plan["features"][4]["properties"];
  EXPECT_EQ(idle["status"], "unassigned");
  EXPECT_EQ(idle["reason"], "not_sent");
  const std::string kml = plan_geojson_to_kml(plan);
  EXPECT_NE(kml.find("<Data name=\"crew\"><value>u1, u2</value></Data>"), std::string::npos);
  // Without crews a fire has none of these fields: files as before.
  const json single = plan_to_geojson(s, geo, evaluate(s, {{2}, {}}), {"hand", 1});
  EXPECT_FALSE(single["features"][2]["properties"].contains("crew"));
  EXPECT_FALSE(single["features"][2]["properties"].contains("reason"));
}

TEST(GeoJsonPlan, IdleUavIsAPointAtItsBase) {
  GeoContext geo;
  const Scenario s(parse_geojson_scenario(one_fire_scenario(), "f.geojson", &geo));
  const json plan = plan_to_geojson(s, geo, evaluate(s, {{}}), {"none", 1});
  EXPECT_EQ(plan["features"][0]["geometry"]["type"], "Point");
  EXPECT_EQ(plan["features"][0]["geometry"]["coordinates"], json::parse("[-122.5,38.5]"));
  EXPECT_EQ(plan["features"][1]["properties"]["status"], "unassigned");
}

TEST(GeoJsonPlan, OgrinfoReadsThePlanThatSolveWrites) {
  if (!test::on_path("ogrinfo")) GTEST_SKIP() << "ogrinfo (gdal-bin) is not installed";
  TempDir dir;
  const std::string scenario = dir.write("mission.geojson", one_fire_scenario().dump());
  const auto solved = test::garst("solve " + scenario + " --solver greedy -q -o " +
                                  dir.file("s.json") + " --geojson " + dir.file("plan.geojson"));
  ASSERT_EQ(solved.status, 0) << solved.err;
  const auto info = test::run("ogrinfo -ro -al -so " + dir.file("plan.geojson"));
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_NE(info.out.find("Layer name: plan"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("Feature Count: 4"), std::string::npos) << info.out;
  for (const char* field :
       {"arrival_s: Real", "quench_s: Real", "end_s: Real", "uav: String", "status: String",
        "served: Integer", "fires: StringList", "role: String"})
    EXPECT_NE(info.out.find(field), std::string::npos) << field << "\n" << info.out;
  // And the geometries: a GIS client sees the route line and the fire points.
  const auto features = test::run("ogrinfo -ro -al " + dir.file("plan.geojson"));
  EXPECT_NE(features.out.find("LINESTRING (-122.5 38.5,-122.45 38.53)"), std::string::npos)
      << features.out;
  EXPECT_NE(features.out.find("POINT (-121.5 38.5)"), std::string::npos) << features.out;
}

TEST(GeoJsonPlan, SolveRejectsGeojsonOutputForAPlaneScenario) {
  TempDir dir;
  const std::string scenario = dir.write(
      "plane.json",
      R"({"speed":20,"quench_rate":20,"spread_rate":0.1,"uavs":[{"x":0,"y":0}],"fires":[{"x":5,"y":5,"radius":1}]})");
  const auto r = test::garst("solve " + scenario + " --solver greedy -q -o " + dir.file("s.json") +
                             " --geojson " + dir.file("plan.geojson"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--geojson needs a .geojson scenario"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("s.json")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("plan.geojson")));
}

TEST(GeoJsonPlan, SolveAndEvaluateExitTwoOnABadGeojson) {
  TempDir dir;
  json doc = one_fire_scenario();
  doc["features"][1]["properties"]["radius"] = -2;
  const std::string scenario = dir.write("bad.geojson", doc.dump());
  const auto r = test::garst("solve " + scenario + " --solver greedy -q -o " + dir.file("s.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: " + scenario + ": features[1].properties.radius must be > 0 (got -2)\n");
  const std::string solution = dir.write("s2.json", R"({"routes":[[0]]})");
  const auto e = test::garst("evaluate " + scenario + " " + solution);
  EXPECT_EQ(e.status, 2);
}

}  // namespace
}  // namespace garst::io::geojson_test
