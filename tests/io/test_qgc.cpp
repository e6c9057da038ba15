// QGroundControl missions (docs/qgc.md): the .plan file's documented fields and their types
// (https://docs.qgroundcontrol.com/master/en/qgc-dev-guide/file_formats/plan.html), the QGC WPL
// 110 lines (https://mavlink.io/en/file_formats/), MAVLink's command and frame numbers, loiter
// times against quench times worked out by hand, positions against an independent geodesic
// (Vincenty), a mission's diverted flight, and the KML's colours and TimeSpans.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "garst/io/kml.hpp"
#include "garst/io/qgc.hpp"
#include "garst/io/timeline.hpp"
#include "io/geo_test_support.hpp"

namespace garst::io {
namespace {

using nlohmann::json;

constexpr double kLon0 = -122.5, kLat0 = 38.5;

// One UAV at the projection's centre, 20 m/s, φq = 20 m²/s; φs = 1e-12 m/s, so that a fire does
// not grow (by under 1e-9 m² in the minutes of the test) and its quench time is A/φq by hand.
// Fire "north" (400 m²) is 1000 m due north: the UAV arrives at 1000/20 = 50 s and sprays
// 400/20 = 20 s. Fire "east" (100 m²) is 600 m east of it: 30 s more, at 100 s, and 5 s.
ScenarioSpec two_fires() {
  ScenarioSpec s;
  s.name = "hand";
  s.speed = 20;
  s.quench_rate = 20;
  s.spread_rate = 1e-12;
  s.uavs = {{0, 0, {}, {}, "base"}};
  FireSpec north, east;
  north.x = 0, north.y = 1000, north.initial_area = 400, north.id = "north";
  east.x = 600, east.y = 1000, east.initial_area = 100, east.id = "east";
  s.fires = {north, east};
  return s;
}

std::vector<QgcMission> missions_of(const Scenario& s, const Routes& routes,
                                    const QgcOptions& options = {}) {
  const LocalProjection projection({kLon0, kLat0});
  return qgc_missions(s, projection, plan_timelines(s, evaluate(s, routes)), options);
}

TEST(QgcPlan, HasEveryDocumentedFieldWithItsType) {
  const Scenario s(two_fires());
  const std::vector<QgcMission> missions = missions_of(s, {{0, 1}});
  ASSERT_EQ(missions.size(), 1u);
  const json plan = json::parse(missions[0].plan);
  EXPECT_EQ(plan["fileType"], "Plan");
  EXPECT_EQ(plan["version"], 1);
  EXPECT_TRUE(plan["version"].is_number_integer());
  EXPECT_EQ(plan["groundStation"], "QGroundControl");
  const json& mission = plan["mission"];
  ASSERT_TRUE(mission.is_object());
  EXPECT_EQ(mission["version"], 2);
  for (const char* key : {"version", "firmwareType", "vehicleType", "globalPlanAltitudeMode"})
    EXPECT_TRUE(mission[key].is_number_integer()) << key;
  EXPECT_EQ(mission["cruiseSpeed"], 20.0);  // the UAV's speed
  EXPECT_EQ(mission["hoverSpeed"], 20.0);
  ASSERT_TRUE(mission["plannedHomePosition"].is_array());
  ASSERT_EQ(mission["plannedHomePosition"].size(), 3u);
  EXPECT_NEAR(mission["plannedHomePosition"][0].get<double>(), kLat0, 1e-9);  // [lat, lon, alt]
  EXPECT_NEAR(mission["plannedHomePosition"][1].get<double>(), kLon0, 1e-9);
  ASSERT_TRUE(mission["items"].is_array());
  ASSERT_FALSE(mission["items"].empty());
  int jump = 1;
  for (const json& item : mission["items"]) {
    EXPECT_EQ(item["type"], "SimpleItem");
    for (const char* key : {"command", "frame", "doJumpId", "AltitudeMode"})
      EXPECT_TRUE(item[key].is_number_integer()) << key << " " << item.dump();
    EXPECT_TRUE(item["autoContinue"].is_boolean());
    EXPECT_EQ(item["autoContinue"], true);
    EXPECT_TRUE(item.contains("AMSLAltAboveTerrain"));
    EXPECT_TRUE(item["AMSLAltAboveTerrain"].is_null());
    EXPECT_TRUE(item["Altitude"].is_number());
    EXPECT_EQ(item["doJumpId"], jump++);  // 1, 2, ... in order
    ASSERT_TRUE(item["params"].is_array());
    ASSERT_EQ(item["params"].size(), 7u);
    for (const json& p : item["params"]) EXPECT_TRUE(p.is_number()) << item.dump();
  }
  const json& fence = plan["geoFence"];
  EXPECT_EQ(fence["version"], 2);
  EXPECT_EQ(fence["circles"], json::array());
  EXPECT_EQ(fence["polygons"], json::array());
  EXPECT_EQ(plan["rallyPoints"]["version"], 2);
  EXPECT_EQ(plan["rallyPoints"]["points"], json::array());
}

TEST(QgcPlan, WaypointThenLoiterForEachQuenchTheScheduleSaysAndReturnToLaunchLast) {
  const Scenario s(two_fires());
  const json items = json::parse(missions_of(s, {{0, 1}})[0].plan)["mission"]["items"];
  ASSERT_EQ(items.size(), 5u);
  const std::vector<int> commands = {16, 19, 16, 19, 20}, frames = {3, 3, 3, 3, 2};
  for (std::size_t i = 0; i < items.size(); ++i) {
    EXPECT_EQ(items[i]["command"], commands[i]) << i;
    EXPECT_EQ(items[i]["frame"], frames[i]) << i;
  }
  // By hand: 400 m² / 20 m²/s and 100 m² / 20 m²/s.
  EXPECT_NEAR(items[1]["params"][0].get<double>(), 20.0, 1e-6);
  EXPECT_NEAR(items[3]["params"][0].get<double>(), 5.0, 1e-6);
  EXPECT_EQ(items[0]["params"][0], 0.0);  // no wait: the fires burn from t = 0
  EXPECT_EQ(items[4]["params"], json::array({0, 0, 0, 0, 0, 0, 0}));
  // Another order is another mission: east first (1166 m), then north.
  const json swapped = json::parse(missions_of(s, {{1, 0}})[0].plan)["mission"]["items"];
  EXPECT_NEAR(swapped[1]["params"][0].get<double>(), 5.0, 1e-6);
  EXPECT_NEAR(swapped[3]["params"][0].get<double>(), 20.0, 1e-6);
  // A UAV with no route flies nothing: return to launch alone.
  const json none = json::parse(missions_of(s, {{}})[0].plan)["mission"]["items"];
  ASSERT_EQ(none.size(), 1u);
  EXPECT_EQ(none[0]["command"], 20);
}

// docs/qgc.md#refills: a stop is a waypoint over its point and a loiter for its refill. The pond
// is 500 m north, halfway to fire north, and refills in 12 s.
TEST(QgcPlan, AStopIsAWaypointOverItsPointAndALoiterForItsRefill) {
  ScenarioSpec spec = two_fires();
  spec.water_points = {{"pond", 0, 500, 12}};
  const Scenario s(spec);
  const json items = json::parse(missions_of(s, {{stop_item(0), 0}})[0].plan)["mission"]["items"];
  ASSERT_EQ(items.size(), 5u);
  const std::vector<int> commands = {16, 19, 16, 19, 20};
  for (std::size_t i = 0; i < items.size(); ++i) EXPECT_EQ(items[i]["command"], commands[i]) << i;
  EXPECT_NEAR(items[1]["params"][0].get<double>(), 12.0, 1e-9);  // the refill
  EXPECT_NEAR(items[3]["params"][0].get<double>(), 20.0, 1e-6);  // 400 m² / 20 m²/s
  const LonLat pond = LocalProjection({kLon0, kLat0}).inverse({0, 500});
  EXPECT_NEAR(items[0]["params"][4].get<double>(), pond.lat, 1e-9);
  EXPECT_NEAR(items[0]["params"][5].get<double>(), pond.lon, 1e-9);
  EXPECT_EQ(items[1]["params"][4], items[0]["params"][4]);
}

TEST(QgcPlan, PositionsAreTheFiresOnTheMapAgainstVincenty) {
  const Scenario s(two_fires());
  const json items = json::parse(missions_of(s, {{0, 1}})[0].plan)["mission"]["items"];
  auto lat = [&items](int i) { return items[i]["params"][4].get<double>(); };
  auto lon = [&items](int i) { return items[i]["params"][5].get<double>(); };
  // Distances from the centre of the azimuthal equidistant plane are geodesics.
  EXPECT_NEAR(test::vincenty_distance(kLon0, kLat0, lon(0), lat(0)), 1000, 1e-3);
  EXPECT_NEAR(lon(0), kLon0, 1e-9);  // due north
  EXPECT_GT(lat(0), kLat0);
  EXPECT_NEAR(test::vincenty_distance(kLon0, kLat0, lon(2), lat(2)), std::hypot(600, 1000), 1e-3);
  EXPECT_GT(lon(2), kLon0);
  // The loiter is where the waypoint is.
  EXPECT_EQ(lat(1), lat(0));
  EXPECT_EQ(lon(1), lon(0));
}

TEST(QgcPlan, AltitudeIsTheOptionsAndOutOfRangeIsRefused) {
  const Scenario s(two_fires());
  const json items = json::parse(missions_of(s, {{0, 1}}, {45})[0].plan)["mission"]["items"];
  EXPECT_EQ(items[0]["params"][6], 45.0);
  EXPECT_EQ(items[0]["Altitude"], 45.0);
  EXPECT_EQ(items[0]["AltitudeMode"], 1);  // relative to home
  const json defaults = json::parse(missions_of(s, {{0}})[0].plan)["mission"]["items"];
  EXPECT_EQ(defaults[0]["params"][6], kDefaultQgcAltitude);
  EXPECT_THROW(missions_of(s, {{0}}, {0.5}), std::invalid_argument);
  EXPECT_THROW(missions_of(s, {{0}}, {kMaxQgcAltitude * 2}), std::invalid_argument);
}

// A UAV that reaches a fire before it is reported holds at the waypoint: param1 is the wait.
TEST(QgcPlan, AWaypointHoldsUntilTheFireIsReported) {
  ScenarioSpec spec = two_fires();
  spec.fires[0].appears_s = 80;  // reached at 50 s: waits 30 s, then sprays 20 s
  const Scenario s(spec);
  const json items = json::parse(missions_of(s, {{0}})[0].plan)["mission"]["items"];
  ASSERT_EQ(items.size(), 3u);
  EXPECT_NEAR(items[0]["params"][0].get<double>(), 30.0, 1e-9);
  EXPECT_NEAR(items[1]["params"][0].get<double>(), 20.0, 1e-6);
}

// A crew: UAV "near" (500 m from the 1000 m² fire) arrives at 25 s and sprays alone until 50 s
// (500 m² left), when "far" (1000 m) arrives; together at 40 m²/s they need 12.5 s more. By hand:
// near sprays 37.5 s, far 12.5 s, each in its own file.
TEST(QgcPlan, EachCrewMemberLoitersForItsOwnSpray) {
  ScenarioSpec spec = two_fires();
  spec.fires = {spec.fires[0]};
  spec.fires[0].initial_area = 1000;
  spec.uavs = {{0, 0, {}, {}, "far"}, {0, 500, {}, {}, "near"}};
  const Scenario s(spec);
  const std::vector<QgcMission> missions = missions_of(s, {{0}, {0}});
  ASSERT_EQ(missions.size(), 2u);
  const json far = json::parse(missions[0].plan)["mission"]["items"];
  const json near = json::parse(missions[1].plan)["mission"]["items"];
  EXPECT_NEAR(far[1]["params"][0].get<double>(), 12.5, 1e-6);
  EXPECT_NEAR(near[1]["params"][0].get<double>(), 37.5, 1e-6);
  EXPECT_EQ(missions[0].stem, "far");
  EXPECT_EQ(missions[1].stem, "near");
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(text);
  while (std::getline(in, field, separator)) out.push_back(field);
  return out;
}

TEST(QgcWpl, HomeThenOneTabSeparatedLineOfTwelveColumnsPerItem) {
  const Scenario s(two_fires());
  const QgcMission m = missions_of(s, {{0, 1}})[0];
  const std::vector<std::string> lines = split(m.wpl, '\n');
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], "QGC WPL 110");
  const json items = json::parse(m.plan)["mission"]["items"];
  ASSERT_EQ(lines.size(), items.size() + 2);  // the header, home, the items
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> f = split(lines[i], '\t');
    ASSERT_EQ(f.size(), 12u) << lines[i];
    EXPECT_EQ(f[0], std::to_string(i - 1));  // index
    EXPECT_EQ(f[1], i == 1 ? "1" : "0");     // current: home
    EXPECT_EQ(f[11], "1");                   // autocontinue
    if (i == 1) {                            // home: a waypoint in the global frame
      EXPECT_EQ(f[2], "0");
      EXPECT_EQ(f[3], "16");
      EXPECT_NEAR(std::stod(f[8]), kLat0, 1e-9);
      EXPECT_NEAR(std::stod(f[9]), kLon0, 1e-9);
      continue;
    }
    const json& item = items[i - 2];
    EXPECT_EQ(std::stoi(f[2]), item["frame"].get<int>());
    EXPECT_EQ(std::stoi(f[3]), item["command"].get<int>());
    for (int p = 0; p < 7; ++p)
      EXPECT_EQ(std::stod(f[4 + p]), item["params"][p].get<double>()) << lines[i];
  }
  EXPECT_EQ(m.wpl.back(), '\n');
}

TEST(QgcFileStems, IdsMadeSafeAndDistinct) {
  EXPECT_EQ(qgc_file_stems({"angwin", "base 2", "../etc/x", "", "Angwin", "é"}),
            (std::vector<std::string>{"angwin", "base_2", "_etc_x", "uav", "Angwin-4", "__"}));
  EXPECT_EQ(qgc_file_stems({".hidden"})[0], "hidden");
  EXPECT_EQ(qgc_file_stems({std::string(100, 'a')})[0].size(), 64u);
}

// A mission's UAV that turned away: a waypoint where it turned, no loiter there; the quench
// that followed its next flight is loitered for the time the mission's task says.
TEST(MissionTimelines, ADivertedFlightIsAWaypointWithoutLoiter) {
  const Scenario s(two_fires());
  mission::MissionResult r;
  r.flights = {{0, 0, 0, 15, {0, 0}, {0, 300}, true, false},
               {0, 1, 15, 60, {0, 300}, {600, 1000}, false, false}};
  r.tasks = {{0, 1, 60, 100, 5, 65, true}};
  const std::vector<UavTimeline> t = mission_timelines(s, r);
  ASSERT_EQ(t.size(), 1u);
  ASSERT_EQ(t[0].steps.size(), 2u);
  EXPECT_EQ(t[0].steps[0].fire, -1);
  EXPECT_FALSE(t[0].steps[0].quench);
  EXPECT_EQ(t[0].steps[1].fire, 1);
  const LocalProjection projection({kLon0, kLat0});
  const json items = json::parse(qgc_missions(s, projection, t)[0].plan)["mission"]["items"];
  ASSERT_EQ(items.size(), 4u);
  EXPECT_EQ(items[0]["command"], 16);
  EXPECT_NEAR(test::vincenty_distance(kLon0, kLat0, items[0]["params"][5].get<double>(),
                                      items[0]["params"][4].get<double>()),
              300, 1e-3);
  EXPECT_EQ(items[1]["command"], 16);
  EXPECT_EQ(items[2]["command"], 19);
  EXPECT_EQ(items[2]["params"][0], 5.0);
  EXPECT_EQ(items[3]["command"], 20);
  // The executed schedule for the maps: the completed quench, the mission's metrics.
  r.metrics.total_quench_time_s = 5;
  const Evaluation e = executed_evaluation(s, r);
  ASSERT_EQ(e.schedule.size(), 1u);
  EXPECT_EQ(e.schedule[0].fire, 1);
  EXPECT_TRUE(e.schedule[0].feasible);
  EXPECT_EQ(e.metrics.total_quench_time_s, 5);
}

TEST(KmlTimes, IsoUtcFromTheMissionsOrigin) {
  EXPECT_EQ(utc_time("2020-09-30T05:45Z", 62.5), "2020-09-30T05:46:02.500Z");
  EXPECT_EQ(utc_time("2020-09-30T23:59Z", 120), "2020-10-01T00:01:00.000Z");
  EXPECT_EQ(utc_time("2020-02-28T23:00Z", 7200), "2020-02-29T01:00:00.000Z");  // a leap day
  EXPECT_EQ(utc_time("", 90061.25), "1970-01-02T01:01:01.250Z");
  EXPECT_THROW(utc_time("2020-09-30 05:45", 0), std::invalid_argument);
}

TEST(KmlPlan, EachUavItsColourAndEachFlightAndQuenchItsTimeSpan) {
  ScenarioSpec spec = two_fires();
  spec.uavs.push_back({0, 0, {}, {}, "second"});
  const Scenario s(spec);
  GeoContext geo;
  geo.projection.emplace(LonLat{kLon0, kLat0});
  geo.t0_utc = "2020-09-30T05:45Z";
  const Evaluation e = evaluate(s, {{0}, {1}});
  const json plan = plan_to_geojson(s, geo, e, {"hand", 1});
  const std::vector<UavTimeline> timelines = plan_timelines(s, e);
  const KmlSchedule schedule{s, geo, timelines};
  const std::string kml = plan_geojson_to_kml(plan, &schedule);
  auto count = [&kml](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = kml.find(what); at != std::string::npos; at = kml.find(what, at + 1)) ++n;
    return n;
  };
  // Two routes, two flights, two quenches; the two UAVs in different colours.
  EXPECT_EQ(count("<styleUrl>#uav-0</styleUrl>"), 3u);
  EXPECT_EQ(count("<styleUrl>#uav-1</styleUrl>"), 3u);
  EXPECT_NE(kml.find("<Style id=\"uav-0\"><LineStyle><color>ffb4771f"), std::string::npos);
  EXPECT_NE(kml.find("<Style id=\"uav-1\"><LineStyle><color>ff0e7fff"), std::string::npos);
  EXPECT_EQ(count("<TimeSpan>"), 4u);
  // By hand: base to north, 1000 m at 20 m/s, leaves at 0 and arrives at 50 s; sprays 20 s.
  EXPECT_NE(kml.find("<name>base to north</name><TimeSpan><begin>2020-09-30T05:45:00.000Z</begin>"
                     "<end>2020-09-30T05:45:50.000Z</end></TimeSpan>"),
            std::string::npos)
      << kml;
  EXPECT_NE(kml.find("<name>base quenches north</name><TimeSpan><begin>2020-09-30T05:45:50.000Z"
                     "</begin><end>2020-09-30T05:46:10.000Z</end></TimeSpan>"),
            std::string::npos)
      << kml;
  for (const char* folder : {"routes", "flights", "quenches", "fires", "mission"})
    EXPECT_NE(kml.find(std::string("<Folder><name>") + folder + "</name>"), std::string::npos);
  // Without a schedule: no timed folders.
  const std::string plain = plan_geojson_to_kml(plan);
  EXPECT_EQ(plain.find("<TimeSpan>"), std::string::npos);
  EXPECT_EQ(plain.find("<name>flights</name>"), std::string::npos);
}

// The palette is cycled: UAV 10 has UAV 0's colour.
TEST(KmlPlan, ColoursCycleThroughThePalette) {
  json route = {{"type", "Feature"},
                {"geometry", {{"type", "Point"}, {"coordinates", {kLon0, kLat0}}}},
                {"properties", {{"role", "route"}, {"uav", "u10"}, {"uav_index", 10}}}};
  const std::string kml =
      plan_geojson_to_kml({{"type", "FeatureCollection"}, {"features", json::array({route})}});
  EXPECT_NE(kml.find("<name>u10</name><styleUrl>#uav-0</styleUrl>"), std::string::npos) << kml;
}

}  // namespace
}  // namespace garst::io
