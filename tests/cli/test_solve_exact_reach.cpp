// `solve --solver exact` past the sizes its dense tables prove in seconds
// (docs/exact.md#reach-refusals-time-limit): without a time limit it says at once that the proof
// may take minutes, and how to bound it; at 20 fires, or with a limit, or by the integer program
// (built with CBC), it says nothing of the kind. The tables are asked for with combination=1.
// One UAV keeps the 21-fire proof quick: it can serve only a few fires in time, so its sets are
// few.
#include <gtest/gtest.h>

#include <string>

#include "support/run.hpp"

namespace garst::test {
namespace {

constexpr const char* kWarning = "a proof may take many minutes";

TEST(SolveExactReach, PastTwentyFiresWithoutALimitItSaysSoAtOnce) {
  const TempDir dir;
  ASSERT_EQ(garst("generate --fires 21 --uavs 1 --seed 4 -o s21.json", dir).status, 0);
  ASSERT_EQ(garst("generate --fires 20 --uavs 1 --seed 4 -o s20.json", dir).status, 0);
  const std::string tables = " --option combination=1";
  const CliRun big = garst("solve s21.json --solver exact -o a.json" + tables, dir);
  ASSERT_EQ(big.status, 0) << big.err;
  EXPECT_NE(big.err.find(kWarning), std::string::npos) << big.err;
  EXPECT_NE(big.err.find("--time-limit"), std::string::npos) << big.err;
  // -q asks for no progress lines: the heads-up is one of them.
  const CliRun quiet = garst("solve s21.json --solver exact -q -o q.json" + tables, dir);
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find(kWarning), std::string::npos) << quiet.err;
  const CliRun small = garst("solve s20.json --solver exact -o b.json" + tables, dir);
  ASSERT_EQ(small.status, 0) << small.err;
  EXPECT_EQ(small.err.find(kWarning), std::string::npos) << small.err;
  const CliRun bounded =
      garst("solve s21.json --solver exact --time-limit 600 -o c.json" + tables, dir);
  ASSERT_EQ(bounded.status, 0) << bounded.err;
  EXPECT_EQ(bounded.err.find(kWarning), std::string::npos) << bounded.err;
  // combination=2 is the integer program, or exit 2 in a build without CBC.
  const CliRun program =
      garst("solve s21.json --solver exact -o d.json --option combination=2", dir);
  if (program.status == 2) {
    EXPECT_NE(program.err.find("needs a build with COIN-OR CBC"), std::string::npos) << program.err;
  } else {
    ASSERT_EQ(program.status, 0) << program.err;
    EXPECT_EQ(program.err.find(kWarning), std::string::npos) << program.err;
  }
}

}  // namespace
}  // namespace garst::test
