// `garst compare` streams its instances (docs/limits.md#studies-and-solvers-at-their-maxima):
// the process's peak memory is that of about one instance, not of all of them.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include "support/run.hpp"

namespace garst::test {
namespace {

TEST(CompareMemory, PeakMemoryIsAboutOneInstanceNotAll) {
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer keeps freed blocks in its quarantine (256 MB by default), so the peak is
  // not the program's: the normal build measures it.
  GTEST_SKIP() << "peak memory is not the program's under AddressSanitizer";
#endif
  // 20 instances of 1 200 fires and 2 UAVs: each holds 8·(1200² + 1200·2) bytes of distances,
  // 11.5 MB; built all at once they would hold 230 MB.
  constexpr double kOneInstanceMb = 8.0 * (1200.0 * 1200 + 1200 * 2) / 1e6;
  constexpr double kAllAtOnceMb = 20 * kOneInstanceMb;
  const CliRun r = garst("compare --instances 20 --fires 1200 --uavs 2 --solvers greedy");
  ASSERT_EQ(r.status, 0) << r.err;
  // The largest child this test waited for (garst itself: the shell execs it), in kB on Linux.
  rusage children{};
  ASSERT_EQ(getrusage(RUSAGE_CHILDREN, &children), 0);
  const double peak_mb = double(children.ru_maxrss) / 1e3;
  // A garst process without a scenario is about 20 MB; half of all-at-once leaves room for a
  // few instances' worth of allocator slack, and fails if even half the instances are held.
  EXPECT_LT(peak_mb, kAllAtOnceMb / 2) << "peak " << peak_mb << " MB";
  EXPECT_GT(peak_mb, kOneInstanceMb);  // the measure sees at least the one instance
}

}  // namespace
}  // namespace garst::test
