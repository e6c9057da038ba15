// The lower bound of docs/bound.md against independent derivations: a brute force over every
// plan (per number of served fires), the exact solver on tight instances, every solver's plan,
// and a hand computation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "garst/model/generator.hpp"
#include "garst/model/physics.hpp"
#include "garst/solvers/bound.hpp"
#include "garst/solvers/exact.hpp"
#include "garst/solvers/solver.hpp"
#include "solvers/brute_force.hpp"
#include "solvers/random_instance.hpp"
#include "support/run.hpp"

namespace garst {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using testing::random_small_instance;  // solvers/random_instance.hpp

// Least total quench time of any plan serving exactly q fires, for every q (inf: impossible),
// by enumerating every assignment of fires to UAVs or to nobody and every order of each route;
// a route counts only when all its tasks are feasible (a late task serves nothing, so a plan
// with one is a plan serving fewer fires).
std::vector<double> brute_force_least_quench_per_count(const Scenario& s) {
  const int n = s.num_fires(), m = s.num_uavs();
  const std::vector<std::vector<double>> best = testing::least_quench_per_uav_set(s);
  std::vector<double> least(n + 1, kInf);
  std::vector<int> owner(n, 0);
  for (;;) {
    std::vector<unsigned> sets(m, 0);
    int served = 0;
    for (int j = 0; j < n; ++j)
      if (owner[j] < m) sets[owner[j]] |= 1u << j, ++served;
    double total = 0;
    for (int i = 0; i < m; ++i) total += best[i][sets[i]];
    least[served] = std::min(least[served], total);
    int j = 0;
    while (j < n && ++owner[j] > m) owner[j++] = 0;
    if (j == n) break;
  }
  return least;
}

TEST(Bound, NeverAboveTheLeastQuenchOfAnyServedCount) {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const Scenario s = random_small_instance(seed, 6, 3, seed % 2 == 0, seed % 3 == 0);
    const std::vector<double> least = brute_force_least_quench_per_count(s);
    const PlanBound b = plan_lower_bound(s);
    int most = 0;
    for (int q = 0; q <= s.num_fires(); ++q) {
      if (least[q] == kInf) continue;
      most = q;
      EXPECT_LE(b.quench_for(q), least[q]) << "seed " << seed << " q " << q;
    }
    EXPECT_LE(b.unserved_at_least, s.num_fires() - most) << "seed " << seed;
  }
}

TEST(Bound, NeverAboveTheExactOptimumOnTightInstances) {
  int better_than_trivial = 0, with_unserved = 0;
  for (std::uint64_t seed = 500; seed < 800; ++seed) {
    const Scenario s = random_small_instance(seed, 11, 4, seed % 4 != 0, seed % 5 == 0);
    Rng rng(1);
    const Objective opt = evaluate_objective(s, ExactSolver().solve(s, rng, {}).routes);
    const PlanBound b = plan_lower_bound(s);
    const int served = s.num_fires() - opt.infeasible;
    EXPECT_LE(b.unserved_at_least, opt.infeasible) << "seed " << seed;
    EXPECT_LE(b.quench_for(served), opt.total_quench) << "seed " << seed;
    // The trivial bound is valid too and never stronger than the relaxation's per-UAV slots
    // (slot 1 of each UAV is exactly the trivial bound's choice).
    const PlanBound t = plan_lower_bound(s, BoundMethod::trivial);
    EXPECT_LE(t.quench_for(served), opt.total_quench) << "seed " << seed;
    better_than_trivial += b.quench_for(served) > t.quench_for(served) * 1.05;
    with_unserved += opt.infeasible > 0;
  }
  EXPECT_GT(better_than_trivial, 100);  // a regression to the trivial bound fails here
  EXPECT_GT(with_unserved, 30);         // the tight family really leaves fires out
}

TEST(Bound, NeverAboveAnySolversPlan) {
  for (std::uint64_t seed = 900; seed < 912; ++seed) {
    Rng draw(seed);
    GeneratorOptions o;
    o.fires = draw.uniform_int(10, 40);
    o.uavs = draw.uniform_int(2, 6);
    o.spread_rate = draw.uniform(0.07, 0.12);
    const Scenario s(generate_scenario(o, draw));
    const PlanBound b = plan_lower_bound(s);
    for (const std::string& name : solver_names()) {
      if (name == "exact") continue;  // covered above; out of reach at these sizes
      SolveOptions options;
      options.evaluation_limit = 3000;
      Rng rng(seed);
      const Objective plan =
          evaluate_objective(s, make_solver(name)->solve(s, rng, options).routes);
      EXPECT_LE(b.unserved_at_least, plan.infeasible) << name << " seed " << seed;
      EXPECT_LE(b.quench_for(s.num_fires() - plan.infeasible), plan.total_quench)
          << name << " seed " << seed;
      const PlanCertificate c = certify(s, b, plan);
      EXPECT_GE(c.gap, 0.0) << name;
      EXPECT_LT(c.gap, 1.0) << name;
    }
  }
}

// Hand computation. One UAV at the origin (speed 20 m/s), fire 0 at (100, 0), fire 1 at
// (200, 0), slow spread. Alone, fire 0 is reached at 5 s; the bound is its quench then.
// Both: slot 1 of fire 0 costs Q0(5); slot 2 of fire 1 starts no earlier than the least duration
// of one other task (fire 0: min(flight 5 s, nearest inbound 5 s) + Q0(5)) plus the nearest
// inbound flight into fire 1 (5 s), i.e. 10 + Q0(5): exactly the route 0 → 1, the optimum.
TEST(Bound, EqualsAHandComputationOnOneAndTwoFires) {
  ScenarioSpec spec;
  spec.spread_rate = 0.01;
  spec.uavs = {{0, 0, {}, {}}};
  spec.fires = {{100, 0, 100, {}, {}}};
  const auto quench = [&](const Scenario& s, int fire, double t) {
    return physics::quench_time(s.area_at(fire, t), s.quench_rate(0), s.spread_rate(fire));
  };
  const Scenario one(spec);
  const double q0 = quench(one, 0, 5.0);
  EXPECT_NEAR(plan_lower_bound(one).quench_for(1), q0, 1e-9 * q0);

  spec.fires.push_back({200, 0, 100, {}, {}});
  const Scenario two(spec);
  const double forward = quench(two, 0, 5.0) + quench(two, 1, 10.0 + quench(two, 0, 5.0));
  const double forward_evaluated = evaluate_route(two, 0, std::vector<int>{0, 1}).total_quench;
  ASSERT_NEAR(forward, forward_evaluated, 1e-9 * forward);
  const PlanBound b = plan_lower_bound(two);
  EXPECT_EQ(b.unserved_at_least, 0);
  EXPECT_NEAR(b.quench_for(2), forward, 1e-9 * forward);
  EXPECT_NEAR(b.quench_for(1), q0, 1e-9 * q0);  // the cheapest single fire
  EXPECT_EQ(b.quench_for(3), kInf);
}

Scenario twenty_fires_two_uavs() {
  Rng rng(7);
  GeneratorOptions o;
  o.fires = 20;
  o.uavs = 2;
  return Scenario(generate_scenario(o, rng));
}

// Many fires, few UAVs: the relaxation sees that each UAV takes its fires one after another.
TEST(Bound, IsFarAboveTheTrivialBoundWhenFiresOutnumberUavs) {
  const Scenario s = twenty_fires_two_uavs();
  const PlanBound b = plan_lower_bound(s), t = plan_lower_bound(s, BoundMethod::trivial);
  const int q = s.num_fires() - b.unserved_at_least;
  EXPECT_GT(b.quench_for(q), 1.5 * t.quench_for(q));
}

// Past its work limit the relaxation gives exactly the trivial bound, named so; within it, the
// limit changes nothing (a count of tasks, so the same on every machine).
TEST(Bound, PastItsWorkLimitItIsTheTrivialBound) {
  const Scenario s = twenty_fires_two_uavs();
  const PlanBound full = plan_lower_bound(s), t = plan_lower_bound(s, BoundMethod::trivial);
  const PlanBound cut = plan_lower_bound(s, BoundMethod::relaxation, 10);
  EXPECT_EQ(cut.method, "trivial (past the slot bound's work limit)");
  EXPECT_EQ(cut.unserved_at_least, t.unserved_at_least);
  EXPECT_EQ(cut.quench_at_least, t.quench_at_least);
  // 2 UAVs × at most 20 positions × 20 fires × 2 tasks: the limit is never reached.
  const PlanBound roomy = plan_lower_bound(s, BoundMethod::relaxation, 2 * 20 * 20 * 2);
  EXPECT_EQ(roomy.method, full.method);
  EXPECT_EQ(roomy.quench_at_least, full.quench_at_least);
  EXPECT_NE(full.method.rfind("trivial", 0), 0u);
}

// solve writes the certificate into the solution file and the summary: below exact's optimal
// plan, with the gap computed from the two.
TEST(Bound, SolveReportsItInTheSolutionFileAndTheSummary) {
  const test::TempDir dir;
  ASSERT_EQ(test::garst("generate --fires 8 --uavs 2 --seed 3 -o s.json", dir).status, 0);
  const test::CliRun run = test::garst("solve s.json --solver exact -o out.json", dir);
  ASSERT_EQ(run.status, 0) << run.err;
  // The route bound (docs/bound.md#the-route-bound) is the stronger one here when built with CLP.
  const std::string method = route_bound_available() ? "routes" : "slots-per-uav";
  EXPECT_NE(run.out.find("bound (" + method + "): at least 0 unserved"), std::string::npos)
      << run.out;
  const nlohmann::json doc = nlohmann::json::parse(test::read_text(dir / "out.json"));
  const nlohmann::json& bound = doc.at("bound");
  const double quench = doc.at("metrics").at("total_quench_time_s").get<double>();
  EXPECT_LE(bound.at("unserved_at_least").get<int>(),
            doc.at("metrics").at("infeasible").get<int>());
  EXPECT_LE(bound.at("quench_time_s_at_least").get<double>(), quench);
  EXPECT_GT(bound.at("quench_time_s_at_least").get<double>(), 0.0);
  EXPECT_NEAR(bound.at("gap").get<double>(),
              (quench - bound.at("quench_time_s_at_least").get<double>()) / quench, 1e-12);
  EXPECT_EQ(bound.at("method").get<std::string>(), method);
}

}  // namespace
}  // namespace garst
