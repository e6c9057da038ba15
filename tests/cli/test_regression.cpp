// Fixed-seed regressions of the GAs through the CLI: the paper's GA (garst) on a bundled scenario
// and the default solver (memetic) on a small one written out here. On top of the property and
// oracle tests: each pins one run, so that an unintended change to the solver, the random stream
// or the evaluator shows up; update the figures only on purpose.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "garst/io/scenario_io.hpp"
#include "garst/schedule/evaluator.hpp"
#include "solvers/brute_force.hpp"
#include "support/run.hpp"

namespace garst::test {
namespace {

TEST(Regression, GarstOnBundledPaperN25Seed1) {
  const TempDir dir;
  const CliRun r = garst("solve " + source_path("data/paper-n25.json") +
                             " --solver garst --seed 1 -q -o sol.json",
                         dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto sol = nlohmann::json::parse(read_text(dir / "sol.json"));
  const std::vector<std::vector<int>> routes = {{21, 5, 0, 24, 19, 7},
                                                {4, 18, 20, 22},
                                                {8, 17, 10, 2, 23},
                                                {14, 1, 15, 3, 16},
                                                {12, 11, 6, 9, 13}};
  EXPECT_EQ(sol["routes"].get<std::vector<std::vector<int>>>(), routes);
  EXPECT_EQ(sol["metrics"]["infeasible"], 0);
  EXPECT_NEAR(sol["metrics"]["total_quench_time_s"].get<double>(), 1897.3385100231708, 1e-9);
  EXPECT_EQ(sol["history"].size(), 51u);
}

// 9 fires and 3 UAVs on 3 km × 3 km with fast fires (0.12 m/s): no plan serves them all (the
// optimum leaves 2 unserved, greedy leaves 3), so the pin covers the lexicographic objective.
// Drawn once by `garst generate --fires 9 --uavs 3 --seed 5 --width 3000 --height 3000
// --spread-rate 0.12` and rounded; written here so that a change of the generator leaves it.
constexpr const char* kMemeticScenario = R"({"name": "memetic-pin",
  "area": {"width": 3000, "height": 3000}, "speed": 20, "quench_rate": 20, "spread_rate": 0.12,
  "uavs": [{"x": 364.9, "y": 1632.7}, {"x": 2449.5, "y": 2039.7}, {"x": 1046.9, "y": 2293.2}],
  "fires": [
    {"x": 865.2, "y": 1806.2, "radius": 11.5}, {"x": 2464.7, "y": 1550.1, "radius": 12.85},
    {"x": 1511.7, "y": 2426.0, "radius": 8.63}, {"x": 1142.8, "y": 2995.6, "radius": 7.51},
    {"x": 1061.7, "y": 2220.9, "radius": 10.64}, {"x": 2615.6, "y": 2042.2, "radius": 13.25},
    {"x": 1442.4, "y": 2159.9, "radius": 8.34}, {"x": 1333.5, "y": 171.4, "radius": 13.94},
    {"x": 1842.0, "y": 2596.4, "radius": 6.76}]})";

// No --solver: this also pins memetic as the default solver (README).
TEST(Regression, DefaultSolverMemeticOnNineFiresSeed1) {
  const TempDir dir;
  const std::string scenario = dir.write("s.json", kMemeticScenario);
  const CliRun r = garst("solve s.json --seed 1 -q -o sol.json", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto sol = nlohmann::json::parse(read_text(dir / "sol.json"));
  EXPECT_EQ(sol["solver"], "memetic");
  EXPECT_EQ(sol["routes"].get<Routes>(), (Routes{{0, 6}, {5, 1}, {4, 2, 8}}));  // 3 and 7 unserved
  const int unserved = sol["metrics"]["infeasible"].get<int>();
  const Objective memetic{unserved * kPriorityUnit, unserved,
                          sol["metrics"]["total_quench_time_s"].get<double>()};
  EXPECT_EQ(memetic.infeasible, 2);
  EXPECT_NEAR(memetic.total_quench, 942.3460297595693, 1e-9);

  // The independent oracle: the brute-force optimum over every assignment and order.
  const Scenario s(io::read_scenario_file(scenario));
  const Objective optimum = testing::brute_force_optimum(s);
  EXPECT_EQ(optimum.infeasible, 2);
  EXPECT_TRUE(testing::same_objective(memetic, optimum))
      << "optimum: " << optimum.infeasible << " unserved, " << optimum.total_quench << " s";
}

}  // namespace
}  // namespace garst::test
