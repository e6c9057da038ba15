// Ctrl-C during `garst solve` (docs/cli.md#interrupts): the run stops, the best plan so far is
// written complete and marked "interrupted", and garst exits 130. The plan must be one that
// `garst evaluate` accepts for the scenario.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <thread>

#include <nlohmann/json.hpp>

#include "support/run.hpp"

namespace garst::test {
namespace {

TEST(CliInterrupt, SigintWritesTheBestPlanSoFarAndExits130) {
  const TempDir dir;
  // 600 fires: memetic without a limit runs for minutes, far longer than the wait below.
  ASSERT_EQ(garst("generate --fires 600 --uavs 60 --seed 2 -o big.json", dir).status, 0);
  Process run(garst_command("solve big.json -o plan.json -q"), dir);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_EQ(::kill(run.pid(), SIGINT), 0);
  const CliRun r = run.wait();
  EXPECT_EQ(r.status, 130) << r.err;
  EXPECT_NE(r.err.find("interrupted"), std::string::npos) << r.err;
  ASSERT_TRUE(std::filesystem::exists(dir / "plan.json"));
  const auto plan = nlohmann::json::parse(read_text(dir / "plan.json"));
  EXPECT_EQ(plan["info"]["interrupted"], true);
  EXPECT_EQ(plan["info"]["stopped_by_time_limit"], false);
  EXPECT_EQ(garst("evaluate big.json plan.json", dir).status, 0);
}

}  // namespace
}  // namespace garst::test
