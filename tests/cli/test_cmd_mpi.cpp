// montecarlo, compare and calibrate under mpirun write the files one process writes
// (docs/cluster.md): the runs are spread over 2 and 3 processes (3 oversubscribed on a small
// machine), with 1 and 2 threads each, and the files compared byte for byte with a plain run.
// Compare's files also hold wall-clock and CPU times, which differ between any two runs, one
// process or many; those fields are dropped before comparing and everything else must match.
// A study whose process is killed, or that is stopped by a signal, keeps the runs it finished in
// FILE.partial (docs/cluster.md#failures): checked run by run against a full one-process study.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "support/run.hpp"

namespace garst::test {
namespace {

using nlohmann::json;

#ifdef GARST_MPIEXEC
// As root (containers, CI) Open MPI wants --allow-run-as-root; --oversubscribe lets 3 processes
// share 2 cores; shared memory and self only, with the single-copy mechanism that needs ptrace
// permissions turned off, so that it works inside a container.
std::string mpirun(int processes, const std::string& env = "", const std::string& options = "") {
  return env + " OMPI_MCA_btl_vader_single_copy_mechanism=none " + shell_quoted(GARST_MPIEXEC) +
         " --allow-run-as-root --oversubscribe --mca btl self,vader " + options + " -np " +
         std::to_string(processes) + " " + shell_quoted(GARST_BINARY) + " ";
}
#endif

#define REQUIRE_MPI()                                                                      \
  do {                                                                                     \
    if (!kHaveMpi) GTEST_SKIP() << "garst was built without MPI (GARST_MPI=OFF): no test"; \
  } while (false)

#ifdef GARST_MPIEXEC
constexpr bool kHaveMpi = true;
#else
constexpr bool kHaveMpi = false;
std::string mpirun(int, const std::string& = "", const std::string& = "") { return ""; }
#endif

// Runs `args` once in one process and under mpirun with each (processes, threads) and expects
// `same(file)` to give the same text for each of `files`.
template <class Same>
void expect_same_files(const std::string& args, const std::vector<std::string>& files, Same same,
                       bool same_stdout) {
  const TempDir dir;
  const CliRun one = garst(args + " --threads 1", dir);
  ASSERT_EQ(one.status, 0) << one.err;
  std::vector<std::string> expected;
  for (const auto& f : files) expected.push_back(same(read_text(dir / f)));
  for (const auto& [processes, threads] : {std::pair{2, 1}, {3, 2}}) {
    const TempDir mpi;
    const CliRun many =
        run(mpirun(processes) + args + " --threads " + std::to_string(threads), mpi);
    ASSERT_EQ(many.status, 0) << many.err;
    for (std::size_t k = 0; k < files.size(); ++k)
      EXPECT_EQ(same(read_text(mpi / files[k])), expected[k])
          << files[k] << " with " << processes << " processes, " << threads << " threads";
    if (same_stdout) {
      EXPECT_EQ(many.out, one.out) << "printed once, by rank 0";
    }
  }
}

std::string as_is(const std::string& text) { return text; }

// Compare's JSON without its timing fields.
std::string untimed_json(const std::string& text) {
  json doc = json::parse(text);
  for (auto& row : doc["rows"])
    for (const char* key : {"median_runtime_s", "median_cpu_s"}) row.erase(key);
  for (auto& r : doc["runs"])
    for (const char* key : {"runtime_s", "cpu_s"}) r.erase(key);
  return doc.dump(1);
}

// Compare's CSV without its runtime_s (10th) and cpu_s (13th) columns.
std::string untimed_csv(const std::string& text) {
  std::istringstream lines(text);
  std::string out;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream cells(line);
    int column = 0;
    for (std::string cell; std::getline(cells, cell, ',');)
      if (++column != 10 && column != 13) out += cell + ",";
    out += "\n";
  }
  return out;
}

const std::string kMonteCarlo = "montecarlo --fires 6,8 --uavs 3 --runs 3 --seed 4 -q";
const std::string kCompare =
    "compare --fires 6 --uavs 2 --instances 3 --seed 5 --solvers garst,greedy --json c.json --csv "
    "c.csv";

TEST(CliMpi, MonteCarloFilesAreThoseOfOneProcess) {
  REQUIRE_MPI();
  expect_same_files(kMonteCarlo + " --json mc.json --csv mc.csv", {"mc.json", "mc.csv"}, as_is,
                    true);
}

TEST(CliMpi, CompareFilesAreThoseOfOneProcessButTheClock) {
  REQUIRE_MPI();
  expect_same_files(kCompare, {"c.json"}, untimed_json, false);
  expect_same_files(kCompare, {"c.csv"}, untimed_csv, false);
}

TEST(CliMpi, CalibrateFileIsThatOfOneProcess) {
  REQUIRE_MPI();
  expect_same_files(
      "calibrate --from 0.05 --to 0.07 --step 0.01 --fires 15 --runs 2 --seeds 1,2 --solver "
      "greedy -q --json cal.json",
      {"cal.json"}, as_is, true);
}

TEST(CliMpi, ProgressIsPrintedByRankZeroOnly) {
  REQUIRE_MPI();
  const TempDir dir;
  const CliRun r = run(mpirun(3) + "montecarlo --fires 6 --uavs 2 --runs 4 --seed 4", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  std::size_t bars = 0;
  for (std::size_t at = r.err.find("4/4 runs"); at != std::string::npos;
       at = r.err.find("4/4 runs", at + 1))
    ++bars;
  EXPECT_EQ(bars, 1u) << r.err;
}

// A compare run's JSON as it does not depend on the other runs: a gap is measured to the best
// of the instance's runs, and a partial study may lack some of them.
json run_alone(json run) {
  run.erase("gap_pct");
  return run;
}

// Compare runs are numbered instance-major: run 3 is instance-1 with greedy, the second solver.
// `launch` is "" (one process) or an mpirun prefix.
void expect_failed_run_named_and_finished_runs_kept(const std::string& launch,
                                                    std::size_t exactly = 0) {
  const TempDir dir;
  ASSERT_EQ(garst(kCompare, dir).status, 0);
  const json full = json::parse(untimed_json(read_text(dir / "c.json")));
  const TempDir failing;
  const CliRun r =
      run(launch.empty() ? "GARST_STUDY_FAIL_RUN=3 " + garst_command(kCompare) : launch + kCompare,
          failing);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("run 3 (instance instance-1 (seed "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("), solver greedy) failed: GARST_STUDY_FAIL_RUN test hook"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(failing / "c.json")) << "no complete-looking file";
  ASSERT_TRUE(std::filesystem::exists(failing / "c.csv.partial"));
  ASSERT_TRUE(std::filesystem::exists(failing / "c.json.partial"));
  const json partial = json::parse(untimed_json(read_text(failing / "c.json.partial")));
  // Runs 0..2 were handed out before run 3, so they finished; run 3 did not.
  ASSERT_GE(partial["runs"].size(), 3u);
  if (exactly > 0) {
    EXPECT_EQ(partial["runs"].size(), exactly);
  }
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_EQ(run_alone(partial["runs"][k]), run_alone(full["runs"][k])) << k;
  for (const auto& one : partial["runs"]) {
    EXPECT_FALSE(one["instance"] == "instance-1" && one["solver"] == "greedy");
    bool found = false;  // each one as the full study has it
    for (const auto& whole : full["runs"]) found = found || run_alone(whole) == run_alone(one);
    EXPECT_TRUE(found) << one.dump();
  }
}

TEST(CliStudyFailure, InOneProcessTheRunsBeforeTheFailedOneAreKept) {
  expect_failed_run_named_and_finished_runs_kept("", 3);
}

TEST(CliMpi, AFailedRunIsNamedAndTheFinishedRunsAreKept) {
  REQUIRE_MPI();
  for (const int processes : {2, 3}) {
    SCOPED_TRACE(processes);
    expect_failed_run_named_and_finished_runs_kept(mpirun(processes, "GARST_STUDY_FAIL_RUN=3"));
  }
}

TEST(CliMpi, AFailedMonteCarloRunEndsTheJobWithItsName) {
  REQUIRE_MPI();
  const TempDir dir;
  const CliRun r = run(mpirun(3, "GARST_STUDY_FAIL_RUN=4") + kMonteCarlo + " --json mc.json", dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("run 4 (fires 8, run 1 (layout seed "), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "mc.json.partial"));
  EXPECT_FALSE(std::filesystem::exists(dir / "mc.json"));
}

// A study whose process is killed midway (docs/cluster.md#failures): rank 0 keeps FILE.partial up
// to date as runs finish, so the runs finished before the kill are in it, each as a full study of
// the same seed has it. Runs of a few milliseconds (an evaluation limit keeps them deterministic):
// 100000 of them last far longer than any of these tests, and the files stay small.
const std::string kLongMonteCarlo =
    "montecarlo --fires 20 --uavs 3 --solver garst --evaluation-limit 5000 --seed 4 --threads 1 -q";

// Checks a killed study's files: FILE absent, FILE.partial there; every run in it equal to the
// same run of a one-process study done to the end (the runs are numbered by `run`), and at most
// `under_way` runs missing below the last one in it (those the job was doing when the file was
// written, which are dropped). Returns how many runs it holds.
std::size_t expect_finished_runs_kept(const TempDir& dir, std::size_t under_way) {
  EXPECT_FALSE(std::filesystem::exists(dir / "mc.json")) << "no complete-looking file";
  if (!std::filesystem::exists(dir / "mc.json.partial")) {
    ADD_FAILURE() << "no mc.json.partial";
    return 0;
  }
  const json partial = json::parse(read_text(dir / "mc.json.partial"));
  const json runs = partial.value("runs", json::array());
  if (runs.empty()) return 0;
  const int last = runs.back()["run"];
  const TempDir whole;
  const CliRun full =
      garst(kLongMonteCarlo + " --runs " + std::to_string(last + 1) + " --json full.json", whole);
  EXPECT_EQ(full.status, 0) << full.err;
  const json expected = json::parse(read_text(whole / "full.json"))["runs"];
  for (const auto& one : runs) {
    const int k = one["run"];
    EXPECT_EQ(one, expected[k]) << "run " << k;
  }
  EXPECT_LE(static_cast<std::size_t>(last + 1) - runs.size(), under_way) << partial.dump();
  return runs.size();
}

TEST(CliStudyKill, AOneProcessStudyKilledLeavesItsFinishedRuns) {
  const TempDir dir;
  // The hook kills garst with SIGKILL once a checkpoint of at least 20 runs is written.
  const CliRun r = run("GARST_STUDY_KILL_RANK=0:after=20 " +
                           garst_command(kLongMonteCarlo + " --runs 100000 --json mc.json"),
                       dir);
  EXPECT_EQ(r.status, 128 + SIGKILL) << r.err;
  EXPECT_GE(expect_finished_runs_kept(dir, 0), 20u);
  // One thread: the runs end in order, so the partial file is, byte for byte, the file of a
  // study of as many runs (its rows too).
  const json partial = json::parse(read_text(dir / "mc.json.partial"));
  const std::string runs = std::to_string(partial["runs"].size());
  ASSERT_EQ(garst(kLongMonteCarlo + " --runs " + runs + " --json same.json", dir).status, 0);
  EXPECT_EQ(read_text(dir / "mc.json.partial"), read_text(dir / "same.json"));
}

TEST(CliStudyKill, ACompleteStudyRemovesItsCheckpoint) {
  const TempDir dir;
  // Checkpoints as often as runs end (test hook): they are there while the study goes on.
  Process study("GARST_STUDY_CHECKPOINT_S=0 " +
                    garst_command(kLongMonteCarlo + " --runs 400 --json mc.json"),
                dir);
  bool seen = false;
  for (int k = 0; k < 1200 && !std::filesystem::exists(dir / "mc.json"); ++k) {
    seen = seen || std::filesystem::exists(dir / "mc.json.partial");
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const CliRun r = study.wait();
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(seen) << "no checkpoint while the study went on";
  EXPECT_TRUE(std::filesystem::exists(dir / "mc.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "mc.json.partial"));
}

// The long study under `mpirun -np 2` with the kill hook `hook` (docs/cluster.md#failures): the
// killed rank ends the job, which must not look like a success.
void run_killed_study(const std::string& hook, const TempDir& dir) {
  const CliRun r = run(mpirun(2, "GARST_STUDY_KILL_RANK=" + hook) + kLongMonteCarlo +
                           " --runs 100000 --json mc.json",
                       dir);
  EXPECT_NE(r.status, 0) << r.err;
}

TEST(CliMpi, AKilledRankLeavesTheFinishedRunsInRankZerosPartialFile) {
  REQUIRE_MPI();
  const TempDir dir;
  // Rank 1 kills itself (SIGKILL) once rank 0 has recorded 5 of its runs; mpirun then ends the
  // job (SIGTERM to rank 0 about a second later, SIGKILL a second after that).
  run_killed_study("1:after=5", dir);
  // Missing below the last run: the one rank 1 was doing when it died.
  EXPECT_GE(expect_finished_runs_kept(dir, 1), 5u);
}

TEST(CliMpi, AKilledRankZeroLeavesItsLastCheckpoint) {
  REQUIRE_MPI();
  const TempDir dir;
  run_killed_study("0:after=20", dir);
  // Missing below the last run: those of the two ranks under way when the checkpoint was taken.
  EXPECT_GE(expect_finished_runs_kept(dir, 2), 20u);
}

// The processes mpirun started (on one machine it starts the ranks itself).
std::vector<pid_t> children_of(pid_t parent) {
  std::ifstream list("/proc/" + std::to_string(parent) + "/task/" + std::to_string(parent) +
                     "/children");
  std::vector<pid_t> pids;
  for (pid_t pid = 0; list >> pid;) pids.push_back(pid);
  return pids;
}

// Waits until rank 0 has written its first checkpoint (the study is under way: start-up can take
// seconds on a loaded machine), then a second more.
void wait_for_the_study(const TempDir& dir) {
  for (int k = 0; k < 600 && !std::filesystem::exists(dir / "mc.json.partial"); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  std::this_thread::sleep_for(std::chrono::seconds(1));
}

// Waits for the signalled job: exit `status`, rank 0's line, the finished runs in the partial file.
void expect_interrupted_study(Process& job, int status, const TempDir& dir) {
  const CliRun r = job.wait();
  EXPECT_EQ(r.status, status) << r.err;
  EXPECT_NE(r.err.find("interrupted: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("runs had finished, written to mc.json.partial"), std::string::npos)
      << r.err;
  EXPECT_GE(expect_finished_runs_kept(dir, 2), 1u);
}

// Ctrl-C in a terminal signals mpirun alone (it starts the ranks in process groups of their own).
// Open MPI's mpirun then ends the job: SIGTERM to every rank after odls_base_sigkill_timeout
// seconds (1 by default; 3 here, so that rank 0 has time on a loaded machine), SIGKILL as long
// after that, and exit status 1 whatever the ranks did (docs/cluster.md#failures).
TEST(CliMpi, CtrlCToMpirunLeavesTheFinishedRunsAndSaysSo) {
  REQUIRE_MPI();
  const TempDir dir;
  Process job("exec env " + mpirun(2, "", "--mca odls_base_sigkill_timeout 3") + kLongMonteCarlo +
                  " --runs 100000 --json mc.json",
              dir);
  wait_for_the_study(dir);
  ASSERT_EQ(::kill(job.pid(), SIGINT), 0);
  expect_interrupted_study(job, 1, dir);
}

// Slurm (scancel, the time limit) and a kill of the processes signal every rank, not mpirun: the
// study stops as in one process, rank 0 says so and the job ends with 130.
TEST(CliMpi, SigtermToEveryRankStopsTheStudyWithExit130) {
  REQUIRE_MPI();
  const TempDir dir;
  Process job("exec env " + mpirun(2) + kLongMonteCarlo + " --runs 100000 --json mc.json", dir);
  wait_for_the_study(dir);
  const std::vector<pid_t> ranks = children_of(job.pid());
  ASSERT_EQ(ranks.size(), 2u);
  for (const pid_t rank : ranks) EXPECT_EQ(::kill(rank, SIGTERM), 0);
  expect_interrupted_study(job, 130, dir);
}

}  // namespace
}  // namespace garst::test
