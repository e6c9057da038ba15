// FIRMS import: filters counted by hand on small CSVs, clustering on a hand-made case and
// against a brute-force oracle, the FRP radius rule computed by hand, messages naming file,
// line and column, and the command line end to end.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "garst/io/firms.hpp"
#include "garst/io/firms_options.hpp"
#include "garst/io/geojson.hpp"
#include "garst/model/scenario.hpp"
#include "garst/util/error.hpp"
#include "io/geo_test_support.hpp"

namespace garst::io {
namespace {

using nlohmann::json;
using test::TempDir;

constexpr const char* kModisHeader =
    "latitude,longitude,brightness,scan,track,acq_date,acq_time,satellite,confidence,version,"
    "bright_t31,frp,daynight\n";

// Six detections; with the box W,S,E,N = -123,38,-122,39:
//  line 2  A 38.50,-122.50  09-30 04:05  in the box
//  line 3  B 38.60,-122.60  09-30 19:25  in the box
//  line 4  C 39.50,-122.50  09-30 20:00  north of it
//  line 5  D 38.20,-121.50  10-01 01:00  east of it
//  line 6  E 38.00,-123.00  10-01 06:30  on its south-west corner: in (edges included)
//  line 7  F 38.70,-122.40  10-01 00:05  in the box (time written "5")
std::string six_rows() {
  return std::string(kModisHeader) +
         "38.50,-122.50,320.1,1.0,1.0,2020-09-30,0405,T,80,6.0NRT,290.0,10.0,N\n"
         "38.60,-122.60,330.2,1.1,1.0,2020-09-30,1925,A,90,6.0NRT,291.0,20.0,D\n"
         "39.50,-122.50,310.0,1.0,1.0,2020-09-30,2000,A,50,6.0NRT,289.0,5.0,D\n"
         "38.20,-121.50,315.0,1.2,1.1,2020-10-01,0100,T,60,6.0NRT,288.0,7.5,N\r\n"
         "38.00,-123.00,340.0,1.0,1.0,2020-10-01,0630,T,70,6.0NRT,290.0,12.0,N\n"
         "38.70,-122.40,325.0,1.0,1.0,2020-10-01,5,T,75,6.0NRT,290.0,30.0,N\n"
         "\n";
}

std::vector<std::size_t> lines_of(const std::vector<FirmsDetection>& ds) {
  std::vector<std::size_t> out;
  for (const auto& d : ds) out.push_back(d.line);
  return out;
}

TEST(Firms, ParsesModisRows) {
  const FirmsTable t = parse_firms_csv(six_rows(), "f.csv");
  ASSERT_EQ(t.rows, 6u);
  EXPECT_EQ(t.frp_column, 12u);
  EXPECT_EQ(t.detections[1].at.lat, 38.60);
  EXPECT_EQ(t.detections[1].at.lon, -122.60);
  EXPECT_EQ(t.detections[1].acquired, 202009301925);
  EXPECT_EQ(t.detections[1].frp, 20.0);
  EXPECT_EQ(t.detections[1].satellite, "A");
  EXPECT_EQ(t.detections[1].confidence, "90");
  EXPECT_EQ(t.detections[5].acquired, 202010010005);  // "5" is 00:05
}

TEST(Firms, ParsesViirsColumnsInAnyOrder) {
  const std::string csv =
      "acq_date,acq_time,latitude,longitude,bright_ti4,scan,track,satellite,instrument,confidence,"
      "version,bright_ti5,"
      "frp,daynight\n"
      "2025-03-25,1012,20.04,-77.49,330.5,0.4,0.37,N,VIIRS,n,2.0NRT,295.1,4.2,N\n";
  const FirmsTable t = parse_firms_csv(csv, "v.csv");
  ASSERT_EQ(t.detections.size(), 1u);
  EXPECT_EQ(t.detections[0].at.lat, 20.04);
  EXPECT_EQ(t.detections[0].at.lon, -77.49);
  EXPECT_EQ(t.detections[0].acquired, 202503251012);
  EXPECT_EQ(t.detections[0].confidence, "n");
  EXPECT_EQ(t.detections[0].frp, 4.2);
}

TEST(Firms, BboxAndTimeFiltersKeepTheHandCountedRows) {
  const FirmsTable t = parse_firms_csv(six_rows(), "f.csv");
  const BBox box = parse_bbox("-123,38,-122,39", "--bbox");
  using L = std::vector<std::size_t>;
  EXPECT_EQ(lines_of(filter_detections(t.detections, box, std::nullopt)), (L{2, 3, 6, 7}));
  const FirmsTime evening = parse_firms_time("2020-09-30T19:25", "--since");
  EXPECT_EQ(lines_of(filter_detections(t.detections, std::nullopt, evening)), (L{3, 4, 5, 6, 7}));
  EXPECT_EQ(lines_of(filter_detections(t.detections, box, evening)), (L{3, 6, 7}));
  const FirmsTime next_day = parse_firms_time("2020-10-01", "--since");
  EXPECT_EQ(lines_of(filter_detections(t.detections, std::nullopt, next_day)), (L{5, 6, 7}));
  EXPECT_EQ(parse_firms_time("2020-10-01 00:06Z", "--since"), 202010010006);
}

TEST(Firms, RejectsBadRowsNamingFileLineAndColumn) {
  auto error_of = [](const std::string& csv) {
    try {
      parse_firms_csv(csv, "f.csv");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string good = "38.5,-122.5,320,1,1,2020-09-30,0405,T,80,6.0NRT,290,10,N\n";
  const std::string h = kModisHeader;
  EXPECT_EQ(error_of(h + good + "95,-122.5,320,1,1,2020-09-30,0405,T,80,6.0NRT,290,10,N\n"),
            "f.csv:3:1: latitude must be a number in [-90, 90] (got \"95\")");
  EXPECT_EQ(error_of(h + "38.5,west,320,1,1,2020-09-30,0405,T,80,6.0NRT,290,10,N\n"),
            "f.csv:2:2: longitude must be a number in [-180, 180] (got \"west\")");
  EXPECT_EQ(error_of(h + "38.5,-122.5,320,1,1,2020-02-30,0405,T,80,6.0NRT,290,10,N\n"),
            "f.csv:2:6: acq_date must be a date YYYY-MM-DD (got \"2020-02-30\")");
  EXPECT_EQ(error_of(h + "38.5,-122.5,320,1,1,2020-09-30,2460,T,80,6.0NRT,290,10,N\n"),
            "f.csv:2:7: acq_time must be a UTC time hhmm (got \"2460\")");
  EXPECT_EQ(error_of(h + "38.5,-122.5,320,1,1,2020-09-30,0405,T,80,6.0NRT,290,nan,N\n"),
            "f.csv:2:12: frp must be a number in [0, 1e+06] (got \"nan\")");
  EXPECT_EQ(error_of(h + good + "38.5,-122.5,320\n"), "f.csv:3: has 3 fields, the header has 13");
  EXPECT_EQ(error_of("lat,lon,acq_date,acq_time\n"),
            "f.csv:1: the header has no latitude column (a FIRMS CSV has "
            "latitude,longitude,...,acq_date,acq_time,...; "
            "got \"lat,lon,acq_date,acq_time\")");
  EXPECT_EQ(
      error_of(h + "38.5,-122.5,320,1,1,2020-09-30,0405,\xff\xfe,80,6.0NRT,290,10,N\n"),
      "f.csv:2:8: satellite must be at most 32 printable ASCII characters (got \"\xff\xfe\")");
  EXPECT_EQ(error_of(""), "f.csv: is empty (a FIRMS CSV starts with a header line)");
  EXPECT_EQ(error_of(std::string("lat\0itude", 9)),
            "f.csv: is not a text file (it holds NUL bytes)");
}

TEST(Firms, RejectsBadOptionValues) {
  EXPECT_THROW(parse_bbox("-122,38,-123,39", "--bbox"), InputError);  // W > E
  EXPECT_THROW(parse_bbox("-123,38,-122", "--bbox"), InputError);
  EXPECT_THROW(parse_bbox("-190,38,-122,39", "--bbox"), InputError);
  EXPECT_THROW(parse_lonlat("38.5", "--uav"), InputError);
  EXPECT_THROW(parse_lonlat("-122.5,91", "--uav"), InputError);
  EXPECT_THROW(parse_firms_time("30/09/2020", "--since"), InputError);
  EXPECT_THROW(parse_radius_rule("fixed:-3", "--radius-from"), InputError);
  EXPECT_THROW(parse_radius_rule("fixed:1e-300", "--radius-from"),
               InputError);  // below the scenario floor
  EXPECT_THROW(parse_radius_rule("brightness", "--radius-from"), InputError);
  EXPECT_EQ(parse_radius_rule("fixed:25", "--radius-from").fixed_radius, 25);
  EXPECT_TRUE(parse_radius_rule("frp", "--radius-from").from_frp);
}

// σ·T⁴ at 1000 K = 5.670374419e-8 · 1e12 = 56 703.74 W/m², so 1 MW ↔ 1e6 / 56 703.74 = 17.6355 m².
TEST(Firms, FrpAreaIsTheStefanBoltzmannArea) {
  EXPECT_NEAR(frp_area(1.0), 17.6355, 1e-4);
  EXPECT_NEAR(frp_area(40.0), 705.42, 0.01);
}

// Plane points, distance 1000 m: 0–1–2 chain (900 m steps; 0 and 2 are 1800 m apart but linked
// through 1: single linkage), 3–4 are 999.9 m apart (merged), 5 alone, 6–7 exactly 1000 m apart
// (not closer than 1000: separate).
TEST(Firms, SingleLinkageClustersOnAHandMadeCase) {
  const std::vector<PlanePoint> points = {{0, 0},        {900, 0},   {1800, 0},  {5000, 0},
                                          {5000, 999.9}, {10000, 0}, {20000, 0}, {21000, 0}};
  EXPECT_EQ(cluster_detections(points, 1000), (std::vector<std::size_t>{0, 0, 0, 1, 1, 2, 3, 4}));
  EXPECT_EQ(cluster_detections(points, 0), (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(cluster_detections(points, 3300), (std::vector<std::size_t>{0, 0, 0, 0, 0, 1, 2, 2}));
}

// The oracle: connected components of the "closer than d" graph by depth-first search over all
// pairs, numbered in order of their first point.
std::vector<std::size_t> brute_force_clusters(const std::vector<PlanePoint>& p, double d) {
  const std::size_t none = SIZE_MAX;
  std::vector<std::size_t> label(p.size(), none);
  std::size_t next = 0;
  for (std::size_t s = 0; s < p.size(); ++s) {
    if (label[s] != none) continue;
    std::vector<std::size_t> stack = {s};
    label[s] = next;
    while (!stack.empty()) {
      const std::size_t a = stack.back();
      stack.pop_back();
      for (std::size_t b = 0; b < p.size(); ++b)
        if (label[b] == none && std::hypot(p[a].x - p[b].x, p[a].y - p[b].y) < d)
          label[b] = next, stack.push_back(b);
    }
    ++next;
  }
  return label;
}

RC_GTEST_PROP(Firms, ClustersEqualTheBruteForceComponents, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(0, 40);
  const auto coords = *rc::gen::container<std::vector<int>>(2 * n, rc::gen::inRange(-3000, 3000));
  const double d = *rc::gen::inRange(1, 1500);
  std::vector<PlanePoint> points;
  for (std::size_t k = 0; k < n; ++k)
    points.push_back({coords[2 * k] * 1.0, coords[2 * k + 1] * 1.0});
  RC_ASSERT(cluster_detections(points, d) == brute_force_clusters(points, d));
}

TEST(Firms, ClusterIsOneFireAtTheFrpWeightedCentroidWithTheSummedArea) {
  // Two detections ~0.9 km apart, FRP 10 and 30 MW: the fire lies 3/4 of the way to the second,
  // and its area is that of 40 MW, 705.42 m² (radius sqrt(705.42/π) = 14.985 m).
  const std::string csv = std::string(kModisHeader) +
                          "38.500,-122.500,320,1,1,2020-09-30,0405,T,80,6.0NRT,290,10,N\n"
                          "38.504,-122.492,320,1,1,2020-09-30,0405,T,80,6.0NRT,290,30,N\n";
  FirmsImport options;
  options.cluster_distance = 2000;
  options.uavs = {{-122.45, 38.45}};
  FirmsImportReport report;
  const json doc = firms_to_geojson(parse_firms_csv(csv, "two.csv"), options, &report);
  EXPECT_EQ(report.fires, 1u);
  ASSERT_EQ(doc["features"].size(), 3u);  // the fire, the UAV base, the mission
  const json& fire = doc["features"][0];
  EXPECT_NEAR(fire["properties"]["radius"].get<double>(), 14.985, 1e-3);
  EXPECT_EQ(fire["properties"]["detections"], 2);
  EXPECT_EQ(fire["properties"]["id"], "cluster-1");
  // Over 0.9 km, the plane centroid and the lon/lat interpolation differ by < 1e-7°.
  EXPECT_NEAR(fire["geometry"]["coordinates"][0].get<double>(), -122.500 + 0.75 * 0.008, 1e-6);
  EXPECT_NEAR(fire["geometry"]["coordinates"][1].get<double>(), 38.500 + 0.75 * 0.004, 1e-6);
  EXPECT_EQ(doc["features"][1]["properties"]["role"], "uav");
  // And it reads back as a scenario.
  const ScenarioSpec spec = parse_geojson_scenario(doc, "out.geojson");
  EXPECT_EQ(spec.fires.size(), 1u);
  EXPECT_NEAR(spec.fires[0].initial_area, 705.42, 0.01);
}

TEST(Firms, FixedRadiusAndNoClusteringGiveOneFirePerDetection) {
  FirmsImport options;
  options.bbox = BBox{-123, 38, -122, 39};
  options.radius = {false, 25};
  options.uavs = {{-122.5, 38.4}, {-122.6, 38.6}};
  const json doc = firms_to_geojson(parse_firms_csv(six_rows(), "f.csv"), options);
  ASSERT_EQ(doc["features"].size(), 7u);  // 4 detections in the box + 2 bases + the mission
  EXPECT_EQ(doc["features"][0]["properties"]["radius"], 25.0);
  EXPECT_EQ(doc["features"][0]["properties"]["id"], "firms-line-2");
  EXPECT_EQ(doc["features"][2]["properties"]["id"], "firms-line-6");
}

// --wind-speed/--wind-from give every fire the day's wind (docs/model.md#wind-driven-fires);
// without them no fire carries one, and the scenario reads back with the wind's ellipse.
TEST(Firms, TheDaysWindGoesToEveryFire) {
  FirmsImport options;
  options.bbox = BBox{-123, 38, -122, 39};
  options.radius = {false, 25};
  options.uavs = {{-122.5, 38.4}};
  const FirmsTable table = parse_firms_csv(six_rows(), "f.csv");
  const json calm = firms_to_geojson(table, options);
  for (const json& f : calm["features"]) EXPECT_FALSE(f["properties"].contains("wind_speed"));
  options.wind_speed = 5;
  options.wind_from_deg = 225;
  const json windy = firms_to_geojson(table, options);
  int fires = 0;
  for (const json& f : windy["features"]) {
    if (f["properties"]["role"] != "fire") continue;
    ++fires;
    EXPECT_EQ(f["properties"]["wind_speed"], 5.0);
    EXPECT_EQ(f["properties"]["wind_from_deg"], 225.0);
  }
  EXPECT_EQ(fires, 4);
  const Scenario s(parse_geojson_scenario(windy, "w.geojson"));
  for (int j = 0; j < s.num_fires(); ++j) {
    EXPECT_EQ(s.spec().fires[j].wind_speed, 5.0);
    EXPECT_FALSE(s.fire_model(j).windless());
  }
}

// Assets (docs/geo.md#assets): each fire's priority is 1 plus the weights of the assets within
// their radius, distances worked out by hand from the degrees (1° of latitude = 111.2 km, of
// longitude at 38.5° N: 87.0 km):
//   "town" (-122.50, 38.51), weight 4, radius 2 km: fire A (-122.50, 38.50) is 1.1 km away;
//   "city" (-122.60, 38.60), weight 10, radius 0.5 km: on fire B;
//   "area" (-122.55, 38.55), weight 1, radius 8 km: A and B are each 7.1 km away, F
//   (-122.40, 38.70) 20.5 km, E (-123.00, 38.00) 71 km.
// So A 1 + 4 + 1 = 6, B 1 + 10 + 1 = 12, E and F no priority field (1).
TEST(Firms, AssetsRaiseThePriorityOfTheFiresNearThem) {
  FirmsImport options;
  options.bbox = BBox{-123, 38, -122, 39};
  options.radius = {false, 25};
  options.uavs = {{-122.5, 38.4}};
  options.assets = {{{-122.50, 38.51}, 4, 2000, "town"},
                    {{-122.60, 38.60}, 10, 500, "city"},
                    {{-122.55, 38.55}, 1, 8000, "area"}};
  FirmsImportReport report;
  const json doc = firms_to_geojson(parse_firms_csv(six_rows(), "f.csv"), options, &report);
  std::map<std::string, json> priority;
  for (const json& f : doc["features"]) {
    if (f["properties"]["role"] == "fire")
      priority[f["properties"]["id"]] = f["properties"].value("priority", json(nullptr));
  }
  EXPECT_EQ(priority["firms-line-2"], 6.0);      // A
  EXPECT_EQ(priority["firms-line-3"], 12.0);     // B
  EXPECT_EQ(priority["firms-line-6"], nullptr);  // E
  EXPECT_EQ(priority["firms-line-7"], nullptr);  // F
  EXPECT_EQ(report.prioritised, 2u);
  // The scenario reads them back as its fires' priorities.
  const Scenario s(parse_geojson_scenario(doc, "p.geojson"));
  EXPECT_EQ(s.total_weight(), priority_weight(6 + 12 + 1 + 1));
  // Without assets no fire has the field: the import is what it was.
  // (Each document is kept in a variable: a loop over a member of a temporary reads freed memory.)
  options.assets.clear();
  const json plain = firms_to_geojson(parse_firms_csv(six_rows(), "f.csv"), options);
  for (const json& f : plain["features"]) EXPECT_FALSE(f["properties"].contains("priority"));
  // Priorities are capped at 1e6 (docs/geo.md#assets).
  options.assets.assign(11, Asset{{-122.50, 38.50}, kMaxAssetWeight, 1e6, ""});
  const json capped = firms_to_geojson(parse_firms_csv(six_rows(), "f.csv"), options);
  for (const json& f : capped["features"]) {
    if (f["properties"]["role"] == "fire") {
      EXPECT_EQ(f["properties"]["priority"], kMaxPriority);
    }
  }
}

TEST(Firms, AnAssetsFileIsReadAndItsErrorsAreOneLine) {
  const json good = json::parse(R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [-122.5, 38.5]},
     "properties": {"name": "Calistoga", "weight": 5, "radius": 4000}}]})");
  const std::vector<Asset> assets = parse_assets(good, "a.geojson");
  ASSERT_EQ(assets.size(), 1u);
  EXPECT_EQ(assets[0].name, "Calistoga");
  EXPECT_EQ(assets[0].weight, 5);
  EXPECT_EQ(assets[0].radius_m, 4000);
  EXPECT_EQ(assets[0].at.lon, -122.5);
  auto error_of = [](json doc) {
    try {
      parse_assets(doc, "a.geojson");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  json bad = good;
  bad["features"][0]["properties"]["weight"] = 0;
  EXPECT_NE(error_of(bad).find("a.geojson: features[0].properties.weight"), std::string::npos)
      << error_of(bad);
  bad = good;
  bad["features"][0]["properties"]["weight"] = 2e5;
  EXPECT_EQ(error_of(bad),
            "a.geojson: features[0].properties.weight must be at most 1e5 (got 200000.0)");
  bad = good;
  bad["features"][0]["properties"].erase("radius");
  EXPECT_NE(error_of(bad).find("features[0].properties.radius"), std::string::npos)
      << error_of(bad);
  bad = good;
  bad["features"][0]["geometry"]["coordinates"] = {200, 38};
  EXPECT_NE(error_of(bad).find("longitude"), std::string::npos) << error_of(bad);
  bad = good;
  bad["features"] = json::array();
  EXPECT_NE(error_of(bad).find("features has no asset"), std::string::npos) << error_of(bad);
}

TEST(Firms, CommandLineAssetsGivePrioritiesAndABadFileIsExitTwo) {
  TempDir dir;
  const std::string csv = dir.write("d.csv", six_rows());
  const std::string assets = dir.write("a.geojson", R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [-122.50, 38.51]},
     "properties": {"name": "town", "weight": 4, "radius": 2000}}]})");
  const std::string out = dir.file("s.geojson");
  auto r = test::garst("import-firms " + csv + " --bbox=-123,38,-122,39 --uav=-122.5,38.45 " +
                       "--assets " + assets + " -o " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("1 fires near an asset given a priority"), std::string::npos) << r.err;
  r = test::garst("solve " + out + " -q -o " + dir.file("sol.json"));
  EXPECT_EQ(r.status, 0) << r.err;
  const std::string broken = dir.write("b.geojson", R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [-122.5, 38.5]},
     "properties": {"weight": -1, "radius": 100}}]})");
  r = test::garst("import-firms " + csv + " --uav=-122.5,38.45 --assets " + broken + " -o " +
                  dir.file("x.geojson"));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("features[0].properties.weight"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.geojson")));
}

TEST(Firms, ImportErrorsForUsersNotCrashes) {
  const FirmsTable t = parse_firms_csv(six_rows(), "f.csv");
  FirmsImport options;
  EXPECT_THROW(firms_to_geojson(t, options), InputError);  // no UAV base
  options.uavs = {{-122.5, 38.4}};
  options.bbox = BBox{0, 0, 1, 1};
  EXPECT_THROW(firms_to_geojson(t, options), InputError);  // nothing passes the filter
  options.bbox.reset();
  options.uavs = {{-70.0, 40.0}};
  EXPECT_THROW(firms_to_geojson(t, options), InputError);  // a base 4000 km away
}

TEST(Firms, CommandLineImportsThenSolves) {
  TempDir dir;
  const std::string csv = dir.write("d.csv", six_rows());
  const std::string out = dir.file("s.geojson");
  auto r =
      test::garst("import-firms " + csv + " --bbox=-123,38,-122,39 --uav=-122.5,38.45 -o " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("6 detections, 4 kept by the filters, 4 fires, 1 UAV bases"),
            std::string::npos)
      << r.err;
  r = test::garst("solve " + out + " --solver greedy -q -o " + dir.file("sol.json") +
                  " --geojson " + dir.file("plan.geojson"));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("plan.geojson")));

  // The smallest sizes the import accepts still give a scenario that solve reads back; a
  // smaller power is refused by import-firms itself, not later by solve.
  const std::string weak =
      dir.write("weak.csv", std::string(kModisHeader) +
                                "38.5,-122.5,320,1,1,2020-09-30,0405,T,80,6,290,1e-6,N\n");
  r = test::garst("import-firms " + weak + " --uav=-122.5,38.45 -o " + dir.file("weak.geojson"));
  ASSERT_EQ(r.status, 0) << r.err;
  r = test::garst("solve " + dir.file("weak.geojson") + " -q -o " + dir.file("weak.sol.json"));
  EXPECT_EQ(r.status, 0) << r.err;
  const std::string weaker =
      dir.write("weaker.csv", std::string(kModisHeader) +
                                  "38.5,-122.5,320,1,1,2020-09-30,0405,T,80,6,290,1e-7,N\n");
  r = test::garst("import-firms " + weaker + " --uav=-122.5,38.45 -o " +
                  dir.file("weaker.geojson"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: " + weaker +
                       ":2:12: frp must be at least 1e-6 MW to size a fire from its FRP (got "
                       "\"1e-07\"); give a fixed radius\n");
  r = test::garst("import-firms " + weak + " --radius-from fixed:0.001 --uav=-122.5,38.45 -o " +
                  dir.file("tiny.geojson"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(test::garst("solve " + dir.file("tiny.geojson") + " -q -o " + dir.file("tiny.sol.json"))
                .status,
            0);

  // The day's wind, on the command line; out of range is exit 2 with the flag named.
  r = test::garst("import-firms " + csv +
                  " --uav=-122.5,38.45 --wind-speed 4.5 --wind-from 300 -o " +
                  dir.file("wind.geojson"));
  ASSERT_EQ(r.status, 0) << r.err;
  const Scenario windy(read_geojson_scenario(dir.file("wind.geojson")));
  ASSERT_GT(windy.num_fires(), 0);
  EXPECT_EQ(windy.spec().fires[0].wind_speed, 4.5);
  EXPECT_EQ(windy.spec().fires[0].wind_from_deg, 300);
  r = test::garst("import-firms " + csv + " --uav=-122.5,38.45 --wind-speed 150 -o " +
                  dir.file("gale.geojson"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--wind-speed"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("gale.geojson")));

  r = test::garst("import-firms " + csv + " -o " + dir.file("none.geojson"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "error: import-firms needs at least one UAV base: give --uav LON,LAT (once per UAV)\n");
  EXPECT_FALSE(std::filesystem::exists(dir.file("none.geojson")));

  const std::string bad =
      dir.write("bad.csv", std::string(kModisHeader) +
                               "38.5,-122.5,320,1,1,2020-09-31,0405,T,80,6,290,10,N\n");
  r = test::garst("import-firms " + bad + " --uav=-122.5,38.45 -o " + dir.file("x.geojson"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "error: " + bad + ":2:6: acq_date must be a date YYYY-MM-DD (got \"2020-09-31\")\n");
}

std::string real_csv() {
  return std::string(GARST_SOURCE_DIR) + "/data/firms/modis_usa_2020-09-30.csv";
}

// The real Northern California cluster (NASA FIRMS MODIS, 2020-09-30): 164 detections in the box.
TEST(Firms, RealNorthernCaliforniaClusterImports) {
  FirmsImport options;
  options.bbox = BBox{-123, 38, -122, 39};
  options.uavs = {{-122.435, 38.578}};
  FirmsImportReport report;
  firms_to_geojson(read_firms_csv(real_csv()), options, &report);
  EXPECT_EQ(report.rows, 2575u);
  EXPECT_EQ(report.kept, 164u);
}

// data/firms-norcal-2020-09-30.geojson (a static scenario: every fire at t = 0, as the results
// in docs/geo.md were computed) is exactly what the command in docs/geo.md makes, and a GIS
// client reads it.
TEST(Firms, ExampleScenarioInDataIsReproducible) {
  TempDir dir;
  const std::string out = dir.file("norcal.geojson");
  const auto r = test::garst("import-firms " + real_csv() +
                             " --bbox=-123,38,-122,39 --uav=-122.435,38.578 --uav=-122.579,38.579"
                             " --uav=-122.470,38.505 --static -o " +
                             out);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(test::read_text(out), test::read_text(std::string(GARST_SOURCE_DIR) +
                                                  "/data/firms-norcal-2020-09-30.geojson"));
  if (!test::on_path("ogrinfo")) GTEST_SKIP() << "ogrinfo (gdal-bin) is not installed";
  const auto info = test::run("ogrinfo -ro -al -so " + out);
  EXPECT_NE(info.out.find("Feature Count: 168"), std::string::npos)
      << info.out;  // 164 fires, 3 bases, the mission
  EXPECT_NE(info.out.find("Geometry: Point"), std::string::npos) << info.out;
}

// Fires that no UAV can quench even at t = 0 are those with A0 >= A_c = (φq/(2·sqrt(π)·φs))² =
// (20/(2·1.77245·0.07))² = 6 496.0 m², i.e. FRP >= 6 496.0 · 56 703.74 W/m² = 368.35 MW. Counted
// here straight from the CSV's frp column (column 12) in the box.
TEST(Firms, ExampleFiresTooLargeFromTheStartMatchTheirFrp) {
  std::istringstream csv(test::read_text(real_csv()));
  std::string line;
  std::getline(csv, line);  // header
  int too_large = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    const double lat = std::stod(f[0]), lon = std::stod(f[1]), frp = std::stod(f[11]);
    if (lat >= 38 && lat <= 39 && lon >= -123 && lon <= -122 && frp >= 368.35) ++too_large;
  }
  const Scenario s(
      read_any_scenario(std::string(GARST_SOURCE_DIR) + "/data/firms-norcal-2020-09-30.geojson"));
  int unquenchable = 0;
  for (int j = 0; j < s.num_fires(); ++j) unquenchable += s.deadline(0, j) <= 0 ? 1 : 0;
  EXPECT_EQ(s.num_fires(), 164);
  EXPECT_EQ(s.num_uavs(), 3);
  EXPECT_GT(too_large, 0);
  EXPECT_EQ(unquenchable, too_large);
}

// ---- acquisition times: appears_s ----------------------------------------------------------

// By hand: 2020-01-01T00:00Z is 1 577 836 800 s after the epoch (50 years, 12 leap days); 2020
// is a leap year, so 2020-09-30 is day 31+29+31+30+31+30+31+31+29 = 273 after it.
TEST(FirmsTimes, EpochSecondsCountCalendarDaysAndLeapYears) {
  EXPECT_EQ(firms_epoch_seconds(197001010000), 0);
  EXPECT_EQ(firms_epoch_seconds(202001010000), 1577836800);
  EXPECT_EQ(firms_epoch_seconds(202009300545), 1577836800 + 273 * 86400 + 5 * 3600 + 45 * 60);
  EXPECT_EQ(firms_epoch_seconds(202003010100) - firms_epoch_seconds(202002282300), 26 * 3600);
  EXPECT_EQ(firms_epoch_seconds(202101010000) - firms_epoch_seconds(202012312359), 60);
  EXPECT_EQ(firms_epoch_seconds(210003010000) - firms_epoch_seconds(210002280000), 86400);  // 2100
  EXPECT_EQ(firms_time_text(202010010005), "2020-10-01T00:05Z");
}

// appears_s of each fire feature, by id.
std::map<std::string, double> appearances(const json& doc) {
  std::map<std::string, double> out;
  for (const json& f : doc["features"])
    if (f["properties"]["role"] == "fire")
      out[f["properties"]["id"]] = f["properties"].value("appears_s", -1.0);
  return out;
}

// In the box: line 2 at 09-30 04:05 (t0), line 3 at 19:25 (+15 h 20 min = 55 200 s), line 7 at
// 10-01 00:05 written "5" (+20 h = 72 000 s), line 6 at 10-01 06:30 (+26 h 25 min = 95 100 s).
TEST(FirmsTimes, EachFireAppearsAtItsAcquisitionFromTheEarliestKept) {
  FirmsImport options;
  options.bbox = BBox{-123, 38, -122, 39};
  options.uavs = {{-122.5, 38.4}};
  FirmsImportReport report;
  const json doc = firms_to_geojson(parse_firms_csv(six_rows(), "f.csv"), options, &report);
  using M = std::map<std::string, double>;
  EXPECT_EQ(appearances(doc), (M{{"firms-line-2", 0},
                                 {"firms-line-3", 55200},
                                 {"firms-line-6", 95100},
                                 {"firms-line-7", 72000}}));
  EXPECT_FALSE(doc.contains("properties"));  // RFC 7946 §7.1: on the mission feature instead
  EXPECT_EQ(doc["features"].back()["properties"]["t0_utc"], "2020-09-30T04:05Z");
  EXPECT_EQ(report.t0, 202009300405);
  EXPECT_EQ(report.last_appears_s, 95100);
  // The scenario reader takes them as the fires' report times.
  const ScenarioSpec spec = parse_geojson_scenario(doc, "out.geojson");
  EXPECT_EQ(spec.fires[1].appears_s, 55200);

  // An explicit origin: 2020-09-30T00:00, so line 2 appears at 4 h 5 min = 14 700 s.
  options.time_origin = 202009300000;
  EXPECT_EQ(appearances(firms_to_geojson(parse_firms_csv(six_rows(), "f.csv"), options))
                .at("firms-line-2"),
            14700);
  // Static: no appears_s, no t0_utc, as before times were kept.
  options.keep_times = false;
  const json flat = firms_to_geojson(parse_firms_csv(six_rows(), "f.csv"), options);
  EXPECT_EQ(appearances(flat).at("firms-line-3"), -1);
  EXPECT_FALSE(flat["features"].back()["properties"].contains("t0_utc"));
}

// Times without leading zeros: "830" is 08:30, "45" is 00:45. t0 = 09-30 00:45, so 08:30 is
// 7 h 45 min = 27 900 s later and 10-01 "5" (00:05) is 23 h 20 min = 84 000 s later.
TEST(FirmsTimes, ShortAcquisitionTimesReadAsHhmmWithoutLeadingZeros) {
  const std::string csv = std::string(kModisHeader) +
                          "38.50,-122.50,320,1,1,2020-09-30,830,T,80,6.0NRT,290,10,N\n"
                          "38.60,-122.60,320,1,1,2020-09-30,45,T,80,6.0NRT,290,10,N\n"
                          "38.70,-122.40,320,1,1,2020-10-01,5,T,80,6.0NRT,290,10,N\n";
  FirmsImport options;
  options.uavs = {{-122.5, 38.4}};
  using M = std::map<std::string, double>;
  EXPECT_EQ(appearances(firms_to_geojson(parse_firms_csv(csv, "s.csv"), options)),
            (M{{"firms-line-2", 27900}, {"firms-line-3", 0}, {"firms-line-4", 84000}}));
}

// Two detections 0.9 km apart merged at 2 km: the later one (19:25) comes first in the file, the
// earlier (04:05) second; a third far away at 01:00 is t0. The merged fire appears at its
// earliest member, 04:05 - 01:00 = 3 h 5 min = 11 100 s.
TEST(FirmsTimes, AMergedFireAppearsAtItsEarliestDetection) {
  const std::string csv = std::string(kModisHeader) +
                          "38.500,-122.500,320,1,1,2020-09-30,1925,T,80,6.0NRT,290,10,N\n"
                          "38.504,-122.492,320,1,1,2020-09-30,0405,T,80,6.0NRT,290,30,N\n"
                          "38.900,-122.100,320,1,1,2020-09-30,0100,T,80,6.0NRT,290,10,N\n";
  FirmsImport options;
  options.cluster_distance = 2000;
  options.uavs = {{-122.45, 38.45}};
  using M = std::map<std::string, double>;
  EXPECT_EQ(appearances(firms_to_geojson(parse_firms_csv(csv, "m.csv"), options)),
            (M{{"cluster-1", 11100}, {"firms-line-4", 0}}));
}

TEST(FirmsTimes, RejectsBadTimesAndOrigins) {
  auto error_of = [](const std::string& row) {
    try {
      parse_firms_csv(std::string(kModisHeader) + row, "t.csv");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  auto row = [](const std::string& date, const std::string& time) {
    return "38.5,-122.5,320,1,1," + date + "," + time + ",T,80,6.0NRT,290,10,N\n";
  };
  for (const char* time : {"2400", "0060", "12345", "8:30", "", "-830", "+830", "08.3"})
    EXPECT_EQ(error_of(row("2020-09-30", time)),
              "t.csv:2:7: acq_time must be a UTC time hhmm (got \"" + std::string(time) + "\")");
  for (const char* date : {"2020-13-01", "2021-02-29", "20200930", "1899-12-31", "2020-9-30"})
    EXPECT_EQ(error_of(row(date, "0405")),
              "t.csv:2:6: acq_date must be a date YYYY-MM-DD (got \"" + std::string(date) + "\")");
  EXPECT_EQ(error_of(row("2020-02-29", "2359")), "(no error)");

  FirmsImport options;
  options.uavs = {{-122.5, 38.4}};
  options.time_origin = 202009300406;  // one minute after the earliest detection
  try {
    firms_to_geojson(parse_firms_csv(six_rows(), "f.csv"), options);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "import-firms: --t0 2020-09-30T04:06Z is after the earliest detection kept "
                 "(2020-09-30T04:05Z, line 2): no fire may appear before t = 0");
  }
  options.time_origin = 198801010000;  // 1e9 s is 31.7 years
  EXPECT_THROW(firms_to_geojson(parse_firms_csv(six_rows(), "f.csv"), options), InputError);
}

TEST(FirmsTimes, CommandLineKeepsTimesByDefault) {
  TempDir dir;
  const std::string csv = dir.write("d.csv", six_rows());
  auto r = test::garst("import-firms " + csv + " --uav=-122.5,38.45 -o " + dir.file("t.geojson"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("6 fires, 1 UAV bases, appearing over 0-95100 s from t0 2020-09-30T04:05Z"),
            std::string::npos)
      << r.err;
  const ScenarioSpec spec = read_any_scenario(dir.file("t.geojson"));
  EXPECT_EQ(spec.fires[4].appears_s, 95100);  // line 6
  r = test::garst("import-firms " + csv + " --uav=-122.5,38.45 --t0 2020-09-30T00:00 -o " +
                  dir.file("t0.geojson"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_any_scenario(dir.file("t0.geojson")).fires[0].appears_s, 14700);
  r = test::garst("import-firms " + csv + " --uav=-122.5,38.45 --static -o " +
                  dir.file("s.geojson"));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const FireSpec& f : read_any_scenario(dir.file("s.geojson")).fires)
    EXPECT_EQ(f.appears_s, 0);
  EXPECT_EQ(test::garst("import-firms " + csv + " --uav=-122.5,38.45 --static --t0 2020-09-30 -o " +
                        dir.file("x.geojson"))
                .status,
            2);
  const std::string bad =
      dir.write("bad.csv", std::string(kModisHeader) +
                               "38.5,-122.5,320,1,1,2020-09-30,2400,T,80,6,290,10,N\n");
  r = test::garst("import-firms " + bad + " --uav=-122.5,38.45 -o " + dir.file("y.geojson"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: " + bad + ":2:7: acq_time must be a UTC time hhmm (got \"2400\")\n");
  EXPECT_FALSE(std::filesystem::exists(dir.file("y.geojson")));
}

// The bundled day: the box's 164 detections come from eight overpasses (counted from the CSV's
// acq_date/acq_time columns with awk), 2020-09-30 05:45 to 10-01 21:45. By hand from 05:45:
// 10:00 is +4 h 15 min, 19:25 +13 h 40 min, 21:05 +15 h 20 min, 10-01 06:30 +24 h 45 min,
// 10:45 +29 h, 18:30 +36 h 45 min, 21:45 +40 h.
TEST(FirmsTimes, TheBundledDayUnfoldsOverEightOverpasses) {
  FirmsImport options;
  options.bbox = BBox{-123, 38, -122, 39};
  options.uavs = {{-122.435, 38.578}};
  std::map<double, int> fires_at;
  for (const auto& [id, t] : appearances(firms_to_geojson(read_firms_csv(real_csv()), options)))
    ++fires_at[t];
  const auto h = [](int hours, int minutes) { return hours * 3600.0 + minutes * 60.0; };
  EXPECT_EQ(fires_at, (std::map<double, int>{{0, 26},
                                             {h(4, 15), 20},
                                             {h(13, 40), 21},
                                             {h(15, 20), 24},
                                             {h(24, 45), 35},
                                             {h(29, 0), 10},
                                             {h(36, 45), 17},
                                             {h(40, 0), 11}}));
}

}  // namespace
}  // namespace garst::io
