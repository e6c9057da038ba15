// The spread-rate calibration: its score, pooling and grid, checked against hand computations.
#include <gtest/gtest.h>

#include <cmath>

#include "garst/study/calibration.hpp"
#include "garst/util/error.hpp"

namespace garst {
namespace {

MonteCarloRow row(int fires, int runs, double completion, double quench, double fer,
                  double success = 100) {
  MonteCarloRow r;
  r.fires = fires;
  r.uavs = 5;
  r.runs = runs;
  r.success_rate = success;
  r.mean_completion_min = completion;
  r.mean_quench_min = quench;
  r.mean_fer = fer;
  return r;
}

TEST(Calibration, PaperTableScoresZero) {
  std::vector<MonteCarloRow> rows;
  for (const auto& p : paper_table2())
    rows.push_back(row(p.fires, 100, p.mean_completion_min, p.mean_quench_min, p.mean_fer));
  EXPECT_NEAR(table2_score(rows), 0, 1e-12);
}

TEST(Calibration, ScoreIsSumOfSquaredLogRatios) {
  // n = 15 twice the paper's completion (ln 2)² = 0.480453; n = 25 half its FER, (ln ½)² =
  // 0.480453; n = 20 quench ×e, 1. Success differs and is not scored. Total 1.960906.
  const std::vector<MonteCarloRow> rows = {row(15, 100, 2 * 5.18, 13.75, 1.10, 50),
                                           row(20, 100, 9.86, std::exp(1.0) * 29.03, 1.90),
                                           row(25, 100, 15.23, 42.88, 1.95 / 2)};
  EXPECT_NEAR(table2_score(rows), 2 * 0.4804530139 + 1, 1e-9);
}

TEST(Calibration, RowsForOtherNAreIgnoredAndZeroIsInfinite) {
  EXPECT_EQ(table2_score({row(10, 100, 1, 1, 1)}), 0);
  EXPECT_TRUE(std::isinf(table2_score({row(15, 100, 5.18, 0, 1.10)})));
}

TEST(Calibration, PoolingWeighsByRuns) {
  // 1 run at completion 2 and 3 runs at completion 6: (2 + 18) / 4 = 5. Success (0 + 300) / 4 = 75.
  const auto pooled = pool_rows({{row(15, 1, 2, 10, 1, 0)}, {row(15, 3, 6, 10, 2, 100)}});
  ASSERT_EQ(pooled.size(), 1u);
  EXPECT_EQ(pooled[0].runs, 4);
  EXPECT_DOUBLE_EQ(pooled[0].mean_completion_min, 5);
  EXPECT_DOUBLE_EQ(pooled[0].mean_fer, 1.75);
  EXPECT_DOUBLE_EQ(pooled[0].success_rate, 75);
}

TEST(Calibration, GridIncludesBothEndsAndRoundsSteps) {
  const auto grid = spread_rate_grid(0.03, 0.15, 0.01);
  ASSERT_EQ(grid.size(), 13u);
  EXPECT_EQ(grid.front(), 0.03);
  EXPECT_EQ(grid[4], 0.07);
  EXPECT_EQ(grid.back(), 0.15);
  EXPECT_EQ(spread_rate_grid(0.05, 0.05, 0.01).size(), 1u);
  EXPECT_THROW(spread_rate_grid(0.1, 0.05, 0.01), InputError);
}

// A tiny sweep: faster fires grow more before they are reached, so the mean FER rises with φs
// (A(t)/A0 = (1 + sqrt(pi)·φs·t/r0)², increasing in φs for any t > 0), and the best point is the
// lowest score.
TEST(Calibration, SweepPicksLowestScoreAndFerGrowsWithSpread) {
  CalibrationOptions o;
  o.study.fires = {15};
  o.study.runs = 3;
  o.study.solver = "greedy";
  o.spread_rates = {0.03, 0.07, 0.12};
  o.seeds = {1, 2};
  int calls = 0;
  const CalibrationResult r = calibrate_spread_rate(o, [&](const CalibrationPoint&) { ++calls; });
  ASSERT_EQ(r.points.size(), 3u);
  EXPECT_EQ(calls, 3);
  for (const auto& p : r.points) {
    ASSERT_EQ(p.rows.size(), 1u);
    EXPECT_EQ(p.rows[0].runs, 6);
    EXPECT_GE(p.score, r.points[r.best].score);
  }
  EXPECT_LT(r.points[0].rows[0].mean_fer, r.points[1].rows[0].mean_fer);
  EXPECT_LT(r.points[1].rows[0].mean_fer, r.points[2].rows[0].mean_fer);
}

}  // namespace
}  // namespace garst
