// Solver "exact" with crews (docs/exact.md#crews) against the brute force over every plan with
// crews (solvers/brute_force.hpp: every route of every UAV, each plan scored whole by the
// evaluator), on tiny instances whose fires are partly too large for one UAV; its refusals and
// its stops.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "garst/model/generator.hpp"
#include "garst/schedule/crews.hpp"
#include "garst/solvers/exact.hpp"
#include "garst/solvers/solver.hpp"
#include "garst/util/error.hpp"
#include "solvers/brute_force.hpp"
#include "support/run.hpp"

namespace garst::exact_crews_test {
namespace {

using testing::crew_instance;

ExactLimits with_crews() {
  ExactLimits limits;
  limits.crews = true;
  return limits;
}

struct Tally {
  int instances = 0, crews_help = 0;
};

void expect_optimal(const Scenario& s, const std::string& what, Tally& t) {
  Rng rng(1);
  const SolveResult r = ExactSolver(with_crews()).solve(s, rng, {});
  ASSERT_FALSE(validate_routes(s, r.routes).has_value()) << what;
  EXPECT_FALSE(crew_deadlock(s, r.routes).has_value()) << what;
  EXPECT_TRUE(r.report.proven_optimal.value()) << what;
  const Objective got = evaluate_objective(s, r.routes);
  const Objective want = testing::brute_force_crew_optimum(s);
  EXPECT_TRUE(testing::same_objective(got, want))
      << what << ": " << got.unserved_weight << " " << got.total_quench << " against "
      << want.unserved_weight << " " << want.total_quench;
  // Never worse than without crews, whose optimum is the single-UAV brute force's.
  Rng rng2(1);
  const Objective single = evaluate_objective(s, ExactSolver().solve(s, rng2, {}).routes);
  EXPECT_TRUE(testing::same_objective(single, testing::brute_force_optimum(s))) << what;
  EXPECT_FALSE(single < got) << what;
  // What it claims is what its routes evaluate to.
  EXPECT_EQ(r.report.extra.at("infeasible").get<int>(), got.infeasible) << what;
  EXPECT_DOUBLE_EQ(r.report.extra.at("total_quench_s").get<double>(), got.total_quench) << what;
  ++t.instances;
  t.crews_help += want < single;
}

TEST(ExactCrews, MatchesTheBruteForceOverCrewsAndOrders) {
  Tally two, three, weighted;
  for (std::uint64_t seed = 100; seed < 124; ++seed)
    expect_optimal(crew_instance(4, 2, seed), "n = 4, m = 2, seed " + std::to_string(seed), two);
  for (std::uint64_t seed = 100; seed < 108; ++seed)
    expect_optimal(crew_instance(3, 3, seed), "n = 3, m = 3, seed " + std::to_string(seed), three);
  for (std::uint64_t seed = 200; seed < 208; ++seed)
    expect_optimal(crew_instance(4, 2, seed, true), "priorities, seed " + std::to_string(seed),
                   weighted);
  std::printf(
      "exact with crews: crews beat every single-UAV plan on %d of %d (n = 4, m = 2), "
      "%d of %d (n = 3, m = 3), %d of %d (with priorities)\n",
      two.crews_help, two.instances, three.crews_help, three.instances, weighted.crews_help,
      weighted.instances);
  // The set has instances where crews matter, so a solver that planned one UAV per fire fails.
  EXPECT_GE(two.crews_help, 5);
  EXPECT_GE(three.crews_help, 2);
}

TEST(ExactCrews, OneUavIsTheSingleUavOptimum) {
  const Scenario s = crew_instance(5, 1, 7);
  Rng rng(1);
  const SolveResult r = ExactSolver(with_crews()).solve(s, rng, {});
  EXPECT_TRUE(r.report.proven_optimal.value());
  EXPECT_TRUE(
      testing::same_objective(evaluate_objective(s, r.routes), testing::brute_force_optimum(s)));
}

TEST(ExactCrews, RefusesWhatItCannotProveAndSaysTheLimit) {
  const Scenario s = crew_instance(8, 3, 1);
  Rng rng(1);
  try {
    ExactSolver(with_crews()).solve(s, rng, {});
    ADD_FAILURE() << "exact with crews took n = 8, m = 3";
  } catch (const RefusedError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("8 fires and 3 UAVs"), std::string::npos) << what;
    EXPECT_NE(what.find("max_crew_plans"), std::string::npos) << what;
  }
  // From the command line: exit 3, one line.
  const test::TempDir dir;
  ASSERT_EQ(test::garst("generate --fires 8 --uavs 3 -o s.json", dir).status, 0);
  const test::CliRun cli =
      test::garst("solve s.json --solver exact --option crews=true -q -o out.json", dir);
  EXPECT_EQ(cli.status, 3) << cli.err;
  EXPECT_EQ(cli.err.rfind("error: exact: with crews, instance out of reach (8 fires", 0), 0u)
      << cli.err;
  EXPECT_EQ(cli.err.find('\n'), cli.err.size() - 1) << cli.err;
}

// A stopped search: a valid plan without crews waiting on each other, and no claim.
void expect_unproven(const Scenario& s, const SolveResult& r) {
  EXPECT_FALSE(validate_routes(s, r.routes).has_value());
  EXPECT_FALSE(crew_deadlock(s, r.routes).has_value());
  EXPECT_FALSE(r.report.proven_optimal.value());
}

TEST(ExactCrews, AnEvaluationLimitStopsItWithoutAClaim) {
  const Scenario s = crew_instance(4, 2, 101);
  SolveOptions options;
  options.evaluation_limit = 10;
  Rng rng(1);
  const SolveResult r = ExactSolver(with_crews()).solve(s, rng, options);
  expect_unproven(s, r);
  EXPECT_TRUE(r.report.stopped_by_evaluation_limit);
  EXPECT_LE(r.report.evaluations.value(), 10);
  EXPECT_EQ(r.report.extra.at("reason").get<std::string>(), "evaluation limit reached");
  // Still the incumbent at least: never worse than the single-UAV optimum.
  Rng rng2(1);
  EXPECT_FALSE(evaluate_objective(s, ExactSolver().solve(s, rng2, {}).routes) <
               evaluate_objective(s, r.routes));
}

TEST(ExactCrews, ATimeLimitStopsItWithoutAClaim) {
  // Past max_crew_plans, so it would be refused without the limit; a microsecond cannot prove it.
  const Scenario s = crew_instance(8, 3, 2);
  SolveOptions options;
  options.time_limit_s = 1e-6;
  Rng rng(1);
  const SolveResult r = ExactSolver(with_crews()).solve(s, rng, options);
  expect_unproven(s, r);
  EXPECT_TRUE(r.report.stopped_by_time_limit);
}

}  // namespace
}  // namespace garst::exact_crews_test
