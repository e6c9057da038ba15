// `garst montecarlo --online` and `garst compare --online`: studies whose runs are simulated
// missions, with the clairvoyant plan's figures beside them.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/run.hpp"

namespace garst::test {
namespace {

using nlohmann::json;

std::pair<int, double> objective(const json& metrics) {
  return {metrics["infeasible"].get<int>(), metrics["total_quench_time_s"].get<double>()};
}

// With no event (a static scenario) a mission executes its first plan, the solver's plan: the
// online study's runs must be the static study's, run by run, whatever the policy. (Can fail:
// a mission that re-planned, or executed a plan differently, would differ.)
TEST(CliOnlineStudies, WithoutEventsAnOnlineMonteCarloIsTheStaticOne) {
  const TempDir dir;
  const std::string common = "montecarlo --fires 8 --uavs 3 --runs 4 --seed 5 --solver memetic -q ";
  ASSERT_EQ(garst(common + "--json static.json", dir).status, 0);
  for (const char* policy : {"reoptimise", "insert", "none"}) {
    const CliRun r = garst(common + "--online " + policy + " --json online.json", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("(clairvoyant)"), std::string::npos);
    const json a = json::parse(read_text(dir / "static.json"));
    const json b = json::parse(read_text(dir / "online.json"));
    ASSERT_EQ(a["runs"].size(), b["runs"].size());
    for (std::size_t k = 0; k < a["runs"].size(); ++k) {
      const auto expected = objective(a["runs"][k]["metrics"]);
      const auto got = objective(b["runs"][k]["metrics"]);
      EXPECT_EQ(expected.first, got.first) << policy << " run " << k;
      // The same quenches, summed in another order (per task rather than per route).
      EXPECT_NEAR(expected.second, got.second, 1e-9 * expected.second) << policy << " run " << k;
      ASSERT_TRUE(b["runs"][k].contains("clairvoyant"));
    }
    ASSERT_TRUE(b["rows"][0].contains("clairvoyant"));
  }
}

// Without losses no mission beats its clairvoyant plan, which starts from what the mission did
// (docs/dynamic.md#the-clairvoyant-plan); and the CSV carries the two clairvoyant columns.
TEST(CliOnlineStudies, CompareOfDynamicMissionsNeverBeatsTheClairvoyantPlan) {
  const TempDir dir;
  const CliRun r = garst(
      "compare --fires 10 --uavs 3 --instances 4 --seed 2 --spread-rate 0.1 --dynamic "
      "--late-fires 6 --solvers memetic,greedy,cbba --online reoptimise --json c.json --csv c.csv",
      dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json doc = json::parse(read_text(dir / "c.json"));
  ASSERT_EQ(doc["runs"].size(), 12u);
  for (const auto& run : doc["runs"]) {
    ASSERT_TRUE(run.contains("clairvoyant")) << run.dump();
    const auto online = objective(run["metrics"]), known = objective(run["clairvoyant"]);
    EXPECT_LE(known.first, online.first) << run["instance"] << " " << run["solver"];
    if (known.first == online.first) {
      EXPECT_LE(known.second, online.second + 1e-6) << run["instance"] << " " << run["solver"];
    }
  }
  const std::string csv = read_text(dir / "c.csv");
  EXPECT_NE(csv.find("clairvoyant_infeasible,clairvoyant_total_quench_time_s\n"),
            std::string::npos);
}

TEST(CliOnlineStudies, AnUnknownPolicyIsRefused) {
  const TempDir dir;
  const CliRun r = garst("montecarlo --fires 5 --runs 1 -q --online sometimes", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--online"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace garst::test
