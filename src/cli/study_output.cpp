#include "study_output.hpp"

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "garst/io/solution_io.hpp"
#include "garst/util/error.hpp"
#include "interrupt.hpp"

namespace garst::cli {

StudyOutput StudyOutput::checkpoint() {
  StudyOutput out;
  out.checkpoint_ = true;
  return out;
}

void StudyOutput::write(const std::string& path, const std::string& text) {
  if (path.empty() || (checkpoint_ && io::is_stdio(path))) return;
  const bool partial = (checkpoint_ || failure_) && !io::is_stdio(path);
  files_.push_back({partial ? path + ".partial" : path, text});
  written_paths_.push_back(path);
}

void report_checkpoint_failure(const std::exception& e) {
  static std::atomic<bool> told{false};
  if (!told.exchange(true))
    std::fprintf(stderr, "\nwarning: cannot keep the partial result up to date: %s\n", e.what());
}

void StudyOutput::remove_checkpoints() const {
  for (const std::string& path : written_paths_) {
    std::error_code ignored;  // none there, most often
    if (!io::is_stdio(path)) std::filesystem::remove(path + ".partial", ignored);
  }
}

void StudyOutput::finish(std::size_t finished_runs) const {
  io::write_outputs(files_);  // all or none
  if (checkpoint_) return;
  if (!failure_) {
    remove_checkpoints();
    return;
  }
  std::fputc('\n', stderr);  // end a progress bar's line
  std::string message = (failure_->interrupted() ? "interrupted: " : failure_->message + "; ") +
                        std::to_string(finished_runs) + " runs had finished";
  for (std::size_t k = 0; k < files_.size(); ++k)
    message += (k == 0 ? ", written to " : ", ") + files_[k].path;
  if (failure_->interrupted())  // docs/cli.md#interrupts: exit 130, not an error
    std::fprintf(stderr, "%s\n", message.c_str());
  throw_error(failure_->kind, message);
}

void ProgressBar::operator()(int done, int total) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? done / elapsed : 0;
  const int width = 30, filled = total > 0 ? width * done / total : width;
  std::fprintf(stderr, "\r[%s%s] %d/%d runs  %.1f runs/s  %.0f s left ",
               std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), done,
               total, rate, rate > 0 ? (total - done) / rate : 0.0);
  if (done == total) std::fprintf(stderr, "\n");
}

}  // namespace garst::cli
