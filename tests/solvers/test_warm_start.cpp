// Every solver and its warm start (SolveOptions::initial_routes) and evaluation budget
// (SolveOptions::evaluation_limit): never worse than the initial plan, the optimum kept when
// given, a budget that stops the run where the report says and whatever the thread count.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>

#include "garst/solvers/memetic.hpp"
#include "garst/solvers/solver.hpp"
#include "solvers/brute_force.hpp"

namespace garst {
namespace {

using testing::brute_force_optimum;
using testing::generated;
using testing::same_objective;

// A valid plan drawn independently of every solver: each fire goes to a random UAV or (one time
// in five) to none, each route in random order.
Routes random_valid_plan(const Scenario& s, Rng& rng) {
  Routes routes(s.num_uavs());
  for (int f = 0; f < s.num_fires(); ++f)
    if (!rng.bernoulli(0.2)) routes[rng.below(routes.size())].push_back(f);
  for (auto& route : routes) rng.shuffle(std::span<int>(route));
  return routes;
}

SolveResult solve_with(const std::string& solver, const Scenario& s, std::uint64_t seed,
                       const SolveOptions& options) {
  Rng rng(seed);
  return make_solver(solver)->solve(s, rng, options);
}

class WarmStart : public ::testing::TestWithParam<std::string> {};

// The optimum as initial plan: the solver returns a plan as good (not better: that would be a
// bug in the solver, the evaluator or the oracle). The optimum is brute force's, independent of
// the exact solver that produced the plan. Cold, `random` and `cbba` miss it on most of these.
TEST_P(WarmStart, KeepsTheOptimumGivenAsInitialPlan) {
  int cases = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const int fires = 5 + static_cast<int>(seed % 3), uavs = 2 + static_cast<int>(seed % 2);
    const Scenario s = generated(fires, uavs, seed % 2 ? 0.07 : 0.12, seed);
    const Objective optimum = brute_force_optimum(s);
    SolveOptions options;
    options.initial_routes = solve_with("exact", s, 1, {}).routes;
    ASSERT_TRUE(same_objective(evaluate_objective(s, *options.initial_routes), optimum));
    for (std::uint64_t solver_seed = 1; solver_seed <= 3; ++solver_seed, ++cases) {
      const SolveResult r = solve_with(GetParam(), s, solver_seed, options);
      ASSERT_FALSE(validate_routes(s, r.routes).has_value());
      EXPECT_TRUE(same_objective(evaluate_objective(s, r.routes), optimum))
          << "seed " << seed << ", solver seed " << solver_seed;
    }
  }
  EXPECT_EQ(cases, 18);
}

// A random valid plan (some fires in no route): never a worse result.
TEST_P(WarmStart, NeverReturnsWorseThanARandomInitialPlan) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const int fires = 6 + static_cast<int>(seed % 7), uavs = 1 + static_cast<int>(seed % 4);
    const Scenario s = generated(fires, uavs, seed % 2 ? 0.07 : 0.12, 100 + seed);
    Rng plan_rng(seed);
    SolveOptions options;
    options.initial_routes = random_valid_plan(s, plan_rng);
    const Objective initial = evaluate_objective(s, *options.initial_routes);
    const SolveResult r = solve_with(GetParam(), s, seed, options);
    ASSERT_FALSE(validate_routes(s, r.routes).has_value());
    EXPECT_FALSE(initial < evaluate_objective(s, r.routes)) << "seed " << seed;
  }
}

TEST_P(WarmStart, AnInvalidInitialPlanIsAProgrammingError) {
  const Scenario s = generated(5, 2, 0.07, 1);
  SolveOptions options;
  options.initial_routes = Routes{{0, 1, 0}, {}};  // fire 0 twice in one route
  EXPECT_THROW(solve_with(GetParam(), s, 1, options), std::invalid_argument);
  options.initial_routes = Routes{{0, 5}, {}};  // no fire 5
  EXPECT_THROW(solve_with(GetParam(), s, 1, options), std::invalid_argument);
  options.initial_routes = Routes{{0}};  // one route for two UAVs
  EXPECT_THROW(solve_with(GetParam(), s, 1, options), std::invalid_argument);
}

// A warm start with crews (a fire in two routes) is refused by the searches that keep one UAV per
// fire; memetic with crews takes it as the floor of its crew moves.
TEST_P(WarmStart, AWarmStartWithCrewsIsRefusedUnlessCrewsArePlanned) {
  const Scenario s = generated(5, 2, 0.07, 1);
  SolveOptions options;
  options.initial_routes = Routes{{0, 1}, {1}};
  EXPECT_THROW(solve_with(GetParam(), s, 1, options), RefusedError);
  if (GetParam() != "memetic") return;
  Rng rng(1);
  const SolveResult r = make_solver("memetic", {{"crews", true}})->solve(s, rng, options);
  EXPECT_FALSE(evaluate_objective(s, *options.initial_routes) < evaluate_objective(s, r.routes));
}

INSTANTIATE_TEST_SUITE_P(AllSolvers, WarmStart, ::testing::ValuesIn(solver_names()),
                         [](const ::testing::TestParamInfo<std::string>& c) { return c.param; });

// The evaluation budget: how far past the limit each solver may go (its docs say why).
// memetic, random and cbba cut their last batch, draw or round to stay within the limit; garst
// finishes the generation under way: at most 2 children and 2 mutants per pair of its 10
// parents, 4·C(10, 2) = 180. (Its initial population, up to 10·200 draws, is always made whole:
// the limit here is above that.)
struct BudgetCase {
  std::string solver;
  std::int64_t limit, slack;
};

class EvaluationLimit : public ::testing::TestWithParam<BudgetCase> {};

TEST_P(EvaluationLimit, StopsWithinTheLimitAndRepeats) {
  const BudgetCase c = GetParam();
  const Scenario s = generated(30, 5, 0.07, 7);
  SolveOptions options;
  options.evaluation_limit = c.limit;
  const SolveResult first = solve_with(c.solver, s, 3, options);
  ASSERT_TRUE(first.report.evaluations.has_value());
  EXPECT_LE(*first.report.evaluations, c.limit + c.slack);
  EXPECT_GE(*first.report.evaluations, c.limit - c.slack);
  EXPECT_TRUE(first.report.stopped_by_evaluation_limit);
  EXPECT_FALSE(first.report.stopped_by_time_limit);
  EXPECT_EQ(solve_with(c.solver, s, 3, options).routes, first.routes);

  // A budget larger than the run needs changes nothing.
  SolveOptions unlimited;
  const SolveResult free_run = solve_with(c.solver, s, 3, unlimited);
  ASSERT_TRUE(free_run.report.evaluations.has_value());
  options.evaluation_limit = *free_run.report.evaluations + c.slack + 1;
  const SolveResult roomy = solve_with(c.solver, s, 3, options);
  EXPECT_EQ(roomy.routes, free_run.routes);
  EXPECT_FALSE(roomy.report.stopped_by_evaluation_limit);
}

// cbba: 5 UAVs build 5 bundles a round, so a limit of 12 allows 2 rounds (10 builds).
INSTANTIATE_TEST_SUITE_P(Searching, EvaluationLimit,
                         ::testing::Values(BudgetCase{"memetic", 60, 0},
                                           BudgetCase{"garst", 2500, 180},
                                           BudgetCase{"random", 777, 0}, BudgetCase{"cbba", 12, 2}),
                         [](const ::testing::TestParamInfo<BudgetCase>& c) {
                           return c.param.solver;
                         });

// Every registered solver, the list read from the registry: one that scores plans stops on an
// evaluation limit well below what its run takes, says so in its report and counts no more than
// the limit allows (garst: its initial population, made whole, spends this one, so it begins no
// generation); only a construction (greedy) and the proof (exact, which scores no plans:
// docs/exact.md) take none, and say nothing. A new solver fails here until it asks its
// SolveBudget (solvers/budget.hpp) or is named below with the reason.
TEST(EvaluationLimit, EveryRegisteredSolverStopsOnItWithTheFlagSet) {
  const std::set<std::string> takes_none{"exact", "greedy"};
  const Scenario s = generated(20, 4, 0.07, 9);
  int stopped = 0;
  for (const std::string& name : solver_names()) {
    SCOPED_TRACE(name);
    SolveOptions options;
    options.evaluation_limit = 8;
    const SolveResult r = solve_with(name, s, 2, options);
    ASSERT_FALSE(validate_routes(s, r.routes).has_value());
    EXPECT_FALSE(r.report.stopped_by_time_limit);
    EXPECT_FALSE(r.report.interrupted);
    if (takes_none.count(name)) {
      EXPECT_FALSE(r.report.stopped_by_evaluation_limit);
      continue;
    }
    ++stopped;
    EXPECT_TRUE(r.report.stopped_by_evaluation_limit);
    ASSERT_TRUE(r.report.evaluations.has_value());
    if (name == "garst")
      EXPECT_EQ(r.report.iterations, 0);
    else
      EXPECT_LE(*r.report.evaluations, 8);
    // The limit cut the run short: without it the same solver scores more.
    const SolveResult free_run = solve_with(name, s, 2, {});
    EXPECT_FALSE(free_run.report.stopped_by_evaluation_limit);
    EXPECT_GT(free_run.report.evaluations.value_or(0), *r.report.evaluations);
  }
  EXPECT_EQ(stopped, static_cast<int>(solver_names().size() - takes_none.size()));
}

// memetic searches its children in parallel from 100 fires: with a budget instead of a clock,
// the plan must not depend on the thread count.
TEST(EvaluationLimit, MemeticGivesTheSameRoutesOnOneAndTwoThreads) {
  const Scenario s = generated(120, 10, 0.07, 11);
  SolveOptions options;
  options.evaluation_limit = 45;
  options.threads = 1;
  const SolveResult one = solve_with("memetic", s, 5, options);
  options.threads = 2;
  const SolveResult two = solve_with("memetic", s, 5, options);
  EXPECT_EQ(one.routes, two.routes);
  EXPECT_EQ(one.report.evaluations, 45);
  EXPECT_EQ(two.report.evaluations, 45);
  EXPECT_TRUE(two.report.stopped_by_evaluation_limit);
}

// The point of a warm start: from a good plan (memetic's after 200 evaluations), a re-plan at a
// small budget (30 evaluations: the greedy plan, 25 start plans, 4 children) beats a cold start
// at that budget. Measured: warm better by the lexicographic objective on all of these 8 seeds
// (and of 12), every fire served by both, mean quench 0.93 % lower (1.1 % over 12 seeds). Asked
// here: better on at least 7 of 8 seeds and a mean quench at least 0.5 % lower.
TEST(WarmStartAtASmallBudget, BeatsAColdStart) {
  const int seeds = 8;
  int wins = 0;
  double warm_quench = 0, cold_quench = 0;
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    const Scenario s = generated(40, 8, 0.07, 200 + seed);
    SolveOptions options;
    options.evaluation_limit = 200;
    const Routes good = solve_with("memetic", s, seed + 1000, options).routes;
    options.evaluation_limit = 30;
    const Objective cold = evaluate_objective(s, solve_with("memetic", s, seed, options).routes);
    options.initial_routes = good;
    const Objective warm = evaluate_objective(s, solve_with("memetic", s, seed, options).routes);
    wins += warm < cold;
    warm_quench += warm.total_quench;
    cold_quench += cold.total_quench;
  }
  std::printf("warm beats cold on %d/%d seeds; mean quench %.2f s warm, %.2f s cold\n", wins, seeds,
              warm_quench / seeds, cold_quench / seeds);
  EXPECT_GE(wins, 7);
  EXPECT_LE(warm_quench, 0.995 * cold_quench);
}

}  // namespace
}  // namespace garst
