#include "garst/util/worker_pool.hpp"

namespace garst {

WorkerPool::WorkerPool(int workers) {
  for (int w = 1; w < workers; ++w) threads_.emplace_back([this, w] { helper_loop(w); });
}

WorkerPool::~WorkerPool() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  // threads_ (the last member) is destroyed first: the jthreads join while the mutex and
  // condition variables still exist.
}

// Take indices until none is left; an exception stops this worker and is kept for run().
void WorkerPool::work(int worker) {
  try {
    for (int i = next_.fetch_add(1); i < count_; i = next_.fetch_add(1)) (*task_)(worker, i);
  } catch (...) {
    const std::lock_guard lock(mutex_);
    if (!error_) error_ = std::current_exception();
    next_.store(count_);  // the others stop after their current task
  }
}

void WorkerPool::helper_loop(int worker) {
  std::uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
    }
    work(worker);
    {
      const std::lock_guard lock(mutex_);
      if (--running_helpers_ == 0) finished_.notify_one();
    }
  }
}

void WorkerPool::run(int count, const Task& task) {
  if (count <= 0) return;
  if (threads_.empty() || count == 1) {  // nothing to share: no wake-up, no synchronisation
    for (int i = 0; i < count; ++i) task(0, i);
    return;
  }
  {
    const std::lock_guard lock(mutex_);
    task_ = &task;
    count_ = count;
    next_.store(0);
    error_ = nullptr;
    running_helpers_ = static_cast<int>(threads_.size());
    ++generation_;
  }
  wake_.notify_all();
  work(0);
  std::unique_lock lock(mutex_);
  finished_.wait(lock, [&] { return running_helpers_ == 0; });
  task_ = nullptr;
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

}  // namespace garst
