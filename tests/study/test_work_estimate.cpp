// The up-front estimate of a study's time (docs/limits.md#studies-that-cannot-finish): a day
// warns, a year refuses, a time limit caps a run, and the wording of durations.
#include <gtest/gtest.h>

#include "garst/study/work_estimate.hpp"
#include "garst/util/error.hpp"

namespace garst {
namespace {

TEST(WorkEstimate, DurationsReadInTheLargestUnitThatFitsTwice) {
  EXPECT_EQ(duration_text(59.2), "60 s");
  EXPECT_EQ(duration_text(150), "2.5 minutes");
  EXPECT_EQ(duration_text(5 * 3600), "5.0 hours");
  EXPECT_EQ(duration_text(88 * 86400.0), "88 days");
  EXPECT_EQ(duration_text(3.1 * 365 * 86400), "3.1 years");
}

TEST(WorkEstimate, ADayWarnsAYearRefusesAndBothSpreadOverTheThreads) {
  const StudyWork hour{3600, 1};
  EXPECT_FALSE(check_study_work(hour, "montecarlo: 10 runs", "--runs"));
  const StudyWork days{88 * 86400.0, 1};
  EXPECT_EQ(*check_study_work(days, "montecarlo: 10 runs", "--runs"),
            "warning: montecarlo: 10 runs would take about 88 days on 1 thread (a rough estimate "
            "from the runs' sizes, docs/limits.md)");
  // The same work on 88 threads is a day's: no warning.
  EXPECT_FALSE(check_study_work(StudyWork{88 * 86400.0, 88}, "montecarlo: 10 runs", "--runs"));
  const StudyWork years{2 * 365 * 86400.0, 1};
  try {
    check_study_work(years, "compare: 4 runs", "--instances");
    FAIL() << "not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--instances: compare: 4 runs would take about 2.0 years on 1 thread (a rough "
              "estimate from the runs' sizes, docs/limits.md); studies estimated beyond a year "
              "are refused: use fewer runs, fewer fires or more processes, or a --time-limit");
  }
  EXPECT_FALSE(check_study_work(StudyWork{2 * 365 * 86400.0, 1000}, "compare: 4 runs", "-"));
}

TEST(WorkEstimate, ARunGrowsWithItsTablesAndATimeLimitCapsItsSolve) {
  // greedy works on the tables, so ten times the fires and UAVs is a hundred times the run:
  // n·(n + m).
  const double small = estimated_run_seconds("greedy", 1000, 10, std::nullopt);
  const double large = estimated_run_seconds("greedy", 10000, 100, std::nullopt);
  EXPECT_NEAR(large / small, (10000.0 * 10100) / (1000.0 * 1010), 1e-9);
  // garst scores a fixed number of plans, each linear in n: less than the tables' growth.
  EXPECT_LT(estimated_run_seconds("garst", 10000, 100, std::nullopt) /
                estimated_run_seconds("garst", 1000, 10, std::nullopt),
            large / small);
  // A time limit caps the solve, not the building of the scenario.
  const double build = estimated_run_seconds("exact", 10000, 100, std::nullopt);  // no figure
  EXPECT_GT(build, 0);
  EXPECT_DOUBLE_EQ(estimated_run_seconds("memetic", 10000, 100, 2.0), build + 2.0);
  EXPECT_LT(estimated_run_seconds("greedy", 10000, 100, std::nullopt),
            estimated_run_seconds("memetic", 10000, 100, std::nullopt));
}

}  // namespace
}  // namespace garst
