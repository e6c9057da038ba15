// SolveOptions::interrupt (docs/cli.md#interrupts): a raised flag stops every searching solver
// where its clock is read, as a time limit would, with a valid best-so-far plan marked
// `interrupted` and not `stopped_by_time_limit`. Each solver's own unit of work (iterations or
// evaluations) must be smaller than in the same run without the flag, so a solver that ignored
// the flag fails here.
#include <gtest/gtest.h>

#include <atomic>
#include <string>

#include "garst/solvers/solver.hpp"
#include "solvers/brute_force.hpp"

namespace garst {
namespace {

using testing::generated;

struct Case {
  std::string solver;
  int fires, uavs;
};

class Interrupt : public ::testing::TestWithParam<Case> {};

std::int64_t work(const SolveReport& r) {
  return r.iterations.value_or(0) + r.evaluations.value_or(0);
}

TEST_P(Interrupt, ARaisedFlagStopsTheRunWithAValidPlan) {
  const Case c = GetParam();
  const Scenario s = generated(c.fires, c.uavs, 0.07, 5);
  const auto solver = make_solver(c.solver);
  const std::atomic<bool> raised{true}, lowered{false};
  SolveOptions stop, go;
  stop.interrupt = &raised;
  go.interrupt = &lowered;
  Rng a(3), b(3);
  const SolveResult cut = solver->solve(s, a, stop);
  const SolveResult full = solver->solve(s, b, go);
  EXPECT_TRUE(cut.report.interrupted);
  EXPECT_FALSE(cut.report.stopped_by_time_limit);
  EXPECT_FALSE(full.report.interrupted);
  EXPECT_FALSE(validate_routes(s, cut.routes));
  if (c.solver == "exact") {
    EXPECT_EQ(cut.report.proven_optimal, false);
    EXPECT_EQ(full.report.proven_optimal, true);
  } else {
    EXPECT_LT(work(cut.report), work(full.report));
  }
}

INSTANTIATE_TEST_SUITE_P(EverySearchingSolver, Interrupt,
                         ::testing::Values(Case{"memetic", 25, 5}, Case{"garst", 25, 5},
                                           Case{"cbba", 60, 6}, Case{"random", 25, 5},
                                           Case{"exact", 16, 4}),
                         [](const auto& test) { return test.param.solver; });

}  // namespace
}  // namespace garst
