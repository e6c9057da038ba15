// The dynamic generator (docs/model.md#dynamic-scenarios) against the laws it states: counts
// and report windows, the exponential spot distance (a statistical test with its margin), the
// static part unchanged, reproducibility; and the command line's checks.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include "garst/io/scenario_io.hpp"
#include "garst/model/generator.hpp"
#include "support/run.hpp"

namespace garst {
namespace {

// The parent index written in a spot fire's id "spot-<index>-of-<parent>".
std::size_t parent_of(const FireSpec& f, std::size_t index) {
  const std::string head = "spot-" + std::to_string(index) + "-of-";
  EXPECT_TRUE(f.id.starts_with(head)) << f.id;
  return std::stoul(f.id.substr(head.size()));
}

TEST(DynamicGenerator, FiresAtZeroThenLateFiresInTheWindowInReportOrder) {
  GeneratorOptions g;  // the paper's scale: 15 fires, 5 UAVs
  DynamicOptions d;    // 10 late fires over 600 s
  Rng rng(4);
  const ScenarioSpec spec = generate_dynamic_scenario(g, d, rng);
  ASSERT_EQ(spec.fires.size(), 25u);
  EXPECT_EQ(spec.name, "random-n15+10-m5");
  double previous = 0;
  for (std::size_t j = 0; j < spec.fires.size(); ++j) {
    const double t = spec.fires[j].appears_s;
    if (j < 15) {
      EXPECT_EQ(t, 0) << j;
      continue;
    }
    EXPECT_GT(t, 0) << j;
    EXPECT_LE(t, 600) << j;
    EXPECT_GE(t, previous) << j;
    previous = t;
    EXPECT_LT(parent_of(spec.fires[j], j), j);  // lit by a fire reported before it
    EXPECT_GE(*spec.fires[j].radius, 5);
    EXPECT_LT(*spec.fires[j].radius, 15);
    EXPECT_DOUBLE_EQ(spec.fires[j].initial_area,
                     std::numbers::pi * *spec.fires[j].radius * *spec.fires[j].radius);
  }
  // The fires at t = 0 and the UAVs are the static scenario of the same seed.
  Rng again(4);
  const ScenarioSpec flat = generate_scenario(g, again);
  for (std::size_t j = 0; j < 15; ++j) {
    EXPECT_EQ(spec.fires[j].x, flat.fires[j].x);
    EXPECT_EQ(spec.fires[j].radius, flat.fires[j].radius);
  }
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(spec.uavs[i].y, flat.uavs[i].y);
}

// 20 000 spot fires on a 10 000 km square (no clamping: every fire is ~5000 km from an edge on
// average, 40 000 mean distances; the test checks that none was clamped). For an exponential of
// mean d = 200 m: E[r] = d, sd of the mean d/sqrt(N) = 1.41 m; P(r > d) = 1/e = 0.3679, sd
// sqrt(p(1-p)/N) = 0.0034; a uniform direction has E[cos θ] = 0, sd 1/sqrt(2N) = 0.005. Margins:
// 5 sd each. The report times, N uniforms in (0, 600]: mean 300 s, sd 600/sqrt(12N) = 1.22 s.
TEST(DynamicGenerator, SpotDistancesAndTimesFollowTheStatedLaws) {
  GeneratorOptions g;
  g.fires = 50;
  g.width = g.height = 1e7;
  DynamicOptions d;
  d.late_fires = 20000;
  Rng rng(11);
  const ScenarioSpec spec = generate_dynamic_scenario(g, d, rng);
  const double n = d.late_fires;
  double sum_r = 0, beyond_mean = 0, sum_cos = 0, sum_t = 0;
  for (std::size_t j = 50; j < spec.fires.size(); ++j) {
    const FireSpec& parent = spec.fires[parent_of(spec.fires[j], j)];
    const double dx = spec.fires[j].x - parent.x, dy = spec.fires[j].y - parent.y;
    const double r = std::hypot(dx, dy);
    ASSERT_GT(spec.fires[j].x, 0);
    ASSERT_LT(spec.fires[j].x, 1e7);
    ASSERT_GT(spec.fires[j].y, 0);
    ASSERT_LT(spec.fires[j].y, 1e7);
    sum_r += r;
    beyond_mean += r > 200 ? 1 : 0;
    if (r > 0) sum_cos += dx / r;
    sum_t += spec.fires[j].appears_s;
  }
  EXPECT_NEAR(sum_r / n, 200, 5 * 200 / std::sqrt(n));
  EXPECT_NEAR(beyond_mean / n, std::exp(-1.0), 5 * std::sqrt(std::exp(-1.0) * 0.6321 / n));
  EXPECT_NEAR(sum_cos / n, 0, 5 / std::sqrt(2 * n));
  EXPECT_NEAR(sum_t / n, 300, 5 * 600 / std::sqrt(12 * n));
}

TEST(DynamicGenerator, SpotFiresStayInTheAreaAndTheSeedFixesTheScenario) {
  GeneratorOptions g;
  g.fires = 2;
  g.width = 100, g.height = 50;  // a mean jump of 200 m leaves it most of the time: redrawn
  DynamicOptions d;
  d.late_fires = 200;
  Rng rng(3);
  const ScenarioSpec spec = generate_dynamic_scenario(g, d, rng);
  for (const FireSpec& f : spec.fires)
    EXPECT_TRUE(f.x >= 0 && f.x <= 100 && f.y >= 0 && f.y <= 50) << f.x << "," << f.y;
  // At the paper's scale a spot that would leave the area is drawn again, not clamped onto its
  // edge (which 24.5 % of them would be: measured over 300 seeds), so none lies on the edge.
  int on_edge = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    Rng paper(seed);
    for (const FireSpec& f : generate_dynamic_scenario({}, {}, paper).fires)
      on_edge += f.x == 0 || f.x == 1000 || f.y == 0 || f.y == 1000;
  }
  EXPECT_EQ(on_edge, 0);
  // 1 m × 1 m and a mean jump of 1e7 m: no draw lands inside, so the 64th is clamped.
  g.width = g.height = 1;
  d.spot_distance = 1e7;
  Rng far(5);
  for (const FireSpec& f : generate_dynamic_scenario(g, d, far).fires)
    EXPECT_TRUE(f.x >= 0 && f.x <= 1 && f.y >= 0 && f.y <= 1) << f.x << "," << f.y;
  d.spot_distance = 200;
  g.width = 100, g.height = 50;
  Rng a(8), b(8), c(9);
  const std::string one = io::scenario_to_json(generate_dynamic_scenario(g, d, a)).dump();
  EXPECT_EQ(one, io::scenario_to_json(generate_dynamic_scenario(g, d, b)).dump());
  EXPECT_NE(one, io::scenario_to_json(generate_dynamic_scenario(g, d, c)).dump());
}

// L distinct UAVs lost, each in (0, W_loss]. Every set of L is equally likely, so each UAV is
// lost with probability L/M: over 4 000 seeds with L = 2 of M = 5, each UAV's count is
// 1 600 ± 5·sqrt(4000·0.4·0.6) = 1 600 ± 155.
TEST(DynamicGenerator, UavLossesAreDistinctUavsInTheLossWindow) {
  GeneratorOptions g;
  DynamicOptions d;
  d.uav_losses = 2;
  d.loss_window = 300;
  int lost_count[5] = {};
  for (std::uint64_t seed = 1; seed <= 4000; ++seed) {
    Rng rng(seed);
    const ScenarioSpec spec = generate_dynamic_scenario(g, d, rng);
    int lost = 0;
    for (std::size_t i = 0; i < spec.uavs.size(); ++i) {
      if (!spec.uavs[i].lost_s) continue;
      ++lost, ++lost_count[i];
      ASSERT_GT(*spec.uavs[i].lost_s, 0);
      ASSERT_LE(*spec.uavs[i].lost_s, 300);
      ASSERT_EQ(spec.uavs[i].available_s, 0);
    }
    ASSERT_EQ(lost, 2) << seed;
  }
  for (int count : lost_count) EXPECT_NEAR(count, 1600, 155);
  Rng rng(1);
  d.uav_losses = 5;
  const ScenarioSpec all = generate_dynamic_scenario(g, d, rng);
  EXPECT_EQ(all.name, "random-n15+10-m5-lost5");
  for (const UavSpec& u : all.uavs) EXPECT_TRUE(u.lost_s.has_value());
}

TEST(DynamicGenerator, CommandLineMakesThePaperScaleSet) {
  const test::TempDir dir;
  const std::string command = "generate --dynamic --fires 15 --uavs 5 --seed 1";
  const test::CliRun r = test::garst(command + " -o a.json", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(test::garst(command + " -o b.json", dir).status, 0);
  EXPECT_EQ(test::read_text(dir.file("a.json")), test::read_text(dir.file("b.json")));
  const ScenarioSpec spec = io::read_scenario_file(dir.file("a.json"));
  int at_zero = 0, later = 0;
  for (const FireSpec& f : spec.fires) (f.appears_s == 0 ? at_zero : later) += 1;
  EXPECT_EQ(at_zero, 15);
  EXPECT_EQ(later, 10);
  EXPECT_EQ(spec.uavs.size(), 5u);
  // Any dynamic option implies --dynamic; none of them gives the static scenario.
  ASSERT_EQ(
      test::garst("generate --fires 15 --uavs 5 --seed 1 --late-fires 4 -o c.json", dir).status, 0);
  EXPECT_EQ(io::read_scenario_file(dir.file("c.json")).fires.size(), 19u);
  ASSERT_EQ(test::garst("generate --fires 15 --uavs 5 --seed 1 -o d.json", dir).status, 0);
  EXPECT_EQ(test::read_text(dir.file("d.json")).find("appears_s"), std::string::npos);
  // Losses read back from the file.
  ASSERT_EQ(test::garst(command + " --uav-losses 2 --loss-window 120 -o e.json", dir).status, 0);
  int lost = 0;
  for (const UavSpec& u : io::read_scenario_file(dir.file("e.json")).uavs)
    if (u.lost_s) lost += *u.lost_s > 0 && *u.lost_s <= 120 ? 1 : 100;
  EXPECT_EQ(lost, 2);
}

TEST(DynamicGenerator, BadValuesExitTwoWithOneLine) {
  const test::TempDir dir;
  const std::string base = "generate --fires 15 --uavs 5 ";
  const std::pair<const char*, const char*> cases[] = {
      {"--late-fires -1",
       "error: --late-fires must be a count in [0, 9985] (with --fires 15; "
       "got -1)\n"},
      {"--late-fires 9986",
       "error: --late-fires must be a count in [0, 9985] (with --fires 15; "
       "got 9986)\n"},
      {"--appear-window 0", "error: --appear-window must be a time in (0, 1e9] s (got 0)\n"},
      {"--appear-window -60", "error: --appear-window must be a time in (0, 1e9] s (got -60)\n"},
      {"--loss-window 0", "error: --loss-window must be a time in (0, 1e9] s (got 0)\n"},
      {"--spot-distance 0", "error: --spot-distance must be a distance in (0, 1e7] m (got 0)\n"},
      {"--uav-losses 6", "error: --uav-losses must be a count in [0, 5] (the --uavs; got 6)\n"},
      {"--uav-losses -2", "error: --uav-losses must be a count in [0, 5] (the --uavs; got -2)\n"},
  };
  for (const auto& [options, message] : cases) {
    const test::CliRun r = test::garst(base + options + " -o x.json", dir);
    EXPECT_EQ(r.status, 2) << options;
    EXPECT_EQ(r.err, message) << options;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.json")));
}

}  // namespace
}  // namespace garst
