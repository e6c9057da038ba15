// `garst solve --time-limit S` bounds the whole command, reading and building the scenario
// included (docs/cli.md#time-limit): the solution's "timing" shows the reading counted and the
// solver given only what remained.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/run.hpp"

namespace garst::test {
namespace {

using nlohmann::json;

TEST(SolveTimeLimit, TheReadingIsCountedInTheLimit) {
  const TempDir dir;
  ASSERT_EQ(garst("generate --fires 200 --uavs 5 --seed 4 -o s.json", dir).status, 0);
  // A budget of a nanosecond is spent before the solver starts: reading a file takes longer.
  const CliRun r = garst("solve s.json -q --solver garst --time-limit 1e-9 -o sol.json", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json sol = json::parse(read_text(dir / "sol.json"));
  const json& timing = sol.at("timing");
  EXPECT_EQ(timing.at("time_limit_s").get<double>(), 1e-9);
  EXPECT_GT(timing.at("setup_s").get<double>(), timing.at("time_limit_s").get<double>());
  EXPECT_EQ(timing.at("solve_s").get<double>(), sol.at("runtime_s").get<double>());
  // So the solver had nothing left: it stopped at its first check of the clock.
  EXPECT_TRUE(sol.at("info").at("stopped_by_time_limit").get<bool>());
}

// Without --time-limit the default budget of docs/solvers.md#default-budget applies (60 s below
// 1 200 fires), marked as the default; --no-time-limit, an evaluation limit and exact take none.
TEST(SolveTimeLimit, WithoutALimitTheDefaultBudgetIsRecorded) {
  const TempDir dir;
  ASSERT_EQ(garst("generate --fires 10 --uavs 2 --seed 4 -o s.json", dir).status, 0);
  ASSERT_EQ(garst("solve s.json -q --solver greedy -o sol.json", dir).status, 0);
  const json timing = json::parse(read_text(dir / "sol.json")).at("timing");
  EXPECT_EQ(timing.at("time_limit_s").get<double>(), 60.0);
  EXPECT_TRUE(timing.at("time_limit_default").get<bool>());
  EXPECT_GE(timing.at("setup_s").get<double>(), 0);
}

TEST(SolveTimeLimit, NoDefaultWithNoTimeLimitAnEvaluationLimitOrExact) {
  const TempDir dir;
  ASSERT_EQ(garst("generate --fires 10 --uavs 2 --seed 4 -o s.json", dir).status, 0);
  for (const char* flags : {"--solver memetic --no-time-limit",
                            "--solver memetic --evaluation-limit 50", "--solver exact"}) {
    const CliRun r = garst(std::string("solve s.json -q -o sol.json ") + flags, dir);
    ASSERT_EQ(r.status, 0) << flags << ": " << r.err;
    const json timing = json::parse(read_text(dir / "sol.json")).at("timing");
    EXPECT_FALSE(timing.contains("time_limit_s")) << flags;
    EXPECT_FALSE(timing.contains("time_limit_default")) << flags;
  }
  // A given limit is the user's, not the default.
  ASSERT_EQ(garst("solve s.json -q --time-limit 30 -o sol.json", dir).status, 0);
  const json timing = json::parse(read_text(dir / "sol.json")).at("timing");
  EXPECT_EQ(timing.at("time_limit_s").get<double>(), 30.0);
  EXPECT_FALSE(timing.contains("time_limit_default"));
  // Both at once is a contradiction: refused before any work.
  const CliRun both = garst("solve s.json -q --time-limit 5 --no-time-limit -o both.json", dir);
  EXPECT_EQ(both.status, 2) << both.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "both.json"));
}

}  // namespace
}  // namespace garst::test
