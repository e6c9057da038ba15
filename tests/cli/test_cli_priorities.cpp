// Priorities from the command line (docs/model.md#priorities): a bad one is one line and exit 2
// with no output, exact proves the weighted optimum, a plan's files and summary give the unserved
// priority where it is not the count, and a mission carries priorities into its state.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/run.hpp"

namespace garst::test::priorities {  // named: the unity build batches CLI tests together
namespace {

using nlohmann::json;

// tests/schedule/test_priorities.cpp's town-or-two: one UAV serves the town (fire 0) or a and b.
std::string town_or_two(const std::string& town_priority) {
  return R"({"speed": 20, "quench_rate": 20, "spread_rate": 0.07,
    "uavs": [{"x": 0, "y": 0}],
    "fires": [{"x": 1000, "y": 0, "radius": 35, "id": "town", "priority": )" +
         town_priority + R"(},
              {"x": -1000, "y": 0, "radius": 20, "id": "a"},
              {"x": -1000, "y": 20, "radius": 20, "id": "b"}]})";
}

TEST(CliPriorities, ASolutionGivesTheUnservedPriorityWhereItIsNotTheCount) {
  const TempDir dir;
  write_text(dir.path() / "s.json", town_or_two("1.9"));
  const CliRun r = garst("solve s.json --seed 1 -o sol.json", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const json sol = json::parse(read_text(dir.path() / "sol.json"));
  EXPECT_EQ(sol["routes"], json::parse("[[1, 2]]"));
  EXPECT_EQ(sol["metrics"]["infeasible"], 1);
  EXPECT_EQ(sol["metrics"]["unserved_priority"], 1.9);
  EXPECT_NE(r.out.find("unserved priority 1.9 of 3.9"), std::string::npos) << r.out;
  // Worth more than a and b together, the town is taken: 2 unserved of priority 1 each, so the
  // priority is the count and the file says only the count, as every file without priorities.
  write_text(dir.path() / "s.json", town_or_two("2.1"));
  ASSERT_EQ(garst("solve s.json --seed 1 -q -o sol.json", dir.path()).status, 0);
  const json town = json::parse(read_text(dir.path() / "sol.json"));
  EXPECT_EQ(town["routes"], json::parse("[[0]]"));
  EXPECT_FALSE(town["metrics"].contains("unserved_priority"));
  // evaluate reads the same numbers back.
  const CliRun e = garst("evaluate s.json sol.json", dir.path());
  ASSERT_EQ(e.status, 0) << e.err;
  EXPECT_EQ(json::parse(e.out)["infeasible"], 2);
}

TEST(CliPriorities, ABadPriorityIsOneLineExitTwoAndNoOutput) {
  const TempDir dir;
  for (const std::string bad : {"0", "-1", "1e-9", "1e7", "\"high\"", "null"}) {
    write_text(dir.path() / "s.json", town_or_two(bad));
    const CliRun r = garst("solve s.json -q -o sol.json", dir.path());
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("s.json: fires[0].priority"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "sol.json")) << bad;
  }
}

TEST(CliPriorities, ExactProvesTheWeightedOptimum) {
  const TempDir dir;
  // The town at priority 3 outweighs a and b (docs/exact.md#priorities): exact takes it alone,
  // by hand, and on both of its combinations.
  write_text(dir.path() / "s.json", town_or_two("3"));
  for (const std::string combination : {"0", "1"}) {
    const CliRun r =
        garst("solve s.json --solver exact --option combination=" + combination + " -q -o sol.json",
              dir.path());
    ASSERT_EQ(r.status, 0) << r.err;
    const json sol = json::parse(read_text(dir.path() / "sol.json"));
    EXPECT_EQ(sol["routes"], json::parse("[[0]]")) << combination;
    EXPECT_EQ(sol["metrics"]["infeasible"], 2) << combination;
  }
  // A priority of 1 written out is the default: exact proves the optimum.
  write_text(dir.path() / "s.json", town_or_two("1"));
  EXPECT_EQ(garst("solve s.json --solver exact -q -o sol.json", dir.path()).status, 0);
}

TEST(CliPriorities, AMissionCarriesPrioritiesIntoItsMetricsAndState) {
  const TempDir dir;
  ASSERT_EQ(garst("generate --dynamic --fires 8 --uavs 2 --seed 3 -o d.json", dir.path()).status,
            0);
  json d = json::parse(read_text(dir.path() / "d.json"));
  const double priorities[] = {0.5, 2, 3, 1.5};
  for (std::size_t k = 0; k < d["fires"].size(); ++k) d["fires"][k]["priority"] = priorities[k % 4];
  write_text(dir.path() / "d.json", d.dump());
  const CliRun r =
      garst("simulate d.json --replan none -o m.json --state-at 300 --state st.json", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const json m = json::parse(read_text(dir.path() / "m.json"));
  // The unserved priority is the sum over the fires not put out, by hand from their status.
  double unserved = 0;
  int escaped = 0;
  for (std::size_t k = 0; k < m["fire_status"].size(); ++k)
    if (m["fire_status"][k] != "out") unserved += priorities[k % 4], ++escaped;
  ASSERT_GT(escaped, 0);
  EXPECT_EQ(m["metrics"]["infeasible"], escaped);
  EXPECT_NEAR(m["metrics"].value("unserved_priority", static_cast<double>(escaped)), unserved,
              1e-9);
  // The state keeps the priorities; a re-plan from it reads them.
  const json state = json::parse(read_text(dir.path() / "st.json"));
  EXPECT_NE(state.dump().find("\"priority\""), std::string::npos);
  const CliRun re = garst("replan st.json -o plan.json", dir.path());
  EXPECT_EQ(re.status, 0) << re.err;
}

}  // namespace
}  // namespace garst::test::priorities
