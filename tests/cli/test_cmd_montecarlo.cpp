// `garst montecarlo --json` and `garst calibrate` end to end.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/run.hpp"

namespace garst::test {
namespace {

using nlohmann::json;

TEST(CliMonteCarlo, JsonHasTheDocumentedFields) {
  const TempDir dir;
  const CliRun r = garst(
      "montecarlo --fires 6,8 --uavs 3 --runs 3 --solver garst --seed 4 --threads 2 -q --json "
      "mc.json",
      dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Table II"), std::string::npos);
  const json doc = json::parse(read_text(dir / "mc.json"));
  ASSERT_EQ(doc["rows"].size(), 2u);
  EXPECT_EQ(doc["rows"][0]["fires"], 6);
  EXPECT_EQ(doc["rows"][1]["fires"], 8);
  for (const auto& row : doc["rows"]) {
    for (const char* key : {"fires", "uavs", "runs", "success_rate", "mean_completion_min",
                            "mean_quench_min", "mean_fer"})
      EXPECT_TRUE(row.contains(key)) << key;
    EXPECT_EQ(row["uavs"], 3);
    EXPECT_EQ(row["runs"], 3);
    EXPECT_TRUE(row.contains("table1"));  // garst reports its populations
  }
  ASSERT_EQ(doc["runs"].size(), 6u);
  double quench_s = 0;
  for (const auto& run : doc["runs"]) {
    for (const char* key :
         {"fires", "run", "layout_seed", "scenario_seed", "solver_seed", "metrics"})
      EXPECT_TRUE(run.contains(key)) << key;
    if (run["fires"] == 6) quench_s += run["metrics"]["total_quench_time_s"].get<double>();
  }
  EXPECT_NEAR(doc["rows"][0]["mean_quench_min"].get<double>(), quench_s / 3 / 60, 1e-9);
}

TEST(CliMonteCarlo, ThreadsDoNotChangeTheJson) {
  const TempDir dir;
  const std::string common = "montecarlo --fires 7 --uavs 2 --runs 4 --seed 3 -q ";
  ASSERT_EQ(garst(common + "--threads 1 --json a.json", dir).status, 0);
  ASSERT_EQ(garst(common + "--threads 2 --json b.json", dir).status, 0);
  EXPECT_EQ(read_text(dir / "a.json"), read_text(dir / "b.json"));
}

TEST(CliCalibrate, PrintsEveryPointAndTheBest) {
  const TempDir dir;
  const CliRun r = garst(
      "calibrate --from 0.05 --to 0.07 --step 0.01 --fires 15 --runs 2 --solver greedy --json "
      "c.json",
      dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("best phi_s"), std::string::npos) << r.out;
  const json doc = json::parse(read_text(dir / "c.json"));
  ASSERT_EQ(doc["points"].size(), 3u);
  EXPECT_EQ(doc["points"][1]["spread_rate"], 0.06);
  double best = 1e300;
  for (const auto& p : doc["points"]) best = std::min(best, p["score"].get<double>());
  bool found = false;
  for (const auto& p : doc["points"])
    found = found || (p["score"] == best && p["spread_rate"] == doc["best_spread_rate"]);
  EXPECT_TRUE(found);
  EXPECT_EQ(garst("calibrate --from 0.1 --to 0.05", dir).status, 2);
}

}  // namespace
}  // namespace garst::test
