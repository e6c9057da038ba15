// What montecarlo, compare and calibrate do with their result: under MPI only the output process
// (rank 0) writes or prints anything, and after a failed run the finished runs are written to
// PATH.partial, never to PATH, before the study ends with the failure (docs/cluster.md#failures).
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "garst/io/output.hpp"
#include "garst/study/distribute.hpp"

namespace garst::cli {

class StudyOutput {
 public:
  explicit StudyOutput(const std::optional<StudyFailure>& failure) : failure_(failure) {}

  bool complete() const { return !failure_; }
  // Queues `text` for `path` (for `path`.partial after a failure); an empty path queues nothing.
  void write(const std::string& path, const std::string& text);
  // Writes every queued file or none (io::write_outputs). After a failure, then throws it (an
  // InputError when the run's was one: exit 2, else exit 1), naming the partial files and how
  // many runs they hold; after the interrupt, prints that line and throws Interrupted (exit 130).
  void finish(std::size_t finished_runs) const;

 private:
  std::optional<StudyFailure> failure_;
  std::vector<io::OutputFile> files_;
};

// "[#########...........]  120/300 runs  35.2 runs/s  5 s left" on one stderr line.
class ProgressBar {
 public:
  void operator()(int done, int total);

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace garst::cli
