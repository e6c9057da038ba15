// Fixed-seed regression of the paper's GA on a bundled scenario, end to end through the CLI.
// On top of the property and oracle tests: it pins one run so that an unintended change to the
// GA, the generator-independent random stream or the evaluator shows up.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/run.hpp"

namespace garst::test {
namespace {

TEST(Regression, GarstOnBundledPaperN25Seed1) {
  const TempDir dir;
  const CliRun r = garst("solve " + source_path("data/paper-n25.json") + " --solver garst --seed 1 -q -o sol.json", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto sol = nlohmann::json::parse(read_text(dir / "sol.json"));
  const std::vector<std::vector<int>> routes = {
      {21, 5, 0, 24, 19, 7}, {4, 18, 20, 22}, {8, 17, 10, 2, 23}, {14, 1, 15, 3, 16}, {12, 11, 6, 9, 13}};
  EXPECT_EQ(sol["routes"].get<std::vector<std::vector<int>>>(), routes);
  EXPECT_EQ(sol["metrics"]["infeasible"], 0);
  EXPECT_NEAR(sol["metrics"]["total_quench_time_s"].get<double>(), 1897.3385100231708, 1e-9);
  EXPECT_EQ(sol["history"].size(), 51u);
}

}  // namespace
}  // namespace garst::test
