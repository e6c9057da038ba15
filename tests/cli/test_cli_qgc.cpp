// --qgc-plan DIR of solve, simulate and replan end to end (docs/qgc.md): one .plan and one
// .waypoints file per UAV whose loiters are the written schedule's quench times, refused with
// exit 2 and no file written for a folder it cannot use or a scenario without a map; and
// simulate's and replan's --geojson and --kml.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/run.hpp"

namespace garst {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::garst;
using test::TempDir;

// Two bases ("north base" has a space: its files are "north_base.*"), three fires, one of them
// reported at 60 s (an event for simulate).
const char* const kGeoMission =
    R"({"type": "FeatureCollection", "features": [
      {"type": "Feature", "geometry": {"type": "Point", "coordinates": [-122.50, 38.50]},
       "properties": {"role": "uav", "id": "north base"}},
      {"type": "Feature", "geometry": {"type": "Point", "coordinates": [-122.49, 38.49]},
       "properties": {"role": "uav", "id": "south"}},
      {"type": "Feature", "geometry": {"type": "Point", "coordinates": [-122.495, 38.505]},
       "properties": {"role": "fire", "radius": 6, "id": "glass"}},
      {"type": "Feature", "geometry": {"type": "Point", "coordinates": [-122.485, 38.485]},
       "properties": {"role": "fire", "radius": 5, "id": "oak"}},
      {"type": "Feature", "geometry": {"type": "Point", "coordinates": [-122.505, 38.495]},
       "properties": {"role": "fire", "radius": 4, "id": "late", "appears_s": 60}},
      {"type": "Feature", "geometry": null,
       "properties": {"role": "mission", "name": "qgc", "speed": 20, "quench_rate": 20,
                      "spread_rate": 0.07, "t0_utc": "2020-09-30T05:45Z"}}]})";

using test::read_text;

// The files' stems of the two UAVs.
const std::vector<std::string> kStems = {"north_base", "south"};

// The loiter times (param1 of every MAV_CMD_NAV_LOITER_TIME) of a .plan file, in order; and
// that the file ends with return to launch.
std::vector<double> loiters_of(const fs::path& plan_file) {
  const json items = json::parse(read_text(plan_file))["mission"]["items"];
  EXPECT_FALSE(items.empty());
  if (!items.empty()) {
    EXPECT_EQ(items.back()["command"], 20);
  }
  std::vector<double> out;
  for (const json& item : items)
    if (item["command"] == 19) out.push_back(item["params"][0].get<double>());
  return out;
}

// Each UAV's loiters in `folder` are, in order, the quench times of its tasks in `tasks` (a
// schedule's served ones, or a mission's).
void expect_loiters_are_quenches(const fs::path& folder, const json& tasks) {
  for (int u = 0; u < 2; ++u) {
    std::vector<double> quench;
    for (const json& task : tasks)
      if (task["uav"] == u && task.value("feasible", true))
        quench.push_back(task["quench_s"].get<double>());
    EXPECT_EQ(loiters_of(folder / (kStems[u] + ".plan")), quench) << kStems[u];
  }
}

std::size_t lines_of(const std::string& text) {
  std::size_t n = 0;
  for (const char c : text) n += c == '\n';
  return n;
}

TEST(CliQgc, SolveWritesAPlanAndWaypointsPerUavWithTheSchedulesQuenchTimes) {
  TempDir dir;
  dir.write("m.geojson", kGeoMission);
  const auto r = garst("solve m.geojson --solver greedy -q -o s.json --qgc-plan out", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* file :
       {"north_base.plan", "north_base.waypoints", "south.plan", "south.waypoints"})
    EXPECT_TRUE(fs::exists(dir / "out" / file)) << file;
  const json solution = json::parse(read_text(dir / "s.json"));
  expect_loiters_are_quenches(dir / "out", solution["schedule"]);
  std::size_t loiters = 0;
  for (const std::string& stem : kStems) {
    const fs::path plan = dir / "out" / (stem + ".plan");
    loiters += loiters_of(plan).size();
    const json items = json::parse(read_text(plan))["mission"]["items"];
    EXPECT_EQ(lines_of(read_text(dir / "out" / (stem + ".waypoints"))), items.size() + 2);
  }
  EXPECT_EQ(loiters, 3u);  // every fire served
  EXPECT_NE(r.err.find("QGroundControl missions written to out"), std::string::npos) << r.err;
  // --qgc-altitude reaches the files; out of range is refused.
  const auto high = garst(
      "solve m.geojson --solver greedy -q -o s2.json --qgc-plan out "
      "--qgc-altitude 55",
      dir);
  ASSERT_EQ(high.status, 0) << high.err;
  EXPECT_EQ(json::parse(read_text(dir / "out" / "south.plan"))["mission"]["items"][0]["params"][6],
            55.0);
  const auto bad = garst("solve m.geojson -q -o s3.json --qgc-plan out --qgc-altitude 0", dir);
  EXPECT_EQ(bad.status, 2) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "s3.json"));
}

TEST(CliQgc, AFolderItCannotUseIsOneLineExitTwoAndNoFile) {
  TempDir dir;
  dir.write("m.geojson", kGeoMission);
  dir.write("taken", "a file");
  struct Case {
    std::string dir, message;
  };
  const std::vector<Case> cases = {
      {"taken", "error: --qgc-plan taken exists and is not a folder\n"},
      {"missing/out", "error: cannot write missing/out: folder missing does not exist\n"}};
  for (const Case& c : cases) {
    const auto r = garst("solve m.geojson --solver greedy -q -o s.json --qgc-plan " + c.dir, dir);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err, c.message);
    EXPECT_FALSE(fs::exists(dir / "s.json")) << c.dir;
  }
  EXPECT_EQ(read_text(dir / "taken"), "a file");
  // An unwritable folder (not as root: root writes anywhere).
  if (::geteuid() != 0) {
    fs::create_directory(dir / "locked");
    fs::permissions(dir / "locked", fs::perms::owner_read | fs::perms::owner_exec);
    const auto r = garst("solve m.geojson --solver greedy -q -o s.json --qgc-plan locked", dir);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_FALSE(fs::exists(dir / "s.json"));
    fs::permissions(dir / "locked", fs::perms::owner_all);
  }
  // A plain JSON scenario has no map.
  dir.write("s.json.in", R"({"speed": 20, "quench_rate": 20, "spread_rate": 0.07,
      "uavs": [{"x": 0, "y": 0}], "fires": [{"x": 100, "y": 0, "radius": 5}]})");
  fs::rename(dir / "s.json.in", dir / "plain.json");
  const auto plain = garst("solve plain.json --solver greedy -q -o s.json --qgc-plan q", dir);
  EXPECT_EQ(plain.status, 2) << plain.err;
  EXPECT_NE(plain.err.find("--qgc-plan needs a .geojson scenario"), std::string::npos) << plain.err;
  EXPECT_EQ(std::count(plain.err.begin(), plain.err.end(), '\n'), 1);
  EXPECT_FALSE(fs::exists(dir / "q"));
  EXPECT_FALSE(fs::exists(dir / "s.json"));
}

// simulate exports what the UAVs did: each loiter is a task of the mission file, in order.
TEST(CliQgc, SimulateWritesTheExecutedMissionAndItsMaps) {
  TempDir dir;
  dir.write("m.geojson", kGeoMission);
  const auto r = garst(
      "simulate m.geojson --solver greedy -q -o mission.json --qgc-plan out --geojson map.geojson "
      "--kml map.kml --state-at 30 --state state.json",
      dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json mission = json::parse(read_text(dir / "mission.json"));
  expect_loiters_are_quenches(dir / "out", mission["tasks"]);
  const json map = json::parse(read_text(dir / "map.geojson"));
  int served = 0;
  for (const json& f : map["features"]) served += f["properties"].value("served", false);
  EXPECT_EQ(served, mission["tasks"].size());
  const std::string kml = read_text(dir / "map.kml");
  // The mission's clock from its t0_utc: the first flight leaves at t = 0.
  EXPECT_NE(kml.find("<begin>2020-09-30T05:45:00.000Z</begin>"), std::string::npos);
  EXPECT_NE(kml.find("<Folder><name>quenches</name>"), std::string::npos);

  // replan: the plan made from the state, on the map of the mission it came from.
  const auto p = garst(
      "replan state.json --solver greedy -o plan.json --qgc-plan rp --kml rp.kml "
      "--geojson rp.geojson --map-scenario m.geojson",
      dir);
  ASSERT_EQ(p.status, 0) << p.err;
  expect_loiters_are_quenches(dir / "rp", json::parse(read_text(dir / "plan.json"))["schedule"]);
  EXPECT_TRUE(fs::exists(dir / "rp.kml"));
  EXPECT_EQ(json::parse(read_text(dir / "rp.geojson"))["type"], "FeatureCollection");
  // Without the map, or with another mission's: exit 2, nothing written.
  const auto unmapped = garst("replan state.json --solver greedy -o p2.json --qgc-plan rp2", dir);
  EXPECT_EQ(unmapped.status, 2) << unmapped.err;
  dir.write("other.geojson", R"({"type": "FeatureCollection", "features": [
      {"type": "Feature", "geometry": {"type": "Point", "coordinates": [-122.50, 38.50]},
       "properties": {"role": "uav", "id": "x"}},
      {"type": "Feature", "geometry": {"type": "Point", "coordinates": [-122.49, 38.49]},
       "properties": {"role": "fire", "radius": 6}}]})");
  const auto other = garst(
      "replan state.json --solver greedy -o p2.json --kml k.kml --map-scenario other.geojson", dir);
  EXPECT_EQ(other.status, 2) << other.err;
  EXPECT_NE(other.err.find("other.geojson: the number of UAVs is not the state's"),
            std::string::npos)
      << other.err;
  EXPECT_FALSE(fs::exists(dir / "p2.json"));
  EXPECT_FALSE(fs::exists(dir / "rp2"));
  EXPECT_FALSE(fs::exists(dir / "k.kml"));
}

}  // namespace
}  // namespace garst
