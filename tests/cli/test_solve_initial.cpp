// `garst solve --initial FILE` and `--evaluation-limit N` end to end: a warm start from an
// optimum keeps it, a bad file is one line and exit status 2, the budget shows in `info`.
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "support/run.hpp"

namespace garst::test {
namespace {

using nlohmann::json;

TEST(SolveInitial, AWarmStartFromTheOptimumIsAtLeastAsGood) {
  const TempDir dir;
  ASSERT_EQ(garst("generate --fires 8 --uavs 3 --seed 2 -o s.json", dir).status, 0);
  ASSERT_EQ(garst("solve s.json -q --solver exact -o opt.json", dir).status, 0);
  const json optimum = json::parse(read_text(dir / "opt.json"))["metrics"];
  for (const std::string solver : {"random", "cbba", "garst", "memetic", "greedy"}) {
    const CliRun r =
        garst("solve s.json -q --solver " + solver + " --initial opt.json -o warm.json", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const json warm = json::parse(read_text(dir / "warm.json"))["metrics"];
    // The exact optimum cannot be beaten: the same number of fires served, the same quench time
    // to rounding.
    EXPECT_EQ(warm["infeasible"], optimum["infeasible"]) << solver;
    EXPECT_NEAR(warm["total_quench_time_s"].get<double>(),
                optimum["total_quench_time_s"].get<double>(),
                1e-9 * optimum["total_quench_time_s"].get<double>())
        << solver;
  }
}

TEST(SolveInitial, AnInitialPlanNamingAnUnknownFireExitsWithTwo) {
  const TempDir dir;
  ASSERT_EQ(garst("generate --fires 8 --uavs 3 --seed 2 -o s.json", dir).status, 0);
  write_text(dir / "bad.json", R"({"routes": [[0, 99], [], []]})");
  const CliRun r = garst("solve s.json -q --initial bad.json -o out.json", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: bad.json: routes[0][1] must be a fire index in [0, 8) (got 99)\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "out.json"));
}

TEST(SolveInitial, TheEvaluationLimitStopsTheRunAndSaysSo) {
  const TempDir dir;
  ASSERT_EQ(garst("generate --fires 20 --uavs 4 --seed 3 -o s.json", dir).status, 0);
  const CliRun r = garst("solve s.json -q --solver random --evaluation-limit 50 -o r.json", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json info = json::parse(read_text(dir / "r.json"))["info"];
  EXPECT_EQ(info["evaluations"], 50);
  EXPECT_EQ(info["stopped_by_evaluation_limit"], true);
  EXPECT_EQ(info["stopped_by_time_limit"], false);
  EXPECT_EQ(garst("solve s.json -q --evaluation-limit -1", dir).status, 2);
}

}  // namespace
}  // namespace garst::test
