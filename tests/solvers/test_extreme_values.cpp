// The corners of what a scenario file may hold (speeds, rates and sizes in [1e-12, 1e12]): every
// solver must still return valid routes with finite metrics, `exact` must still equal brute
// force, and no heuristic may claim to beat that optimum. A spread rate of 5e-324 once turned
// every quench time into NaN (inf·0); the readers now refuse values below 1e-12 (tested with the
// other refusals in tests/io/test_scenario_io.cpp), and this test shows that everything they
// accept is computed in range.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "brute_force.hpp"
#include "garst/io/json_fields.hpp"
#include "garst/io/scenario_io.hpp"
#include "garst/model/generator.hpp"
#include "garst/schedule/evaluator.hpp"
#include "garst/solvers/solver.hpp"
#include "garst/util/random.hpp"

namespace garst {
namespace {

constexpr double kLow = io::Fields::kMinMagnitude, kHigh = io::Fields::kMaxMagnitude;

// A paper-style layout (4 fires, 2 UAVs on 1 km²) with the mission constants replaced.
ScenarioSpec corner(double speed, double quench_rate, double spread_rate, double radius) {
  GeneratorOptions g;
  g.fires = 4;
  g.uavs = 2;
  Rng rng(3);
  ScenarioSpec spec = generate_scenario(g, rng);
  spec.speed = speed;
  spec.quench_rate = quench_rate;
  spec.spread_rate = spread_rate;
  for (auto& f : spec.fires) {
    f.radius = radius;
    f.initial_area = std::numbers::pi * radius * radius;
  }
  return spec;
}

bool finite(const Metrics& m) {
  return std::isfinite(m.total_quench_time_s) && std::isfinite(m.completion_time_s) &&
         std::isfinite(m.mean_fer) && std::isfinite(m.J) && m.total_quench_time_s >= 0 &&
         m.mean_fer >= 0;
}

TEST(ExtremeValues, EveryAcceptedCornerGivesFiniteMetricsAndTheTrueOptimum) {
  int cases = 0, served_somewhere = 0;
  for (const double speed : {kLow, 20.0, kHigh})
    for (const double quench : {kLow, 20.0, kHigh})
      for (const double spread : {kLow, 0.07, kHigh})
        for (const double radius : {kLow, 10.0, 1e4}) {
          const ScenarioSpec spec = corner(speed, quench, spread, radius);
          // The reader accepts the corner (it is inside the documented limits).
          const Scenario s(io::parse_scenario(io::scenario_to_json(spec), "corner.json"));
          const std::string label = "speed " + std::to_string(speed) + " quench " +
                                    std::to_string(quench) + " spread " + std::to_string(spread) +
                                    " radius " + std::to_string(radius);
          const Objective optimum = testing::brute_force_optimum(s);
          served_somewhere += optimum.infeasible < s.num_fires();
          for (const std::string& name : solver_names()) {
            Rng rng(7);
            const SolveResult r = make_solver(name)->solve(s, rng, {});
            ASSERT_FALSE(validate_routes(s, r.routes).has_value()) << name << ", " << label;
            const Evaluation e = evaluate(s, r.routes);
            EXPECT_TRUE(finite(e.metrics))
                << name << ", " << label << ": quench " << e.metrics.total_quench_time_s << " fer "
                << e.metrics.mean_fer << " J " << e.metrics.J;
            if (name == "exact") {
              EXPECT_TRUE(testing::same_objective(e.objective(), optimum)) << label;
            }
            EXPECT_FALSE(e.objective() < optimum &&
                         !testing::same_objective(e.objective(), optimum))
                << name << " beats brute force, " << label;
          }
          ++cases;
        }
  EXPECT_EQ(cases, 81);
  EXPECT_GT(served_somewhere, 20);  // the corners are not all trivially hopeless
}

}  // namespace
}  // namespace garst
