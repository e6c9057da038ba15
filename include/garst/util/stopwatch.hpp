// Wall-clock budget of one solve: every solver stops at `--time-limit` and reports progress
// every few seconds with the same clock.
#pragma once

#include <atomic>
#include <chrono>
#include <cmath>

namespace garst {

class Stopwatch {
 public:
  using Clock = std::chrono::steady_clock;

  // An infinite limit never expires. `interrupt`, when given, is a flag another thread (a signal
  // handler's watcher, Python's Ctrl-C check) may raise: the clock then counts as expired, so
  // every place that honours the time limit also honours an interrupt (docs/cli.md#interrupts).
  explicit Stopwatch(double limit_s = INFINITY, const std::atomic<bool>* interrupt = nullptr)
      : start_(Clock::now()), last_report_(start_), limit_s_(limit_s), interrupt_(interrupt) {}

  double elapsed_s() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  bool interrupted() const { return interrupt_ && interrupt_->load(std::memory_order_relaxed); }
  bool expired() const {
    return interrupted() || (std::isfinite(limit_s_) && elapsed_s() >= limit_s_);
  }

  // True at most once every `every_s` seconds: the moment for the next progress line.
  bool report_due(double every_s) {
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last_report_).count() < every_s) return false;
    last_report_ = now;
    return true;
  }

 private:
  Clock::time_point start_, last_report_;
  double limit_s_;
  const std::atomic<bool>* interrupt_;
};

}  // namespace garst
