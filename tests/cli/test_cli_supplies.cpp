// Water and batteries from the command line (docs/model.md#water-and-batteries): import-firms
// writes bases, tanks and batteries; solve places stops and writes them as {"stop": ID}; the file
// reads back to the same metrics; what is not modelled yet is refused in one line.
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "support/run.hpp"

namespace garst::test::supplies {  // named: the unity build batches CLI tests together
namespace {

using nlohmann::json;

json read_json(const std::filesystem::path& p) { return json::parse(read_text(p)); }

// One UAV at base "home" with a 15 s tank; two fires that need 19 s together (8 s and 11 s).
const char* kScenario = R"({
  "speed": 20, "quench_rate": 20, "spread_rate": 0.07,
  "bases": [{"id": "home", "x": 0, "y": 0, "refill_s": 30}],
  "water_points": [{"id": "lake", "x": 300, "y": 0, "refill_s": 10}],
  "uavs": [{"base": "home", "tank_s": 15, "endurance_s": 1200}],
  "fires": [{"x": 200, "y": 0, "radius": 6, "id": "a"}, {"x": 400, "y": 0, "radius": 6, "id": "b"}]
})";

TEST(CliSupplies, SolvePlacesStopsAndTheFileReadsBack) {
  const TempDir dir;
  write_text(dir.path() / "s.json", kScenario);
  for (const std::string solver : {"memetic", "greedy"}) {
    const CliRun r = garst("solve s.json --solver " + solver + " -o p.json -q", dir.path());
    ASSERT_EQ(r.status, 0) << r.err;
    const json p = read_json(dir.path() / "p.json");
    EXPECT_EQ(p["metrics"]["battery_excess_s"], 0.0) << solver;
    EXPECT_EQ(p["metrics"]["infeasible"], 0) << solver;  // both fires, with a refill between
    bool stopped = false;
    for (const json& item : p["routes"][0]) stopped = stopped || item.is_object();
    EXPECT_TRUE(stopped) << p["routes"].dump();
    EXPECT_FALSE(p["stops"].empty());
    EXPECT_NE(p["bound"]["method"].get<std::string>().find("without tanks"), std::string::npos);
    const CliRun e = garst("evaluate s.json p.json", dir.path());
    ASSERT_EQ(e.status, 0) << e.err;
    EXPECT_EQ(json::parse(e.out), p["metrics"]);
  }
}

TEST(CliSupplies, WhatIsNotModelledYetIsRefusedInOneLine) {
  const TempDir dir;
  write_text(dir.path() / "s.json", kScenario);
  const CliRun exact = garst("solve s.json --solver exact -o p.json", dir.path());
  EXPECT_EQ(exact.status, 3);
  EXPECT_NE(exact.err.find("exact proves optima without tanks"), std::string::npos) << exact.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "p.json"));
  const CliRun mission = garst("simulate s.json -o m.json", dir.path());
  EXPECT_EQ(mission.status, 3);
  EXPECT_NE(mission.err.find("missions with tanks"), std::string::npos) << mission.err;
  const CliRun crews = garst("solve s.json --option crews=true -o p.json", dir.path());
  EXPECT_EQ(crews.status, 3);
}

TEST(CliSupplies, ImportFirmsWritesBasesTanksAndBatteries) {
  const TempDir dir;
  const std::string csv = source_path("data/firms/modis_usa_2020-09-30.csv");
  const std::string base = "-122.435,38.578";
  write_text(dir.path() / "lake.geojson", R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [-122.5, 38.55]},
     "properties": {"id": "lake-berryessa", "refill_s": 60}}]})");
  const CliRun r =
      garst("import-firms " + csv + " --bbox=-123,38,-122,39 --uav=" + base + " --base=" + base +
                " --water-points lake.geojson --tank-s 120 --endurance-s 2400 "
                "-o s.geojson",
            dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const json doc = read_json(dir.path() / "s.geojson");
  int bases = 0, waters = 0;
  for (const json& f : doc["features"]) {
    const json& p = f["properties"];
    if (p["role"] == "base") {
      ++bases;
      EXPECT_EQ(p["refill_s"], 300.0);
    }
    if (p["role"] == "water_point") {
      ++waters;
      EXPECT_EQ(p["id"], "lake-berryessa");
    }
    if (p["role"] == "uav") {
      EXPECT_EQ(p["base"], "station-1");
      EXPECT_EQ(p["tank_s"], 120.0);
      EXPECT_EQ(p["endurance_s"], 2400.0);
    }
  }
  EXPECT_EQ(bases, 1);
  EXPECT_EQ(waters, 1);
  const CliRun s =
      garst("solve s.geojson --solver memetic -o p.json -q --geojson plan.geojson --kml plan.kml",
            dir.path());
  ASSERT_EQ(s.status, 0) << s.err;
  // Every picture of a plan with stops (under the sanitizers too: a stop has no task).
  ASSERT_NE(read_text(dir.path() / "p.json").find("\"stop\""), std::string::npos);
  EXPECT_NE(read_text(dir.path() / "plan.kml").find("refill at station-1"), std::string::npos);
  for (const std::string view : {"map", "gantt", "areas", "html"}) {
    const CliRun p = garst("plot s.geojson p.json --view " + view + " -o view." +
                               (view == "html" ? "html" : "svg"),
                           dir.path());
    EXPECT_EQ(p.status, 0) << view << ": " << p.err;
  }
  const json plan = read_json(dir.path() / "plan.geojson");
  int drawn_points = 0;
  for (const json& f : plan["features"])
    drawn_points += f["properties"]["role"] == "base" || f["properties"]["role"] == "water_point";
  EXPECT_EQ(drawn_points, 2);
  // Without the new options, the import is as it was: no base, no tank.
  const CliRun plain =
      garst("import-firms " + csv + " --bbox=-123,38,-122,39 --uav=" + base + " -o plain.geojson",
            dir.path());
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_EQ(read_text(dir.path() / "plain.geojson").find("tank_s"), std::string::npos);
  EXPECT_EQ(read_text(dir.path() / "plain.geojson").find("\"base\""), std::string::npos);
}

}  // namespace
}  // namespace garst::test::supplies
