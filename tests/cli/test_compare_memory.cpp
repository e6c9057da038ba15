// `garst compare` streams its instances (docs/limits.md#studies-and-solvers-at-their-maxima):
// the process's peak memory is that of about one instance, not of all of them.
#include <gtest/gtest.h>

#include "support/run.hpp"

namespace garst::test {
namespace {

// GCC says __SANITIZE_ADDRESS__; clang 14 only answers __has_feature(address_sanitizer).
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GARST_TEST_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define GARST_TEST_ASAN 1
#endif

TEST(CompareMemory, PeakMemoryIsAboutOneInstanceNotAll) {
#if defined(GARST_TEST_ASAN)
  // AddressSanitizer keeps freed blocks in its quarantine (256 MB by default), so the peak is
  // not the program's: the normal build measures it.
  GTEST_SKIP() << "peak memory is not the program's under AddressSanitizer";
#endif
  // 20 instances of 1 200 fires and 2 UAVs: each holds 8·(1200² + 1200·2) bytes of distances,
  // 11.5 MB; built all at once they would hold 230 MB.
  constexpr double kOneInstanceMb = 8.0 * (1200.0 * 1200 + 1200 * 2) / 1e6;
  constexpr double kAllAtOnceMb = 20 * kOneInstanceMb;
  // The peak of this run beside that of a one-instance study, each the process's own (wait4):
  // the difference is what the 19 more instances hold, whatever the process costs without them.
  // (Two CI runs side by side once measured 378 MB for the 20-instance run, which takes 31 MB
  // alone; the cause was not found, and the difference does not depend on such an offset.)
  const CliRun one = garst("compare --instances 1 --fires 1200 --uavs 2 --solvers greedy");
  const CliRun r = garst("compare --instances 20 --fires 1200 --uavs 2 --solvers greedy");
  ASSERT_EQ(one.status, 0) << one.err;
  ASSERT_EQ(r.status, 0) << r.err;
  const double peak_mb = double(r.max_rss_kb) / 1e3, one_mb = double(one.max_rss_kb) / 1e3;
  // Half of all-at-once leaves room for a few instances' worth of allocator slack, and fails if
  // even half the instances are held.
  EXPECT_LT(peak_mb - one_mb, kAllAtOnceMb / 2) << "peak " << peak_mb << " MB, one " << one_mb;
  EXPECT_GT(one_mb, kOneInstanceMb);  // the measure sees at least the one instance
}

}  // namespace
}  // namespace garst::test
