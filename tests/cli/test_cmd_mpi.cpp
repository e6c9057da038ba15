// montecarlo, compare and calibrate under mpirun write the files one process writes
// (docs/cluster.md): the runs are spread over 2 and 3 processes (3 oversubscribed on a small
// machine), with 1 and 2 threads each, and the files compared byte for byte with a plain run.
// Compare's files also hold wall-clock and CPU times, which differ between any two runs, one
// process or many; those fields are dropped before comparing and everything else must match.
#include <gtest/gtest.h>

#include <sstream>

#include <nlohmann/json.hpp>

#include "support/run.hpp"

namespace garst::test {
namespace {

using nlohmann::json;

#ifdef GARST_MPIEXEC
// As root (containers, CI) Open MPI wants --allow-run-as-root; --oversubscribe lets 3 processes
// share 2 cores; shared memory and self only, with the single-copy mechanism that needs ptrace
// permissions turned off, so that it works inside a container.
std::string mpirun(int processes, const std::string& env = "") {
  return env + " OMPI_MCA_btl_vader_single_copy_mechanism=none " + shell_quoted(GARST_MPIEXEC) +
         " --allow-run-as-root --oversubscribe --mca btl self,vader -np " +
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
std::string mpirun(int, const std::string& = "") { return ""; }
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

}  // namespace
}  // namespace garst::test
