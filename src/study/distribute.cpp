// docs/cluster.md#how-runs-are-handed-out: rank 0 dispatches run indices on request; every
// process (rank 0 too) does runs on its own threads; results travel to rank 0 as they end.
#include "garst/study/distribute.hpp"

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "garst/util/error.hpp"
#include "garst/util/stopwatch.hpp"
#include "garst/util/worker_pool.hpp"

#ifdef GARST_HAVE_MPI
// The C API only: the deprecated C++ bindings' header does not compile warning-free.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace garst {
namespace {

// What became of one run.
struct Outcome {
  int index = 0;
  bool ok = false;
  std::string bytes;                     // the result when ok, else the failure message
  ErrorKind kind = ErrorKind::internal;  // of the failure
};

// Test hook (docs/cluster.md#failures): GARST_STUDY_FAIL_RUN=k makes run k throw, so that the
// tests can check what a study does when a run fails, under MPI as without.
int hooked_failure() {
  static const int k = [] {
    const char* text = std::getenv("GARST_STUDY_FAIL_RUN");
    return text ? std::atoi(text) : -1;
  }();
  return k;
}

// Test hook (docs/cluster.md#failures): GARST_STUDY_KILL_RANK=r:after=K makes rank r (0 without
// MPI) kill itself with SIGKILL once rank 0 has recorded K runs that r did (rank 0: K runs of
// the study, written to a checkpoint), so that the tests can check what a killed study leaves.
std::optional<int> hooked_kill_after(int rank) {
  static const std::optional<std::pair<int, int>> hook =
      []() -> std::optional<std::pair<int, int>> {
    const char* text = std::getenv("GARST_STUDY_KILL_RANK");
    int r = 0, after = 0;
    if (text && std::sscanf(text, "%d:after=%d", &r, &after) == 2) return std::pair{r, after};
    return std::nullopt;
  }();
  if (hook && hook->first == rank) return hook->second;
  return std::nullopt;
}

// Test hook: GARST_STUDY_CHECKPOINT_S=s sets the shortest time between two checkpoints (1 s).
double checkpoint_gap_s() {
  static const double gap = [] {
    const char* text = std::getenv("GARST_STUDY_CHECKPOINT_S");
    return text ? std::atof(text) : 1.0;
  }();
  return gap;
}

Outcome attempt(int k, const StudyRunTask& run, const DistributeOptions& o) {
  const auto failed = [&](const std::exception& e) {
    const std::string name = o.describe ? " (" + o.describe(k) + ")" : "";
    return Outcome{k, false, "run " + std::to_string(k) + name + " failed: " + e.what(),
                   error_kind(e)};
  };
  try {
    if (k == hooked_failure()) throw std::runtime_error("GARST_STUDY_FAIL_RUN test hook");
    return {k, true, run(k), ErrorKind::internal};
  } catch (const std::exception& e) {
    return failed(e);
  }
}

// The output process's book: which run is next, what came back, the first failure. Shared by
// its own threads, the checkpoint thread and, under MPI, the thread that talks to the other
// processes.
class Ledger {
 public:
  Ledger(int count, const DistributeOptions& o) : count_(count), options_(o) {
    results_.resize(count);
  }

  // The next run to do; none once every run is handed out, a run has failed or the interrupt
  // was raised.
  std::optional<int> next() {
    const std::lock_guard lock(mutex_);
    if (failure_ || next_ >= count_) return std::nullopt;
    if (raised()) {
      interrupted_ = true;
      return std::nullopt;
    }
    return next_++;
  }

  void record(Outcome&& outcome) {
    const std::lock_guard lock(mutex_);
    if (raised())  // the run may have been cut mid-solve: not a finished run of the study
      interrupted_ = true;
    else if (outcome.ok) {
      results_[outcome.index] = std::make_shared<const std::string>(std::move(outcome.bytes));
      ++finished_;
    } else if (!failure_)
      failure_ = StudyFailure{std::move(outcome.bytes), outcome.kind};
    ++done_;
    if (options_.progress && (done_ == count_ || since_report_.report_due(0.1)))
      options_.progress(done_, count_);
  }

  int finished() {
    const std::lock_guard lock(mutex_);
    return finished_;
  }

  // The runs finished so far, and how many: shared, not copied, so that the lock is held for a
  // copy of pointers only.
  std::pair<FinishedRuns, int> snapshot() {
    const std::lock_guard lock(mutex_);
    return {results_, finished_};
  }

  bool raised() const {
    return options_.interrupt && options_.interrupt->load(std::memory_order_relaxed);
  }

  // Once every thread is done and the checkpoints have stopped.
  DistributedRuns take() {
    DistributedRuns runs;
    runs.failure = std::move(failure_);
    if (interrupted_ && !runs.failure)
      runs.failure = StudyFailure{"interrupted", ErrorKind::interrupted};
    runs.results.assign(results_.begin(), results_.end());
    return runs;
  }

 private:
  std::mutex mutex_;
  int count_ = 0, next_ = 0, done_ = 0, finished_ = 0;
  bool interrupted_ = false;
  const DistributeOptions& options_;
  FinishedRuns results_;
  std::optional<StudyFailure> failure_;
  Stopwatch since_report_;
};

// CPU time the calling thread has used, s.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The output process's checkpoints (DistributeOptions::checkpoint, docs/cluster.md#failures), on
// a thread of their own so that neither the runs nor the dispatcher wait for a file being
// written. A checkpoint rewrites every finished run, so the time between two grows with the CPU
// time one takes (20 times it; CPU, not wall-clock time, which on a busy machine would count the
// waits for a core): however long the study, they cost at most about 1/20 of a core.
class Checkpoints {
 public:
  Checkpoints(Ledger& ledger, const DistributeOptions& o) : ledger_(ledger), options_(o) {
    if (options_.checkpoint) thread_ = std::thread([this] { loop(); });
  }
  Checkpoints(const Checkpoints&) = delete;
  Checkpoints& operator=(const Checkpoints&) = delete;
  ~Checkpoints() {
    {
      const std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    stop_.notify_all();
    if (thread_.joinable()) thread_.join();
  }

 private:
  void loop() {
    Stopwatch since_last;
    double gap_s = checkpoint_gap_s();
    int written = 0;
    std::unique_lock lock(mutex_);
    while (!stop_.wait_for(lock, std::chrono::milliseconds(20), [&] { return stopping_; })) {
      const int finished = ledger_.finished();
      if (finished == written || (!ledger_.raised() && since_last.elapsed_s() < gap_s)) continue;
      const double cpu_before = thread_cpu_seconds();
      auto [runs, count] = ledger_.snapshot();
      options_.checkpoint(runs);
      written = count;
      gap_s = std::max(checkpoint_gap_s(), 20 * (thread_cpu_seconds() - cpu_before));
      since_last = Stopwatch();
      const std::optional<int> kill_after = hooked_kill_after(0);
      if (kill_after && written >= *kill_after) std::raise(SIGKILL);
    }
  }

  Ledger& ledger_;
  const DistributeOptions& options_;
  std::mutex mutex_;
  std::condition_variable stop_;
  bool stopping_ = false;
  std::thread thread_;
};

// `slots` threads, each doing the runs that `next` gives until it gives none.
void work_on_threads(int slots, const std::function<std::optional<int>()>& next,
                     const std::function<void(Outcome&&)>& done, const StudyRunTask& run,
                     const DistributeOptions& o) {
  WorkerPool pool(slots);
  pool.run(slots, [&](int /*worker*/, int /*slot*/) {
    while (const std::optional<int> k = next()) done(attempt(*k, run, o));
  });
}

DistributedRuns run_here(int count, const StudyRunTask& run, const DistributeOptions& o) {
  Ledger ledger(count, o);
  {
    const Checkpoints checkpoints(ledger, o);
    work_on_threads(
        std::max(1, o.slots), [&] { return ledger.next(); },
        [&](Outcome&& outcome) { ledger.record(std::move(outcome)); }, run, o);
  }
  return ledger.take();
}

#ifdef GARST_HAVE_MPI

// Started by mpirun (Open MPI), srun (PMIx) or an MPICH launcher: only then is MPI initialised,
// so that a plain `garst montecarlo` never pays for (or trips over) MPI's start-up.
bool launched_as_mpi_job() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(name)) return true;
  return false;
}

struct World {
  bool active = false, finalised = false;
  int rank = 0, size = 1;
};

World& world() {
  static World w = [] {
    World started;
    if (!launched_as_mpi_job()) return started;
    int provided = 0;
    // Only the thread that calls distribute_runs talks to MPI; the run threads never do.
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    if (provided < MPI_THREAD_FUNNELED) throw std::runtime_error("MPI lacks MPI_THREAD_FUNNELED");
    MPI_Comm_rank(MPI_COMM_WORLD, &started.rank);
    MPI_Comm_size(MPI_COMM_WORLD, &started.size);
    started.active = true;
    return started;
  }();
  return w;
}

// Messages. To rank 0: a request for a run, or a run's outcome (which asks for the next one).
// From rank 0: the index of the next run, or -1: no more for that thread.
enum Tag : int { kRequest = 1, kResult = 2, kFailure = 3, kAssign = 4 };

// Outcome on the wire: int32 index, one byte the failure's ErrorKind, then the result or the
// message.
std::string pack(const Outcome& outcome) {
  std::string bytes(5, '\0');
  const auto index = static_cast<std::int32_t>(outcome.index);
  std::memcpy(bytes.data(), &index, 4);
  bytes[4] = static_cast<char>(outcome.kind);
  return bytes + outcome.bytes;
}

Outcome unpack(const std::string& bytes, bool ok) {
  std::int32_t index = 0;
  std::memcpy(&index, bytes.data(), 4);
  return {index, ok, bytes.substr(5), static_cast<ErrorKind>(bytes[4])};
}

void send(int to, Tag tag, const std::string& bytes) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

std::string receive(const MPI_Status& status) {
  int size = 0;
  MPI_Get_count(&status, MPI_BYTE, &size);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  MPI_Recv(bytes.data(), size, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return bytes;
}

// Whether a message (from `from`, any tag) is waiting. Polled with short sleeps rather than a
// blocking receive: Open MPI's blocking calls spin a core, which the runs need.
bool waiting(int from, MPI_Status& status) {
  int flag = 0;
  MPI_Iprobe(from, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
  return flag != 0;
}

constexpr auto kPoll = std::chrono::microseconds(200);

// Rank 0: its threads take runs from the ledger; this thread answers the other ranks.
DistributedRuns dispatch(int count, const StudyRunTask& run, const DistributeOptions& o,
                         const World& w) {
  Ledger ledger(count, o);
  std::optional<Checkpoints> checkpoints(std::in_place, ledger, o);
  const int slots = std::max(1, o.slots);
  std::thread local([&] {
    work_on_threads(
        slots, [&] { return ledger.next(); },
        [&](Outcome&& outcome) { ledger.record(std::move(outcome)); }, run, o);
  });
  int threads_left = (w.size - 1) * slots;  // every rank runs as many threads as this one
  while (threads_left > 0) {
    MPI_Status status;
    if (!waiting(MPI_ANY_SOURCE, status)) {
      std::this_thread::sleep_for(kPoll);
      continue;
    }
    const std::string bytes = receive(status);
    if (status.MPI_TAG != kRequest) ledger.record(unpack(bytes, status.MPI_TAG == kResult));
    const std::optional<int> k = ledger.next();
    const std::int32_t reply = k ? *k : -1;
    threads_left -= k ? 0 : 1;
    MPI_Send(&reply, 1, MPI_INT32_T, status.MPI_SOURCE, kAssign, MPI_COMM_WORLD);
  }
  local.join();
  checkpoints.reset();
  return ledger.take();
}

// Between a worker rank's run threads and its MPI thread: indices in, outcomes out.
class Mailbox {
 public:
  void assign(int k) {
    {
      const std::lock_guard lock(mutex_);
      assigned_.push_back(k);
    }
    changed_.notify_all();
  }
  std::optional<int> next() {  // blocks until rank 0 answered
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return !assigned_.empty(); });
    const int k = assigned_.front();
    assigned_.pop_front();
    return k < 0 ? std::nullopt : std::optional<int>(k);
  }
  void post(Outcome&& outcome) {
    {
      const std::lock_guard lock(mutex_);
      outbox_.push_back(std::move(outcome));
    }
    changed_.notify_all();
  }
  std::deque<Outcome> collect(std::chrono::microseconds wait) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, wait, [&] { return !outbox_.empty(); });
    return std::exchange(outbox_, {});
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<int> assigned_;
  std::deque<Outcome> outbox_;
};

// Ranks 1..: ask for one run per thread, send each outcome back (which asks for the next), until
// every thread was told there is no more.
void serve(int rank, const StudyRunTask& run, const DistributeOptions& o) {
  Mailbox mailbox;
  const int slots = std::max(1, o.slots);
  std::thread local([&] {
    work_on_threads(
        slots, [&] { return mailbox.next(); },
        [&](Outcome&& outcome) { mailbox.post(std::move(outcome)); }, run, o);
  });
  for (int s = 0; s < slots; ++s) send(0, kRequest, "");
  // Rank 0 answers in the order it receives: the reply to this rank's K-th outcome is the
  // (slots + K)-th, sent once rank 0 has recorded that outcome.
  const std::optional<int> kill_after = hooked_kill_after(rank);
  for (int threads_left = slots, replies = 0; threads_left > 0;) {
    for (const Outcome& outcome : mailbox.collect(kPoll))
      send(0, outcome.ok ? kResult : kFailure, pack(outcome));
    MPI_Status status;
    while (waiting(0, status)) {
      std::int32_t k = 0;
      MPI_Recv(&k, 1, MPI_INT32_T, 0, kAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (kill_after && ++replies == slots + *kill_after && k >= 0) std::raise(SIGKILL);
      mailbox.assign(k);
      threads_left -= k < 0 ? 1 : 0;
    }
  }
  local.join();
}

DistributedRuns run_in_job(int count, const StudyRunTask& run, const DistributeOptions& o) {
  World& w = world();
  if (w.finalised) throw std::logic_error("distribute_runs: one study per MPI job");
  DistributedRuns runs;
  if (w.rank == 0)
    runs = dispatch(count, run, o, w);
  else {
    serve(w.rank, run, o);
    runs.results.resize(count);  // none here: rank 0 holds them
  }
  // A process is done with MPI after its study; finalising here (not at exit) means a rank that
  // later fails to write a file cannot leave the others waiting in MPI_Finalize. But not rank 0
  // after the interrupt: when mpirun itself was signalled (Ctrl-C) it is busy killing the job and
  // MPI_Finalize would wait for it until the SIGKILL, before rank 0 has written or said anything
  // (docs/cluster.md#failures).
  if (!(w.rank == 0 && runs.failure && runs.failure->interrupted())) MPI_Finalize();
  w.finalised = true;
  return runs;
}

#endif

}  // namespace

DistributedRuns distribute_runs(int count, const StudyRunTask& run, const DistributeOptions& o) {
#ifdef GARST_HAVE_MPI
  if (world().active) return run_in_job(count, run, o);
#endif
  return run_here(count, run, o);
}

bool is_output_process() {
#ifdef GARST_HAVE_MPI
  return world().rank == 0;
#else
  return true;
#endif
}

int study_processes() {
#ifdef GARST_HAVE_MPI
  return world().size;
#else
  return 1;
#endif
}

}  // namespace garst
