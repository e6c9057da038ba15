// Solver "exact" against an independent brute force: every assignment of fires to UAVs or to
// "unserved", every visiting order, each plan scored by the one evaluator.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numeric>
#include <string>

#include "garst/model/generator.hpp"
#include "garst/solvers/exact.hpp"
#include "garst/solvers/solver.hpp"
#include "garst/util/error.hpp"
#include "solvers/brute_force.hpp"
#include "support/run.hpp"

namespace garst {
namespace {

using testing::brute_force_optimum;

// Paper-style instance, optionally heterogeneous (per-UAV speed and quench rate, per-fire
// spread) and optionally with fast fires so that some cannot be reached in time.
Scenario tiny_instance(std::uint64_t seed, bool heterogeneous, bool fast_fires) {
  Rng rng(seed);
  GeneratorOptions o;
  o.fires = rng.uniform_int(1, 7);
  o.uavs = rng.uniform_int(1, 3);
  o.spread_rate = fast_fires ? rng.uniform(0.12, 0.2) : 0.07;
  ScenarioSpec spec = generate_scenario(o, rng);
  if (heterogeneous) {
    for (auto& u : spec.uavs) {
      u.speed = rng.uniform(8, 30);
      u.quench_rate = rng.uniform(12, 28);
    }
    for (auto& f : spec.fires) f.spread_rate = o.spread_rate * rng.uniform(0.6, 1.6);
  }
  return Scenario(std::move(spec));
}

void expect_matches_brute_force(const Scenario& s, const std::string& what) {
  Rng rng(1);
  const SolveResult r = ExactSolver().solve(s, rng, {});
  ASSERT_FALSE(validate_routes(s, r.routes).has_value()) << what;
  const Objective got = evaluate_objective(s, r.routes);
  const Objective want = brute_force_optimum(s);
  EXPECT_EQ(got.infeasible, want.infeasible) << what;
  EXPECT_NEAR(got.total_quench, want.total_quench, 1e-9 * std::max(1.0, want.total_quench)) << what;
  // What exact claims is what its routes evaluate to.
  EXPECT_TRUE(r.report.proven_optimal.value()) << what;
  EXPECT_EQ(r.report.extra.at("infeasible").get<int>(), got.infeasible) << what;
  EXPECT_NEAR(r.report.extra.at("total_quench_s").get<double>(), got.total_quench,
              1e-9 * std::max(1.0, got.total_quench))
      << what;
}

TEST(Exact, MatchesBruteForceOnPaperInstances) {
  for (std::uint64_t seed = 1; seed <= 150; ++seed)
    expect_matches_brute_force(tiny_instance(seed, false, false),
                               "paper seed " + std::to_string(seed));
}

TEST(Exact, MatchesBruteForceOnHeterogeneousInstances) {
  for (std::uint64_t seed = 1000; seed < 1150; ++seed)
    expect_matches_brute_force(tiny_instance(seed, true, false),
                               "hetero seed " + std::to_string(seed));
}

TEST(Exact, MatchesBruteForceWhenSomeFiresAreOutOfReach) {
  int with_infeasible = 0;
  for (std::uint64_t seed = 2000; seed < 2150; ++seed) {
    const Scenario s = tiny_instance(seed, seed % 2 == 0, true);
    expect_matches_brute_force(s, "fast seed " + std::to_string(seed));
    with_infeasible += brute_force_optimum(s).infeasible > 0;
  }
  EXPECT_GT(with_infeasible, 20);  // the family really exercises infeasibility
}

// Fires reported late and UAVs available late (docs/model.md#release-times): the DP's dominance
// argument still holds (waiting keeps starts monotone in the previous completion), so exact must
// still match the enumeration of every plan.
TEST(Exact, MatchesBruteForceWithReleaseTimes) {
  int waits = 0;
  for (std::uint64_t seed = 3000; seed < 3150; ++seed) {
    const Scenario base = tiny_instance(seed, seed % 2 == 0, seed % 3 == 0);
    ScenarioSpec spec = base.spec();
    Rng rng(seed);
    for (auto& f : spec.fires) f.appears_s = rng.bernoulli(0.5) ? rng.uniform(0, 600) : 0.0;
    for (auto& u : spec.uavs) u.available_s = rng.bernoulli(0.5) ? rng.uniform(0, 300) : 0.0;
    const Scenario s(std::move(spec));
    expect_matches_brute_force(s, "release seed " + std::to_string(seed));
    Rng solver_rng(1);
    for (const Task& t : evaluate(s, ExactSolver().solve(s, solver_rng, {}).routes).schedule)
      waits += t.feasible && t.start_s == s.appears(t.fire) && s.appears(t.fire) > 0;
  }
  EXPECT_GT(waits, 10);  // the family really has UAVs waiting for a report
}

// Wind-driven fires (docs/model.md#wind-driven-fires) keep the monotonicity rule the DP relies on,
// so exact must still match the enumeration; the winds are strong enough to change the plans.
TEST(Exact, MatchesBruteForceWithWindDrivenFires) {
  int changed = 0;
  for (std::uint64_t seed = 4000; seed < 4100; ++seed) {
    const Scenario calm = tiny_instance(seed, seed % 2 == 0, true);
    ScenarioSpec spec = calm.spec();
    Rng rng(seed);
    for (auto& f : spec.fires) {
      if (!rng.bernoulli(0.7)) continue;
      f.wind_speed = rng.uniform(0, 15);
      f.wind_from_deg = rng.uniform(0, 360);
    }
    const Scenario s(std::move(spec));
    expect_matches_brute_force(s, "wind seed " + std::to_string(seed));
    changed += !(brute_force_optimum(s).total_quench == brute_force_optimum(calm).total_quench);
  }
  EXPECT_GT(changed, 50);  // the wind really changes the optimum
}

// Hand-checkable case: one UAV, two fires; serving both in the better order is optimal.
// Fire 0 at (100, 0) and fire 1 at (200, 0), UAV at the origin, slow spread: going 0 then 1 flies
// 200 m in total while 1 then 0 flies 300 m and starts the second fire later; both orders are
// feasible, so exact must pick the cheaper, which evaluate_route tells apart.
TEST(Exact, PicksTheCheaperOrderOfTwoFires) {
  ScenarioSpec spec;
  spec.spread_rate = 0.01;
  spec.uavs = {{0, 0, {}, {}}};
  spec.fires = {{100, 0, 100, {}, {}}, {200, 0, 100, {}, {}}};
  const Scenario s(spec);
  const double forward = evaluate_route(s, 0, std::vector<int>{0, 1}).total_quench;
  const double backward = evaluate_route(s, 0, std::vector<int>{1, 0}).total_quench;
  ASSERT_LT(forward, backward);
  Rng rng(1);
  const SolveResult r = ExactSolver().solve(s, rng, {});
  EXPECT_EQ(r.routes, (Routes{{0, 1}}));
}

// Steps 2–3 (the group tables, the last UAV against them, the greedy incumbent) against a plain
// combination of exact's own per-UAV sets f_i: g_i(S) = min over T ⊆ S of g_{i−1}(S ∖ T) + f_i(T),
// then the lexicographic best over all S. Reduced cases (n ≤ 13) where this O(m·3^n) DP is quick,
// up to m = 5 so that both groups have two members.
Objective combine_uav_sets(const Scenario& s) {
  const int n = s.num_fires();
  const std::size_t size = std::size_t{1} << n;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> g(size, inf);
  g[0] = 0;
  for (int i = 0; i < s.num_uavs(); ++i) {
    std::vector<double> f(size, inf);
    f[0] = 0;
    for (const UavSetCost& c : exact_uav_sets(s, i)) f[c.mask] = c.cost;
    std::vector<double> next(size, inf);
    for (std::uint32_t S = 0; S < size; ++S)
      for (std::uint32_t T = S;; T = (T - 1) & S) {
        next[S] = std::min(next[S], g[S & ~T] + f[T]);
        if (T == 0) break;
      }
    g = std::move(next);
  }
  Objective best{(n + 1) * kPriorityUnit, n + 1, 0};
  for (std::uint32_t S = 0; S < size; ++S) {
    const int unserved = n - std::popcount(S);
    if (g[S] < inf) best = std::min(best, Objective{unserved * kPriorityUnit, unserved, g[S]});
  }
  return best;
}

TEST(Exact, MatchesACombinationOfItsOwnPerUavSets) {
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    const Scenario s =
        testing::generated(10 + static_cast<int>(seed % 4), 2 + static_cast<int>(seed % 4),
                           seed % 2 ? 0.07 : 0.1, seed);
    Rng rng(1);
    const Objective got = evaluate_objective(s, ExactSolver().solve(s, rng, {}).routes);
    const Objective want = combine_uav_sets(s);
    EXPECT_EQ(got.infeasible, want.infeasible) << "seed " << seed;
    EXPECT_NEAR(got.total_quench, want.total_quench, 1e-9 * std::max(1.0, want.total_quench))
        << "seed " << seed;
  }
}

// The integer program (combination 2, docs/exact.md#method) against the dense tables
// (combination 1) and against the plain combination above, on reduced cases: spread rates from
// the paper's 0.07 to 0.2 m/s so that on many of them not every fire can be served (the count
// stage decides), and with identical UAVs (many tied optima). Skipped in a build without CBC.
Objective solved_with(const Scenario& s, int combination) {
  ExactLimits limits;
  limits.combination = combination;
  Rng rng(1);
  const SolveResult r = ExactSolver(limits).solve(s, rng, {});
  EXPECT_FALSE(validate_routes(s, r.routes).has_value());
  EXPECT_TRUE(r.report.proven_optimal.value());
  const Objective o = evaluate_objective(s, r.routes);
  // What it claims is what its routes evaluate to.
  EXPECT_EQ(r.report.extra.at("infeasible").get<int>(), o.infeasible);
  EXPECT_NEAR(r.report.extra.at("total_quench_s").get<double>(), o.total_quench,
              1e-9 * std::max(1.0, o.total_quench));
  return o;
}

bool program_built() {
  ExactLimits limits;
  limits.combination = 2;
  Rng rng(1);
  try {
    ExactSolver(limits).solve(testing::generated(2, 1, 0.07, 1), rng, {});
    return true;
  } catch (const InputError&) {
    return false;
  }
}

Scenario with_identical_uavs(Scenario s) {
  ScenarioSpec spec = s.spec();
  for (auto& u : spec.uavs) u = spec.uavs.front();
  return Scenario(std::move(spec));
}

void expect_program_matches(const Scenario& s, const std::string& what, int& not_all_served) {
  const Objective program = solved_with(s, 2);
  const Objective tables = solved_with(s, 1);
  const Objective plain = combine_uav_sets(s);
  EXPECT_EQ(program.infeasible, tables.infeasible) << what;
  EXPECT_EQ(program.infeasible, plain.infeasible) << what;
  EXPECT_NEAR(program.total_quench, tables.total_quench, 1e-9 * std::max(1.0, tables.total_quench))
      << what;
  EXPECT_NEAR(program.total_quench, plain.total_quench, 1e-9 * std::max(1.0, plain.total_quench))
      << what;
  if (plain.infeasible > 0) ++not_all_served;
}

TEST(Exact, IntegerProgramMatchesTheTablesAndAPlainCombination) {
  if (!program_built()) GTEST_SKIP() << "built without CBC";
  int not_all_served = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const double spread = seed % 3 == 0 ? 0.07 : seed % 3 == 1 ? 0.12 : 0.2;
    const Scenario s = testing::generated(9 + static_cast<int>(seed % 4),
                                          2 + static_cast<int>(seed % 4), spread, seed);
    expect_program_matches(s, "seed " + std::to_string(seed), not_all_served);
    expect_program_matches(with_identical_uavs(s), "identical UAVs, seed " + std::to_string(seed),
                           not_all_served);
  }
  // The count stage was exercised: on many cases the optimum leaves fires unserved.
  EXPECT_GE(not_all_served, 10);
}

TEST(Exact, RefusesInstancesOutOfReach) {
  const Scenario s = testing::generated(8, 2, 0.07, 3);
  Rng rng(1);
  ExactLimits few_fires;
  few_fires.max_fires = 7;
  EXPECT_THROW(ExactSolver(few_fires).solve(s, rng, {}), InputError);
  ExactLimits few_labels;
  few_labels.max_labels = 5;
  EXPECT_THROW(ExactSolver(few_labels).solve(s, rng, {}), InputError);
  ExactLimits little_work;
  little_work.max_work = 10;
  EXPECT_THROW(ExactSolver(little_work).solve(s, rng, {}), InputError);
}

TEST(Exact, WithATimeLimitReturnsValidRoutesNotProven) {
  const Scenario s = testing::generated(8, 2, 0.07, 4);
  ExactLimits few_labels;
  few_labels.max_labels = 5;
  SolveOptions options;
  options.time_limit_s = 30;
  Rng rng(1);
  const SolveResult r = ExactSolver(few_labels).solve(s, rng, options);
  EXPECT_FALSE(validate_routes(s, r.routes).has_value());
  EXPECT_FALSE(r.report.proven_optimal.value());
  const Objective o_eval = evaluate_objective(s, r.routes);
  EXPECT_EQ(r.report.extra.at("infeasible").get<int>(), o_eval.infeasible);
}

// The clock itself: an n = 15 instance cannot be solved in a microsecond, so the solver must
// give up on time (not on its limits) and still return a valid plan.
TEST(Exact, TimeLimitStopsTheSearch) {
  const Scenario s = testing::generated(15, 5, 0.07, 5);
  SolveOptions options;
  options.time_limit_s = 1e-6;
  Rng rng(1);
  const SolveResult r = ExactSolver().solve(s, rng, options);
  EXPECT_FALSE(validate_routes(s, r.routes).has_value());
  EXPECT_FALSE(r.report.proven_optimal.value());
  EXPECT_EQ(r.report.extra.at("reason").get<std::string>(), "time limit reached");
}

// A valid instance that exact refuses: exit 3 (a refusal, docs/cli.md#exit-status), not 2 (bad
// input), with one line that says why.
TEST(Exact, IsRegisteredAndTheCliExitsWith3WhenOutOfReach) {
  EXPECT_EQ(make_solver("exact")->name(), "exact");
  const test::TempDir dir;
  ASSERT_EQ(test::garst("generate --fires 30 --uavs 2 -o big.json", dir).status, 0);
  const test::CliRun r = test::garst("solve big.json --solver exact -q -o out.json", dir);
  EXPECT_EQ(r.status, 3);
  EXPECT_EQ(r.err.rfind("error: exact: instance out of reach (30 fires (at most 26", 0), 0U)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.json"));
}

}  // namespace
}  // namespace garst
