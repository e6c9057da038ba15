// Where the runs of a study (montecarlo, compare, calibrate) are done: the one place that hands
// them out, on threads in this process and, when garst was started by mpirun or srun and built
// with MPI, over every process of the job (docs/cluster.md). A study numbers its runs 0..count-1
// and says how to do run k and how to name it; it gets back every run's result as bytes, by
// index, so the study assembles the same result whatever the number of processes and threads.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "garst/util/error.hpp"

namespace garst {

// A run that threw, or the interrupt (docs/cli.md#interrupts): the study stops handing out runs,
// keeps those that finished and reports this.
struct StudyFailure {
  std::string message;  // "run 7 (fires 10, run 3, scenario seed 42, solver garst) failed: ..."
  // What the run threw (garst/util/error.hpp), or `interrupted`: no run failed, the interrupt
  // was raised before the last run ended.
  ErrorKind kind = ErrorKind::internal;
  bool interrupted() const { return kind == ErrorKind::interrupted; }
};

// Does run k and returns its result, serialised (run_codec.hpp); may throw.
using StudyRunTask = std::function<std::string(int index)>;

// The runs finished so far, by run index; null for a run not finished (yet).
using FinishedRuns = std::vector<std::shared_ptr<const std::string>>;

struct DistributeOptions {
  int slots = 1;  // runs at a time in each process (threads); each run stays on one thread
  std::function<std::string(int index)> describe;     // names run k in a failure message
  std::function<void(int done, int total)> progress;  // output process only, one call at a time,
                                                      // at most every 100 ms and at the last run
  // Once raised, no run is handed out and a run that ends is dropped (its solve was cut short, so
  // it is not the run the study asked for); `failure` then says `interrupted`. The runs' own
  // SolveOptions::interrupt should be the same flag, so that running solves stop soon. Not owned.
  const std::atomic<bool>* interrupt = nullptr;
  // The output process only: called with every run finished so far, from a thread of its own
  // while the runs go on, so that a study whose process is killed leaves them
  // (docs/cluster.md#failures): when a run has finished and a second has passed since the start
  // or the last call (longer if the calls are slow: they take at most 1/20 of a core), and at
  // once when the interrupt is raised. Never called after distribute_runs returns; must not
  // throw.
  std::function<void(const FinishedRuns& finished)> checkpoint;
};

struct DistributedRuns {
  // By run index (`count` entries); set for the runs that finished. Only the output process
  // holds results: elsewhere every entry is unset.
  FinishedRuns results;
  std::optional<StudyFailure> failure;  // the first run that threw
};

// Runs 0..count-1. Under MPI every process of the job must call this once with the same count,
// and MPI is finalised when it returns (a study is one such call per process).
DistributedRuns distribute_runs(int count, const StudyRunTask& run,
                                const DistributeOptions& options);

// False on the processes of an MPI job other than rank 0: they write no file and print nothing.
bool is_output_process();

// The number of processes the runs are spread over (1 without MPI).
int study_processes();

}  // namespace garst
