// distribute_runs in one process (the path of every study without mpirun; the MPI path is tested
// end to end in tests/cli/test_cmd_mpi.cpp) and the run codec that carries results between
// processes.
#include <gtest/gtest.h>

#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <limits>
#include <mutex>
#include <set>
#include <stdexcept>

#include "garst/study/distribute.hpp"
#include "garst/util/error.hpp"
#include "run_codec.hpp"

namespace garst {
namespace {

// Run k's result: its index spelled out, so a result put at the wrong index shows.
std::string spelled(int k) { return "run-" + std::to_string(k); }

// A result as text, "(none)" for a run that did not finish.
std::string text(const std::shared_ptr<const std::string>& bytes) {
  return bytes ? *bytes : "(none)";
}

TEST(Distribute, EveryRunLandsAtItsIndexForAnyThreadCount) {
  for (const int slots : {1, 3}) {
    DistributeOptions o;
    o.slots = slots;
    std::vector<std::pair<int, int>> reports;
    o.progress = [&](int done, int total) { reports.emplace_back(done, total); };
    const DistributedRuns runs = distribute_runs(17, spelled, o);
    EXPECT_FALSE(runs.failure);
    ASSERT_EQ(runs.results.size(), 17u);
    for (int k = 0; k < 17; ++k) EXPECT_EQ(text(runs.results[k]), spelled(k)) << slots;
    ASSERT_FALSE(reports.empty());
    EXPECT_EQ(reports.back(), std::make_pair(17, 17));  // the last run is always reported
  }
}

TEST(Distribute, ARunThatThrowsStopsTheStudyNamedAndKeepsTheFinishedRuns) {
  DistributeOptions o;  // one thread: runs are handed out in order, so runs 0..4 finished
  o.describe = [](int k) { return "scenario seed " + std::to_string(100 + k) + ", solver x"; };
  std::set<int> started;
  const DistributedRuns runs = distribute_runs(
      10,
      [&](int k) {
        started.insert(k);
        if (k == 5) throw std::runtime_error("boom");
        return spelled(k);
      },
      o);
  ASSERT_TRUE(runs.failure);
  EXPECT_EQ(runs.failure->message, "run 5 (scenario seed 105, solver x) failed: boom");
  EXPECT_EQ(runs.failure->kind, ErrorKind::internal);
  EXPECT_EQ(started, (std::set<int>{0, 1, 2, 3, 4, 5}));  // nothing handed out after the failure
  for (int k = 0; k < 10; ++k)
    EXPECT_EQ(runs.results[k] != nullptr, k < 5) << k;  // the finished ones kept
}

TEST(Distribute, AFailedRunKeepsTheKindOfItsError) {
  const DistributedRuns bad = distribute_runs(
      3, [](int) -> std::string { throw InputError("routes[0][0]: no fire 9"); }, {});
  ASSERT_TRUE(bad.failure);
  EXPECT_EQ(bad.failure->kind, ErrorKind::bad_input);
  EXPECT_EQ(bad.failure->message, "run 0 failed: routes[0][0]: no fire 9");
  const DistributedRuns refused =
      distribute_runs(3, [](int) -> std::string { throw RefusedError("exact: too large"); }, {});
  ASSERT_TRUE(refused.failure);
  EXPECT_EQ(refused.failure->kind, ErrorKind::refused);
  EXPECT_FALSE(refused.failure->interrupted());
}

TEST(Distribute, WithThreadsEveryRunBeforeTheFailureFinishes) {
  DistributeOptions o;
  o.slots = 4;
  const DistributedRuns runs = distribute_runs(
      40,
      [&](int k) {
        if (k == 20) throw std::runtime_error("boom");
        return spelled(k);
      },
      o);
  ASSERT_TRUE(runs.failure);
  // Runs are handed out in order and every handed-out run other than 20 finishes.
  for (int k = 0; k < 20; ++k) EXPECT_EQ(text(runs.results[k]), spelled(k)) << k;
  EXPECT_FALSE(runs.results[20]);
}

// docs/cluster.md#failures: a checkpoint holds runs that finished, each at its index; the one
// written once the interrupt is raised holds exactly those finished before it (the run under way
// is dropped); none is written after distribute_runs returns.
TEST(Distribute, CheckpointsHoldTheFinishedRunsAndTheLastAllOfThem) {
  std::atomic<bool> interrupt{false};
  std::mutex mutex;
  std::condition_variable written;
  std::vector<FinishedRuns> checkpoints;
  bool returned = false, written_after_return = false;
  DistributeOptions o;  // one thread: runs 0..29 finish before run 30 raises the interrupt
  o.interrupt = &interrupt;
  o.checkpoint = [&](const FinishedRuns& finished) {
    const std::lock_guard lock(mutex);
    written_after_return = written_after_return || returned;
    checkpoints.push_back(finished);
    written.notify_all();
  };
  const DistributedRuns runs = distribute_runs(
      100,
      [&](int k) {
        if (k == 30) {  // like Ctrl-C during run 30, which is then dropped
          interrupt = true;
          std::unique_lock lock(mutex);
          written.wait_for(lock, std::chrono::seconds(30), [&] { return !checkpoints.empty(); });
        }
        return spelled(k);
      },
      o);
  {
    const std::lock_guard lock(mutex);
    returned = true;
  }
  ASSERT_TRUE(runs.failure);
  EXPECT_TRUE(runs.failure->interrupted());
  ASSERT_FALSE(checkpoints.empty()) << "no checkpoint while run 30 waited";
  for (const FinishedRuns& finished : checkpoints) {
    ASSERT_EQ(finished.size(), 100u);
    for (int k = 0; k < 100; ++k) {
      if (finished[k]) {
        EXPECT_EQ(*finished[k], spelled(k)) << k;
      }
    }
    for (int k = 30; k < 100; ++k) EXPECT_FALSE(finished[k]) << k;
  }
  for (int k = 0; k < 30; ++k) EXPECT_EQ(text(checkpoints.back()[k]), spelled(k)) << k;
  EXPECT_FALSE(written_after_return);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(text(runs.results[k]), k < 30 ? spelled(k) : "(none)");
}

TEST(Distribute, WithoutMpirunThisProcessWritesTheOutput) {
  EXPECT_TRUE(is_output_process());
  EXPECT_EQ(study_processes(), 1);
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b) ||
         (std::isnan(a) && std::isnan(b));
}

void expect_same(const Metrics& a, const Metrics& b) {
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.infeasible, b.infeasible);
  EXPECT_EQ(a.unserved_weight, b.unserved_weight);
  for (const auto& [x, y] : {std::pair{a.total_quench_time_s, b.total_quench_time_s},
                             {a.completion_time_s, b.completion_time_s},
                             {a.mean_fer, b.mean_fer},
                             {a.J, b.J}})
    EXPECT_TRUE(same_bits(x, y)) << x << " vs " << y;
}

// Doubles that JSON text would round or lose: a 17-digit value, a subnormal, NaN, infinity.
Metrics awkward_metrics() {
  return {true,
          3,
          3'000'001,
          0.1 + 0.2,
          std::numeric_limits<double>::denorm_min(),
          std::numeric_limits<double>::quiet_NaN(),
          -std::numeric_limits<double>::infinity()};
}

SolveReport full_report() {
  SolveReport r;
  r.stopped_by_time_limit = true;
  r.proven_optimal = false;
  r.iterations = (std::int64_t{1} << 40) + 3;
  r.evaluations = -7;
  r.initial_population = GenerationRecord{0, 1.0 / 3, 2.5, 4, 60};
  r.final_population = GenerationRecord{99, 1e-300, 7.0, 60, 60};
  r.extra = {{"moves", {1, 2, 3}}, {"rate", 0.7}, {"name", "x"}};
  r.stopped_by_evaluation_limit = true;
  return r;
}

TEST(RunCodec, AMonteCarloRunComesBackBitForBit) {
  MonteCarloRun run{15,
                    42,
                    0xffffffffffffffffULL,
                    1,
                    1ULL << 63,
                    awkward_metrics(),
                    full_report(),
                    awkward_metrics()};
  const MonteCarloRun back = codec::decode_montecarlo_run(codec::encode(run));
  EXPECT_EQ(back.fires, 15);
  EXPECT_EQ(back.run, 42);
  EXPECT_EQ(back.layout_seed, run.layout_seed);
  EXPECT_EQ(back.scenario_seed, 1u);
  EXPECT_EQ(back.solver_seed, run.solver_seed);
  expect_same(back.metrics, run.metrics);
  EXPECT_EQ(back.report, run.report);
  ASSERT_TRUE(back.clairvoyant);
  expect_same(*back.clairvoyant, *run.clairvoyant);

  run.report = SolveReport{};  // every optional unset
  run.clairvoyant.reset();
  const MonteCarloRun bare = codec::decode_montecarlo_run(codec::encode(run));
  EXPECT_EQ(bare.report, SolveReport{});
  EXPECT_FALSE(bare.clairvoyant);
}

TEST(RunCodec, ACompareRunComesBackBitForBit) {
  CompareRun run;
  run.instance = 3;
  run.solver = "memetic";
  run.seed = 0x8000000000000001ULL;
  run.ran = true;
  run.refusal = "not refused, but kept: \xc3\xa9";
  run.metrics = awkward_metrics();
  run.clairvoyant = awkward_metrics();
  run.runtime_s = 0.1 + 0.7;
  run.cpu_s = 5e-324;
  run.routes = {{0, 4, 2}, {}, {1, 3}};
  run.report = full_report();
  const CompareRun back = codec::decode_compare_run(codec::encode(run));
  EXPECT_EQ(back.instance, 3);
  EXPECT_EQ(back.solver, run.solver);
  EXPECT_EQ(back.seed, run.seed);
  EXPECT_TRUE(back.ran);
  EXPECT_EQ(back.refusal, run.refusal);
  expect_same(back.metrics, run.metrics);
  ASSERT_TRUE(back.clairvoyant);
  expect_same(*back.clairvoyant, *run.clairvoyant);
  EXPECT_TRUE(same_bits(back.runtime_s, run.runtime_s));
  EXPECT_TRUE(same_bits(back.cpu_s, run.cpu_s));
  EXPECT_EQ(back.routes, run.routes);
  EXPECT_EQ(back.report, run.report);
}

}  // namespace
}  // namespace garst
