// Ctrl-C during a study (docs/cli.md#interrupts): no new run is handed out, the runs cut
// mid-solve are dropped, the finished ones go to FILE.partial (never FILE), and garst exits 130.
// With one thread the runs end in index order, so the partial file must hold runs 0..N-1, each
// equal to the same run of a full study of N runs done without interrupt (an independent run).
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <thread>

#include <nlohmann/json.hpp>

#include "support/run.hpp"

namespace garst::test {
namespace {

// Starts `args` (which write FILE), sends SIGINT after 1.5 s and checks the common outcome.
nlohmann::json interrupt_study(const std::string& args, const TempDir& dir,
                               const std::string& file) {
  Process run(garst_command(args), dir);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  EXPECT_EQ(::kill(run.pid(), SIGINT), 0);
  const CliRun r = run.wait();
  EXPECT_EQ(r.status, 130) << r.err;
  EXPECT_NE(r.err.find("interrupted: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(file + ".partial"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / file));
  EXPECT_TRUE(std::filesystem::exists(dir / (file + ".partial")));
  return nlohmann::json::parse(read_text(dir / (file + ".partial")));
}

TEST(CliStudyInterrupt, MontecarloWritesOnlyFinishedRunsAndExits130) {
  const TempDir dir;
  // 200000 greedy runs of 50 fires last far longer than the wait.
  const std::string study = "montecarlo --fires 50 --uavs 3 --solver greedy --seed 4 --threads 1 ";
  const auto partial = interrupt_study(study + "--runs 200000 --json mc.json", dir, "mc.json");
  const auto& runs = partial["runs"];
  ASSERT_TRUE(runs.is_array());
  ASSERT_GT(runs.size(), 0u);
  ASSERT_LT(runs.size(), 200000u);
  const std::string n = std::to_string(runs.size());
  ASSERT_EQ(garst(study + "--runs " + n + " --json full.json -q", dir).status, 0);
  const auto full = nlohmann::json::parse(read_text(dir / "full.json"));
  EXPECT_EQ(runs, full["runs"]);
}

TEST(CliStudyInterrupt, CompareWritesOnlyFinishedRunsAndExits130) {
  const TempDir dir;
  // The memetic solver under an evaluation limit is deterministic; 1000 instances last
  // well beyond the wait (and are built in well under it).
  const std::string study =
      "compare --fires 12 --uavs 3 --seed 9 --solvers greedy,garst --evaluation-limit 20000 ";
  const auto partial = interrupt_study(study + "--instances 1000 --json cmp.json", dir, "cmp.json");
  const auto& runs = partial["runs"];
  ASSERT_TRUE(runs.is_array());
  ASSERT_GT(runs.size(), 0u);
  // Runs are instance-major; a full study of as many instances holds the same runs.
  const std::string instances = std::to_string((runs.size() + 1) / 2);
  ASSERT_EQ(garst(study + "--instances " + instances + " --json full.json", dir).status, 0);
  const auto full = nlohmann::json::parse(read_text(dir / "full.json"));
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const auto &cut = runs[k], &whole = full["runs"][k];
    EXPECT_FALSE(cut.value("info", nlohmann::json::object()).value("interrupted", false))
        << "run " << k;
    // Times differ from run to run, and gap_pct depends on the instance's other runs.
    for (const char* field : {"instance", "solver", "seed", "metrics", "routes"})
      EXPECT_EQ(cut.value(field, nlohmann::json()), whole.value(field, nlohmann::json()))
          << "run " << k << ", " << field;
  }
}

}  // namespace
}  // namespace garst::test
