// `garst simulate` and `garst replan` end to end: a mission with nothing happening is solve's
// plan, the same seed gives the same mission file for any thread count, a plan from a state
// file written by hand respects that state, and bad state files are refused in one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "garst/io/scenario_io.hpp"
#include "garst/solvers/solver.hpp"
#include "mission/dynamic_scenarios.hpp"
#include "support/run.hpp"

namespace garst::test {
namespace {

using nlohmann::json;

std::string scenario_file(const TempDir& dir, const ScenarioSpec& spec, const std::string& name) {
  return dir.write(name, io::scenario_to_json(spec).dump() + "\n");
}

// The fires a solution's schedule serves, per UAV in order: what executing the plan puts out.
json served_routes(const json& solution, std::size_t uavs) {
  json routes = json::array();
  for (std::size_t i = 0; i < uavs; ++i) routes.push_back(json::array());
  for (const json& task : solution["schedule"])
    if (task["feasible"].get<bool>())
      routes[task["uav"].get<std::size_t>()].push_back(task["fire"]);
  return routes;
}

TEST(CliSimulate, WithNoEventSimulateExecutesSolvesPlan) {
  const TempDir dir;
  DynamicOptions o;
  o.base.fires = 8;
  o.base.uavs = 3;
  o.base.spread_rate = 0.09;  // a fire or two out of reach: solve's routes then hold skips
  o.late_share = 0;
  const std::string small = scenario_file(dir, dynamic_scenario(o, 11), "small.json");
  const std::string paper = source_path("data/paper-n15.json");
  for (const char* solver : {"memetic", "greedy", "garst", "cbba", "random", "exact"}) {
    for (const std::string& scenario : {small, paper}) {
      if (std::string(solver) == "exact" && scenario == paper) continue;  // small n only
      SCOPED_TRACE(std::string(solver) + " on " + scenario);
      const std::string common = scenario + " --solver " + solver + " --seed 7 ";
      const CliRun solve = garst("solve " + common + "-o plan.json", dir);
      ASSERT_EQ(solve.status, 0) << solve.err;
      const CliRun sim = garst("simulate " + common + "--no-clairvoyant -o mission.json", dir);
      ASSERT_EQ(sim.status, 0) << sim.err;
      const json plan = json::parse(read_text(dir / "plan.json"));
      const json mission = json::parse(read_text(dir / "mission.json"));
      EXPECT_EQ(mission["routes"], served_routes(plan, plan["routes"].size()));
      EXPECT_EQ(mission["metrics"]["infeasible"], plan["metrics"]["infeasible"]);
      EXPECT_NEAR(mission["metrics"]["total_quench_time_s"].get<double>(),
                  plan["metrics"]["total_quench_time_s"].get<double>(), 1e-9);
      EXPECT_EQ(mission["replans"].size(), 1u);
    }
  }
}

// A mission file without its lines of processor time, the one field that differs between runs.
std::string without_cpu_times(const std::string& text) {
  std::istringstream lines(text);
  std::string out, line;
  while (std::getline(lines, line))
    if (line.find("\"cpu_s\":") == std::string::npos) out += line + "\n";
  return out;
}

TEST(CliSimulate, SameSeedSameMissionForAnyThreadCount) {
  const TempDir dir;
  DynamicOptions o;
  o.base.fires = 150;  // memetic runs on several threads from 100 fires ...
  o.base.uavs = 12;
  o.base.width = o.base.height = 4000;
  o.late_share = 0.03;
  o.appear_until = 80;  // ... so every event comes early, while at least 100 fires burn
  o.loss_probability = 1;
  o.loss_until = 80;
  const std::string s = scenario_file(dir, dynamic_scenario(o, 5), "s.json");
  // A bound on memetic's children keeps the two runs to seconds (200 plan evaluations per re-plan
  // over a longer mission made them 100 s, and 24 min under the sanitizers): what is checked is
  // that the thread count changes nothing, which the children's parallel search shows at any
  // budget.
  const std::string common = "simulate " + s +
                             " --seed 3 --replan-evaluations 100 --option max_iterations=50"
                             " --option initial=4 ";
  const CliRun one = garst(common + "--threads 1 -o one.json", dir);
  ASSERT_EQ(one.status, 0) << one.err;
  const CliRun two = garst(common + "--threads 2 -o two.json", dir);
  ASSERT_EQ(two.status, 0) << two.err;
  const std::string a = read_text(dir / "one.json"), b = read_text(dir / "two.json");
  int threaded_replans = 0;
  const json mission = json::parse(a);
  for (const json& replan : mission["replans"])
    threaded_replans += replan["planned_fires"].get<int>() >= 100;
  ASSERT_GE(threaded_replans, 4);      // the start and at least three events ran on two threads
  EXPECT_NE(without_cpu_times(a), a);  // the lines left out are there
  EXPECT_EQ(without_cpu_times(a), without_cpu_times(b));
}

// A re-plan the clock cuts short uses the best plan so far and says so; the mission still
// ends with every task accounted for. (A 1 µs budget cuts every memetic plan at 60 fires.)
TEST(CliSimulate, AReplanCutByTheClockSaysSo) {
  const TempDir dir;
  DynamicOptions o;
  o.base.fires = 60;
  o.base.uavs = 6;
  o.late_share = 0.2;
  o.appear_until = 600;
  const std::string s = scenario_file(dir, dynamic_scenario(o, 7), "s.json");
  const CliRun r =
      garst("simulate " + s + " --replan-time-limit 0.000001 --no-clairvoyant -o m.json", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json doc = json::parse(read_text(dir / "m.json"));
  ASSERT_GT(doc["replans"].size(), 1u);
  for (const auto& replan : doc["replans"]) EXPECT_TRUE(replan["budget_cut"]) << replan.dump();
  int out = 0;
  for (const auto& status : doc["fire_status"]) out += status == "out";
  ASSERT_EQ(doc["fire_status"].size(), 60u);
  EXPECT_EQ(out + doc["metrics"]["infeasible"].get<int>(), 60);
}

// ---- garst replan ----

// Five UAVs, six fires. At t = 100: UAV 0 quenches fire 1 until 130, UAV 1 flies to fire 2,
// UAV 2 is lost, UAV 3 is released at 150, UAV 4 is idle. Fires 0 and 2 burn; 3 is out, 4 not
// yet reported, 5 has escaped.
json hand_state() {
  return json::parse(R"({
    "scenario": {"speed": 20, "quench_rate": 20, "spread_rate": 0.07,
      "uavs": [{"x": 0, "y": 0}, {"x": 10, "y": 0, "speed": 30}, {"x": 20, "y": 0},
               {"x": 30, "y": 0, "available_s": 150}, {"x": 40, "y": 0}],
      "fires": [{"x": 100, "y": 100, "area": 50}, {"x": 200, "y": 100, "area": 60},
                {"x": 300, "y": 100, "area": 70}, {"x": 400, "y": 100, "area": 80},
                {"x": 500, "y": 100, "area": 90}, {"x": 600, "y": 100, "area": 100}]},
    "t_s": 100,
    "uavs": [{"status": "quenching", "fire": 1, "until_s": 130},
             {"status": "flying", "x": 50, "y": 60, "fire": 2},
             {"status": "lost"},
             {"status": "idle", "x": 30, "y": 0},
             {"status": "idle", "x": 45, "y": 5}],
    "fires": [{"status": "burning", "area_m2": 210}, {"status": "quenching"},
              {"status": "burning", "area_m2": 320}, {"status": "out"},
              {"status": "unknown"}, {"status": "escaped"}]
  })");
}

TEST(CliReplan, PlansOnlyTheBurningFiresWithTheUavsLeftFromWhenTheyAreFree) {
  const TempDir dir;
  dir.write("state.json", hand_state().dump());
  for (const char* solver : {"greedy", "memetic", "exact"}) {
    SCOPED_TRACE(solver);
    const CliRun r =
        garst(std::string("replan state.json --solver ") + solver + " -o plan.json", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const json plan = json::parse(read_text(dir / "plan.json"));
    ASSERT_EQ(plan["routes"].size(), 5u);  // mission indices: one route per mission UAV
    EXPECT_TRUE(plan["routes"][2].empty()) << "the lost UAV got a route";
    std::multiset<int> planned;
    for (const json& route : plan["routes"])
      for (const json& f : route) planned.insert(f.get<int>());
    // Both burning fires (and nothing else) are planned: 4 UAVs for 2 fires well in reach.
    EXPECT_EQ(planned, (std::multiset<int>{0, 2}));
    EXPECT_EQ(plan["metrics"]["infeasible"], 0);
    for (const json& t : plan["schedule"]) {
      const int uav = t["uav"].get<int>(), fire = t["fire"].get<int>();
      EXPECT_TRUE(uav != 2 && uav >= 0 && uav < 5) << uav;
      EXPECT_TRUE(fire == 0 || fire == 2) << fire;
      const double start = t["start_s"].get<double>();
      EXPECT_GE(start, 100.0);
      // Fire f is at (100 + 100·f, 100).
      const double fx = 100 + 100.0 * fire, fy = 100;
      double earliest = 100;
      if (uav == 0) earliest = 130 + std::hypot(fx - 200, fy - 100) / 20;  // after its quench
      if (uav == 1) earliest = 100 + std::hypot(fx - 50, fy - 60) / 30;    // from where it is
      if (uav == 3) earliest = 150 + std::hypot(fx - 30, fy) / 20;         // once released
      if (uav == 4) earliest = 100 + std::hypot(fx - 45, fy - 5) / 20;
      EXPECT_GE(start, earliest - 1e-9) << "uav " << uav << ", fire " << fire;
    }
  }
}

struct BadState {
  const char* what;
  json::json_pointer field;
  json value;
  std::string message;  // after "error: state.json: "
};

TEST(CliReplan, BadStateFilesAreRefusedInOneLineNamingFieldAndValue) {
  const TempDir dir;
  const std::vector<BadState> cases = {
      {"quenching a fire that is out", json::json_pointer("/fires/1/status"), "out",
       "uavs[0].fire is fire 1, which is out, not quenching"},
      {"flying to a fire out of range", json::json_pointer("/uavs/1/fire"), 9,
       "uavs[1].fire must be a fire index in [0, 6) (got 9)"},
      {"negative time", json::json_pointer("/t_s"), -5,
       "t_s must be a time in [0, 1e9] s (got -5)"},
      {"unknown status", json::json_pointer("/uavs/2/status"), "hovering",
       "uavs[2].status must be one of flying, idle, lost, quenching, refilling (got \"hovering\")"},
      {"lost before released", json::json_pointer("/scenario/uavs/3/lost_s"), 120,
       "scenario.uavs[3].lost_s must be after available_s = 150 (got 120)"},
      {"burning without area", json::json_pointer("/fires/0/area_m2"), nullptr,
       "fires[0].area_m2 is missing"},
  };
  for (const BadState& c : cases) {
    SCOPED_TRACE(c.what);
    json doc = hand_state();
    if (c.value.is_null())
      doc.at(c.field.parent_pointer()).erase(c.field.back());
    else
      doc[c.field] = c.value;
    dir.write("state.json", doc.dump());
    const CliRun r = garst("replan state.json -o plan.json", dir);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "error: state.json: " + c.message + "\n");
    EXPECT_FALSE(std::filesystem::exists(dir / "plan.json"));
  }
  // JSON has no literal for infinity; a number too large for a double is refused as it is read.
  std::string text = hand_state().dump();
  text.replace(text.find("\"t_s\":100"), 9, "\"t_s\":1e999");
  dir.write("state.json", text);
  const CliRun r = garst("replan state.json -o plan.json", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: state.json: not valid JSON: number overflow parsing '1e999'\n");
}

}  // namespace
}  // namespace garst::test
