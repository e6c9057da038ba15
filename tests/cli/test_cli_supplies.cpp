// Water and batteries from the command line (docs/model.md#water-and-batteries): import-firms
// writes bases, tanks and batteries; solve places stops and writes them as {"stop": ID}; the file
// reads back to the same metrics; what is not modelled yet is refused in one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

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
  for (const std::string solver : {"memetic", "greedy", "exact"}) {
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

// exact's optimum over its family (docs/exact.md#tanks-batteries-and-stops): both fires with the
// lake's refill between (10 s) rather than the base's (30 s), and the claim's scope in its info.
TEST(CliSupplies, ExactSaysWhatItProves) {
  const TempDir dir;
  write_text(dir.path() / "s.json", kScenario);
  const CliRun r = garst("solve s.json --solver exact -o p.json -q", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const json p = read_json(dir.path() / "p.json");
  EXPECT_EQ(p["routes"], json::parse(R"([[0, {"stop": "lake"}, 1]])"));
  EXPECT_EQ(p["info"]["proven_optimal"], true);
  EXPECT_NE(p["info"]["proven_over"].get<std::string>().find("at most 2 times"), std::string::npos);
}

TEST(CliSupplies, WhatIsNotModelledYetIsRefusedInOneLine) {
  const TempDir dir;
  write_text(dir.path() / "s.json", kScenario);
  const CliRun exact =
      garst("solve s.json --solver exact --option max_supplied_routes=10 -o p.json", dir.path());
  EXPECT_EQ(exact.status, 3);
  EXPECT_NE(exact.err.find("24 routes with one visit per fire, more than max_supplied_routes = 10"),
            std::string::npos)
      << exact.err;
  EXPECT_EQ(std::count(exact.err.begin(), exact.err.end(), '\n'), 1) << exact.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "p.json"));
  for (const std::string solver : {"memetic", "exact"}) {
    const CliRun crews =
        garst("solve s.json --solver " + solver + " --option crews=true -o p.json", dir.path());
    EXPECT_EQ(crews.status, 3) << solver;
    EXPECT_NE(crews.err.find("crews are not modelled with tanks"), std::string::npos) << crews.err;
  }
}

// A state with the UAV's levels (docs/dynamic.md#tank-and-battery-levels): at t = 100 s the UAV
// hovers over fire a, put out; fire b (150 m², 200 m east, about 10 s of spraying) burns.
std::string state_with(const std::string& uav) {
  return R"({"scenario": )" + std::string(kScenario) + R"(, "t_s": 100, "uavs": [)" + uav +
         R"(], "fires": [{"status": "out"}, {"status": "burning", "area_m2": 150}]})";
}

json replan_of(const TempDir& dir, const std::string& uav, const std::string& options = "") {
  write_text(dir.path() / "state.json", state_with(uav));
  const CliRun r = garst("replan state.json -o plan.json " + options, dir.path());
  EXPECT_EQ(r.status, 0) << r.err;
  return r.status == 0 ? read_json(dir.path() / "plan.json") : json();
}

TEST(CliSupplies, AReplanStartsFromTheLevelsOfTheState) {
  const TempDir dir;
  const std::string at_a = R"({"status": "idle", "x": 200, "y": 0, )";
  const json stop_lake = {{"stop", "lake"}};
  // A full tank puts b out straight away; with 1 s left the UAV refills at the lake on its way.
  const json full = replan_of(dir, at_a + R"("tank_s": 15, "battery_s": 600})");
  EXPECT_EQ(full["routes"], json::parse("[[1]]"));
  const json dry = replan_of(dir, at_a + R"("tank_s": 1, "battery_s": 600})");
  EXPECT_EQ(dry["routes"], json::array({json::array({stop_lake, 1})}));
  EXPECT_EQ(dry["metrics"]["infeasible"], 0);
  EXPECT_EQ(dry["levels"][0]["tank_s"], 1.0);
  EXPECT_EQ(dry["route_fire_ids"], json::array({json::array({stop_lake, "b"})}));
  // 30 s of battery cannot take it to b (10 s), spray it (10 s) and home (20 s): the plan goes
  // home first for a fresh battery, and can be flown.
  const json short_battery = replan_of(dir, at_a + R"("tank_s": 15, "battery_s": 30})");
  EXPECT_EQ(short_battery["routes"][0][0], json({{"stop", "home"}}));
  EXPECT_EQ(short_battery["metrics"]["battery_excess_s"], 0.0);
  EXPECT_EQ(short_battery["metrics"]["infeasible"], 0);
  // Idle at the base, a UAV is on the ground with a fresh battery, whatever the state says.
  const json at_base = replan_of(dir, R"({"status": "idle", "x": 0, "y": 0, "battery_s": 1})");
  EXPECT_EQ(at_base["levels"][0]["battery_s"], 1200.0);
  EXPECT_EQ(at_base["routes"], json::parse("[[1]]"));
  // Refused in one line, exit 2, nothing written: a level above the full one, or one the UAV
  // does not carry.
  for (const auto& [uav, what] : std::vector<std::pair<std::string, std::string>>{
           {at_a + R"("tank_s": 20})", "uavs[0].tank_s must be at most the UAV's tank_s"},
           {at_a + R"("battery_s": -1})", "uavs[0].battery_s must be in [0, 1e+09] s (got -1)"}}) {
    write_text(dir.path() / "state.json", state_with(uav));
    const CliRun bad = garst("replan state.json -o plan2.json", dir.path());
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find(what), std::string::npos) << bad.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "plan2.json"));
  }
}

// A mission executed with water and batteries (docs/dynamic.md#tank-and-battery-levels): the
// mission file has its stops, its flights to them and its dry sprays; its state during the flight
// to b has the levels; every picture draws it, and a state names a refill by its point's id.
TEST(CliSupplies, SimulateFliesTheStopsAndWritesThemBack) {
  const TempDir dir;
  write_text(dir.path() / "s.json", kScenario);
  const CliRun r = garst("simulate s.json -o m.json --state-at 25 --state st.json -q", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const json m = read_json(dir.path() / "m.json");
  EXPECT_EQ(m["fire_status"], json::parse(R"(["out", "out"])"));
  ASSERT_FALSE(m["stops"].empty()) << m.dump();
  int refills = 0, to_stops = 0;
  for (const json& v : m["stops"]) refills += v.contains("refill_end_s") ? 1 : 0;
  for (const json& f : m["flights"]) to_stops += f.contains("stop") ? 1 : 0;
  EXPECT_GE(refills, 1);
  EXPECT_EQ(to_stops, static_cast<int>(m["stops"].size()));  // one flight to each stop
  for (const json& t : m["tasks"]) EXPECT_TRUE(t.contains("tank_empty")) << t.dump();
  bool stop_in_route = false;
  for (const json& item : m["routes"][0]) stop_in_route = stop_in_route || item.is_object();
  EXPECT_TRUE(stop_in_route) << m["routes"].dump();
  const json st = read_json(dir.path() / "st.json");
  EXPECT_TRUE(st["uavs"][0].contains("tank_s")) << st.dump();
  EXPECT_TRUE(st["uavs"][0].contains("battery_s")) << st.dump();
  // Home after b, it lands at the base and refills (30 s): then it is full, on the ground there.
  const json& home = m["stops"].back();
  ASSERT_EQ(home["home"], true) << m["stops"].dump();
  EXPECT_EQ(home["stop"], "home");
  EXPECT_NEAR(home["refill_end_s"].get<double>(), home["arrive_s"].get<double>() + 30, 1e-9);
  const double landed = home["refill_end_s"].get<double>() + 1;
  ASSERT_EQ(garst("simulate s.json -o m2.json -q --state-at " + std::to_string(landed) +
                      " --state landed.json",
                  dir.path())
                .status,
            0);
  EXPECT_EQ(read_json(dir.path() / "landed.json")["uavs"][0],
            json::parse(R"({"status": "idle", "x": 0.0, "y": 0.0, "tank_s": 15.0,
                            "battery_s": 1200.0})"));
  const CliRun re = garst("replan st.json -o plan.json -q", dir.path());
  EXPECT_EQ(re.status, 0) << re.err;
  for (const std::string view : {"map", "gantt", "areas", "html"}) {
    const std::string out = "view." + std::string(view == "html" ? "html" : "svg");
    const CliRun p = garst("plot s.json m.json --view " + view + " -o " + out, dir.path());
    EXPECT_EQ(p.status, 0) << view << ": " << p.err;
  }
  const CliRun g = garst("plot s.json m.json --view gantt -o gantt.svg", dir.path());
  ASSERT_EQ(g.status, 0) << g.err;
  EXPECT_NE(read_text(dir.path() / "gantt.svg").find("class=\"refill\""), std::string::npos);
  // A UAV refilling at a point the scenario does not have, a stop where the UAV is not going to
  // one, a flight to both a fire and a stop: one line each, exit 2, nothing written.
  for (const auto& [uav, what] : std::vector<std::pair<std::string, std::string>>{
           {R"({"status": "refilling", "stop": "sea", "until_s": 120})",
            "uavs[0].stop must name a base or water point of the scenario (got \"sea\")"},
           {R"({"status": "refilling", "until_s": 120})", "uavs[0].stop is missing"},
           {R"({"status": "refilling", "stop": "lake", "until_s": 90})",
            "uavs[0].until_s must be after t_s"},
           {R"({"status": "idle", "x": 0, "y": 0, "stop": "lake"})",
            "uavs[0].stop is only for a flying or refilling UAV (got status idle)"},
           {R"({"status": "flying", "x": 0, "y": 0, "stop": "lake", "fire": 1})",
            "uavs[0].stop and fire are both given"}}) {
    write_text(dir.path() / "bad.json", R"({"scenario": )" + std::string(kScenario) +
                                            R"(, "t_s": 100, "uavs": [)" + uav + R"(],
                 "fires": [{"status": "out"}, {"status": "burning", "area_m2": 150}]})");
    const CliRun bad = garst("replan bad.json -o plan2.json", dir.path());
    EXPECT_EQ(bad.status, 2) << uav;
    EXPECT_NE(bad.err.find("bad.json: " + what), std::string::npos) << bad.err;
    EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "plan2.json"));
  }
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
  // The same scenario run as a mission, with its GeoJSON and KML (a flight to a stop names it).
  const CliRun sim = garst(
      "simulate s.geojson -o m.json -q --geojson m.geojson --kml m.kml --qgc-plan qgc "
      "--no-clairvoyant",
      dir.path());
  ASSERT_EQ(sim.status, 0) << sim.err;
  if (!read_json(dir.path() / "m.json")["stops"].empty()) {
    EXPECT_NE(read_text(dir.path() / "m.kml").find("refill at"), std::string::npos);
  }
  // The UAV lands at its base after its last fire and refills there: a loiter over it.
  const json qgc = read_json(dir.path() / "qgc" / "base-1.plan")["mission"]["items"];
  ASSERT_GE(qgc.size(), 3u);
  EXPECT_EQ(qgc[qgc.size() - 2]["command"], 19) << qgc.dump();
  EXPECT_NEAR(qgc[qgc.size() - 2]["params"][0].get<double>(), 300.0, 1e-9);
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
