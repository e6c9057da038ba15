// What montecarlo, compare and calibrate do with their result: under MPI only the output process
// (rank 0) writes or prints anything. While the study goes on, its checkpoints keep PATH.partial
// up to date with the runs finished so far; at the end a complete study writes PATH and removes
// PATH.partial, and a failed or interrupted one writes its finished runs to PATH.partial, never
// to PATH, before it ends with the failure (docs/cluster.md#failures).
#pragma once

#include <chrono>
#include <exception>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "garst/io/output.hpp"
#include "garst/study/distribute.hpp"

namespace garst::cli {

class StudyOutput {
 public:
  // The study's end: complete, or failed (failure set).
  explicit StudyOutput(const std::optional<StudyFailure>& failure) : failure_(failure) {}
  // A checkpoint while the study goes on: PATH.partial for every file, stdout ("-") skipped.
  static StudyOutput checkpoint();

  // Queues `text` for `path` (for `path`.partial after a failure or in a checkpoint); an empty
  // path queues nothing.
  void write(const std::string& path, const std::string& text);
  // Writes every queued file or none (io::write_outputs). A checkpoint ends there. A complete
  // study then
  // removes the PATH.partial its checkpoints left. After a failure, throws it (an InputError when
  // the run's was one: exit 2, else exit 1), naming the partial files and how many runs they
  // hold; after the interrupt, prints that line and throws Interrupted (exit 130).
  void finish(std::size_t finished_runs) const;

 private:
  StudyOutput() = default;
  void remove_checkpoints() const;

  bool checkpoint_ = false;
  std::optional<StudyFailure> failure_;
  std::vector<io::OutputFile> files_;
  std::vector<std::string> written_paths_;  // as given (PATH, not PATH.partial)
};

// Says once on stderr that a checkpoint could not be written; the study goes on.
void report_checkpoint_failure(const std::exception& e);

// A study's checkpoint callback (e.g. MonteCarloOptions::checkpoint): `queue(out, result)` puts
// the study's files in `out`, the same function the study's end uses, so that a checkpoint is
// the file a failed study would write over the same runs.
template <class Result, class Queue>
std::function<void(const Result&)> checkpoints(Queue queue) {
  return [queue](const Result& so_far) {
    try {
      StudyOutput out = StudyOutput::checkpoint();
      queue(out, so_far);
      out.finish(0);
    } catch (const std::exception& e) {  // the study matters more than its checkpoint
      report_checkpoint_failure(e);
    }
  };
}

// "[#########...........]  120/300 runs  35.2 runs/s  5 s left" on one stderr line.
class ProgressBar {
 public:
  void operator()(int done, int total);

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace garst::cli
