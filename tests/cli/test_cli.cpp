// The command line end to end, as a user runs it: exit statuses, messages, files.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "garst/solvers/solver.hpp"
#include "support/run.hpp"

namespace garst::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

TEST(Cli, VersionAndHelp) {
  const CliRun v = garst("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_NE(v.out.find("garst "), std::string::npos);
  for (const char* cmd : {"generate", "solve", "evaluate", "plot", "compare", "montecarlo",
                          "calibrate", "import-firms"}) {
    const CliRun h = garst(std::string(cmd) + " --help");
    EXPECT_EQ(h.status, 0) << cmd;
    EXPECT_NE(h.out.find("Usage"), std::string::npos) << cmd;
  }
}

TEST(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(garst("").status, 2);
  EXPECT_EQ(garst("frobnicate").status, 2);
  EXPECT_EQ(garst("generate --fires 0 --uavs 5").status, 2);
  const CliRun r =
      garst("solve " + source_path("data/paper-n15.json") + " --solver nope -o /dev/null");
  EXPECT_EQ(r.status, 2);
  // The message lists every solver; their order in the list is no contract.
  const std::string head = "error: unknown solver \"nope\" (one of ", tail = ")\n";
  ASSERT_TRUE(r.err.starts_with(head) && r.err.ends_with(tail)) << r.err;
  std::vector<std::string> listed;
  std::istringstream names(r.err.substr(head.size(), r.err.size() - head.size() - tail.size()));
  for (std::string name; std::getline(names >> std::ws, name, ',');) listed.push_back(name);
  std::sort(listed.begin(), listed.end());
  const std::vector<std::string> all = {"cbba", "exact", "garst", "greedy", "memetic", "random"};
  EXPECT_EQ(listed, all) << r.err;
  // κ is bounded so that J stays finite (1e308 would make J = inf, written as JSON null).
  const CliRun k =
      garst("solve " + source_path("data/paper-n15.json") + " --kappa 1e13 -o /dev/null");
  EXPECT_EQ(k.status, 2);
  EXPECT_EQ(std::count(k.err.begin(), k.err.end(), '\n'), 1) << k.err;
  EXPECT_NE(k.err.find("--kappa"), std::string::npos) << k.err;
}

TEST(Cli, GenerateIsDeterministicAndValid) {
  const TempDir dir;
  ASSERT_EQ(garst("generate --fires 12 --uavs 3 --seed 9 -o a.json", dir).status, 0);
  ASSERT_EQ(garst("generate --fires 12 --uavs 3 --seed 9 -o b.json", dir).status, 0);
  ASSERT_EQ(garst("generate --fires 12 --uavs 3 --seed 10 -o c.json", dir).status, 0);
  EXPECT_EQ(read_text(dir / "a.json"), read_text(dir / "b.json"));
  EXPECT_NE(read_text(dir / "a.json"), read_text(dir / "c.json"));
  const json s = json::parse(read_text(dir / "a.json"));
  ASSERT_EQ(s["fires"].size(), 12u);
  ASSERT_EQ(s["uavs"].size(), 3u);
  EXPECT_EQ(s["spread_rate"], 0.07);
  for (const auto& f : s["fires"]) {
    EXPECT_GE(f["radius"].get<double>(), 5);
    EXPECT_LE(f["radius"].get<double>(), 15);
    EXPECT_GE(f["x"].get<double>(), 0);
    EXPECT_LE(f["x"].get<double>(), 1000);
  }
}

// For every solver: solve writes a solution whose routes `evaluate` scores to the same metrics,
// and the same seed gives the same file but for the timing.
class CliSolver : public ::testing::TestWithParam<std::string> {};

TEST_P(CliSolver, EvaluateReproducesSolveAndSeedIsDeterministic) {
  const TempDir dir;
  ASSERT_EQ(garst("generate --fires 10 --uavs 3 --seed 4 -o s.json", dir).status, 0);
  const std::string solve = "solve s.json --time-limit 20 --seed 3 --solver " + GetParam();
  const CliRun first = garst(solve + " -o a.json", dir);
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_NE(first.out.find("UAV uav-0:"), std::string::npos);  // the scenario's ids
  ASSERT_EQ(garst(solve + " -o b.json", dir).status, 0);

  json a = json::parse(read_text(dir / "a.json")), b = json::parse(read_text(dir / "b.json"));
  for (json* doc : {&a, &b})
    for (const char* measured : {"runtime_s", "timing"}) doc->erase(measured);
  for (json* doc : {&a, &b})
    if (doc->contains("info")) (*doc)["info"].erase("runtime_s");
  EXPECT_EQ(a, b);

  const CliRun e = garst("evaluate s.json a.json", dir);
  ASSERT_EQ(e.status, 0) << e.err;
  EXPECT_EQ(json::parse(e.out), a["metrics"]);
}

// Each case is named after its solver, e.g. AllSolvers/CliSolver.<test>/memetic.
INSTANTIATE_TEST_SUITE_P(AllSolvers, CliSolver, ::testing::ValuesIn(solver_names()),
                         [](const ::testing::TestParamInfo<std::string>& c) { return c.param; });

// The solution names every UAV and fire by the id of tests/data/tiny-scenario.json (UAVs
// "alpha" and 2, fires "f0" and two without an id), beside the indices.
TEST(Cli, SolutionAndScheduleCarryTheScenarioIds) {
  const std::vector<std::string> uav_id = {"alpha", "2"}, fire_id = {"f0", "fire-1", "fire-2"};
  const TempDir dir;
  const std::string scenario = source_path("tests/data/tiny-scenario.json");
  ASSERT_EQ(garst("solve " + scenario + " --solver greedy -q -o a.json", dir).status, 0);
  const json a = json::parse(read_text(dir / "a.json"));
  ASSERT_EQ(a["routes"].size(), 2u);
  EXPECT_EQ(a["uav_ids"], json(uav_id));
  ASSERT_EQ(a["route_fire_ids"].size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_EQ(a["route_fire_ids"][i].size(), a["routes"][i].size()) << i;
    for (std::size_t k = 0; k < a["routes"][i].size(); ++k)
      EXPECT_EQ(a["route_fire_ids"][i][k], fire_id[a["routes"][i][k].get<int>()]) << i << " " << k;
  }
  ASSERT_FALSE(a["schedule"].empty());
  for (const json& task : a["schedule"]) {
    EXPECT_EQ(task["uav_id"], uav_id[task["uav"].get<int>()]);
    EXPECT_EQ(task["fire_id"], fire_id[task["fire"].get<int>()]);
  }
  const CliRun e = garst("evaluate " + scenario + " a.json --schedule", dir);
  ASSERT_EQ(e.status, 0) << e.err;
  EXPECT_EQ(json::parse(e.out)["schedule"], a["schedule"]);
}

// A control character the user typed (a newline in a file name, an escape in a solver name)
// must not break the one-line error: it is shown as \xNN.
TEST(Cli, ControlCharactersInArgumentsStayOnOneLine) {
  const CliRun file = garst("solve 'we\nird.json'");
  EXPECT_EQ(file.status, 2);
  EXPECT_EQ(file.err, "error: we\\x0aird.json: cannot open file\n");
  const CliRun solver = garst("solve " + source_path("data/paper-n15.json") +
                              " --solver \"$(printf 'a\\033b')\" -o /dev/null");
  EXPECT_EQ(solver.status, 2);
  EXPECT_EQ(solver.err.rfind("error: unknown solver \"a\\x1bb\" (one of ", 0), 0u) << solver.err;
  EXPECT_EQ(std::count(solver.err.begin(), solver.err.end(), '\n'), 1);
}

TEST(Cli, BadInputsGiveOneLineErrorAndExitTwo) {
  const TempDir dir;
  ASSERT_EQ(garst("generate --fires 3 --uavs 2 --seed 1 -o s.json", dir).status, 0);
  struct Case {
    std::string file, content, message;
  };
  const std::vector<Case> cases = {
      {"twice.json", R"({"routes": [[0, 1, 0], []]})",
       "error: twice.json: routes[0][2] names fire 0 twice in one route"},
      {"unknown.json", R"({"routes": [[0, 7], []]})",
       "error: unknown.json: routes[0][1] must be a fire index in [0, 3) (got 7)"},
      {"frac.json", R"({"routes": [[0.5], []]})",
       "error: frac.json: routes[0][0] must be an integer, a fire index in [0, 3) (got 0.5)"},
      {"count.json", R"({"routes": [[0]]})",
       "error: count.json: routes must have one list per UAV (2), got 1"},
      {"missing.json", R"({"rutes": []})", "error: missing.json: routes is missing"},
      {"truncated.json", R"({"routes": [[0, )",
       "error: truncated.json: not valid JSON: parse error at line 1, column 17: "
       "syntax error while parsing value - unexpected end of input; expected '[', '{', or a "
       "literal"},
  };
  for (const Case& c : cases) {
    write_text(dir / c.file, c.content);
    const CliRun r = garst("evaluate s.json " + c.file, dir);
    EXPECT_EQ(r.status, 2) << c.file;
    EXPECT_EQ(r.err, c.message + "\n") << c.file;
    EXPECT_TRUE(r.out.empty()) << c.file;
  }
  const CliRun nofile = garst("evaluate s.json nothere.json", dir);
  EXPECT_EQ(nofile.status, 2);
  EXPECT_EQ(nofile.err, "error: nothere.json: cannot open file\n");
}

TEST(Cli, BadScenarioWritesNoOutput) {
  const TempDir dir;
  write_text(dir / "s.json", R"({"speed": 20, "quench_rate": 20, "spread_rate": 0.07,
    "uavs": [{"x": 0, "y": 0}], "fires": [{"x": 1, "y": 1, "radius": -2}]})");
  const CliRun r = garst("solve s.json --solver greedy -o out.json", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: s.json: fires[0].radius must be > 0 (got -2)\n");
  EXPECT_FALSE(fs::exists(dir / "out.json"));
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST(Cli, GarbageNeverCrashes) {
  const TempDir dir;
  std::string binary;
  for (int i = 0; i < 4096; ++i) binary += static_cast<char>((i * 7919) % 256);
  const std::vector<std::string> inputs = {
      "",
      "null",
      "[]",
      "{}",
      "\"x\"",
      "1e999",
      binary,
      R"({"speed": 20, "quench_rate": 20, "spread_rate": 0.07, "uavs": [[]], "fires": []})",
      R"({"speed": 20, "quench_rate": 20, "spread_rate": 0.07, "uavs": "x", "fires": {}})"};
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    write_text(dir / "s.json", inputs[k]);
    const CliRun r = garst("solve s.json --solver greedy -o out.json", dir);
    EXPECT_EQ(r.status, 2) << k << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << k << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir / "out.json"));
  }
}

}  // namespace
}  // namespace garst::test
