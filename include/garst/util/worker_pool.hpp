// A small pool of persistent worker threads for fork-join loops: run(count, task) calls
// task(worker, index) once for every index in [0, count) and returns when all calls are done.
//
// Why persistent: the memetic solver runs thousands of small batches (4 local searches each);
// starting threads per batch cost more than it saved on a busy machine. Why an atomic counter
// (whoever is free takes the next index) rather than index mod threads: the batch then waits
// only for its last task, not for the slowest thread's share of tasks.
//
// The caller's thread is worker 0 and works too; workers 1..size()-1 are the pool's threads.
// `worker` identifies the thread, so a caller can keep per-worker scratch (indexed by worker)
// without locks. Which worker runs which index is up to the scheduler: callers that need
// reproducible results must make each task's result independent of the worker that runs it.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace garst {

class WorkerPool {
 public:
  using Task = std::function<void(int worker, int index)>;

  // `workers` < 1 counts as 1 (no thread is started; run() calls the task inline).
  explicit WorkerPool(int workers);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return static_cast<int>(threads_.size()) + 1; }

  // Not reentrant: one run() at a time, from the thread that owns the pool. The first
  // exception thrown by a task is rethrown here after every worker has stopped.
  void run(int count, const Task& task);

 private:
  void helper_loop(int worker);
  void work(int worker);

  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  const Task* task_ = nullptr;
  int count_ = 0;
  std::atomic<int> next_{0};
  int running_helpers_ = 0;       // helpers not yet done with the current run
  std::uint64_t generation_ = 0;  // one per run(), so a helper never runs a batch twice
  bool stopping_ = false;
  std::exception_ptr error_;
  std::vector<std::jthread> threads_;  // last member: joined before the rest is destroyed
};

}  // namespace garst
