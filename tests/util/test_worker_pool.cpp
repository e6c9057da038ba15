// WorkerPool: every index runs exactly once per run, on a valid worker, for many runs in a row
// (the persistent threads must neither miss nor repeat a batch); exceptions reach the caller;
// the pool stays usable afterwards.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "garst/util/worker_pool.hpp"

namespace garst {
namespace {

TEST(WorkerPool, EveryIndexOnceOnAValidWorkerOverManyRuns) {
  for (const int workers : {1, 2, 3}) {
    WorkerPool pool(workers);
    EXPECT_EQ(pool.size(), workers);
    // Sizes 0..9 repeated: the tiny batches are where a lost or doubled wake-up shows.
    for (int run = 0; run < 300; ++run) {
      const int count = run % 10;
      std::vector<std::atomic<int>> calls(count);
      std::atomic<bool> bad_worker{false};
      pool.run(count, [&](int worker, int index) {
        if (worker < 0 || worker >= workers) bad_worker = true;
        ++calls[index];
      });
      for (int i = 0; i < count; ++i)
        ASSERT_EQ(calls[i].load(), 1) << "run " << run << " index " << i;
      ASSERT_FALSE(bad_worker);
    }
  }
}

TEST(WorkerPool, HelpersReallyWork) {
  // Task 0 waits until another task has run on a different worker: with two workers and
  // dynamic hand-out this must end (a pool that ran everything on the caller would hang, so
  // the wait is bounded, 10 s, and the test fails instead).
  WorkerPool pool(2);
  std::atomic<bool> other_ran{false};
  std::set<int> workers_seen;
  std::mutex seen_mutex;
  pool.run(2, [&](int worker, int index) {
    {
      const std::lock_guard lock(seen_mutex);
      workers_seen.insert(worker);
    }
    if (index == 1) other_ran = true;
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (index == 0 && !other_ran && std::chrono::steady_clock::now() < give_up)
      std::this_thread::yield();
  });
  EXPECT_TRUE(other_ran);
  EXPECT_EQ(workers_seen, (std::set<int>{0, 1}));
}

TEST(WorkerPool, ExceptionReachesTheCallerAndThePoolStaysUsable) {
  WorkerPool pool(2);
  EXPECT_THROW(pool.run(8,
                        [](int, int index) {
                          if (index == 3) throw std::runtime_error("task failed");
                        }),
               std::runtime_error);
  std::atomic<int> sum{0};
  pool.run(5, [&](int, int index) { sum += index; });
  EXPECT_EQ(sum.load(), 0 + 1 + 2 + 3 + 4);
}

}  // namespace
}  // namespace garst
