// The big-instance benchmark set (bench/instances/big, docs/big-instances.md): every line of
// best_known.csv names a stored instance and a stored best plan, and the evaluator, run here on
// that plan, reproduces the line's unserved count and total quench time; the certificate stored
// with it is below the plan. So a best-known value cannot drift from the plan that claims it.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "garst/io/scenario_io.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/schedule/evaluator.hpp"
#include "support/run.hpp"

namespace garst {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

TEST(BigInstances, EveryBestKnownLineIsWhatItsStoredPlanScores) {
  const std::string folder = test::source_path("bench/instances/big/");
  std::ifstream csv(folder + "best_known.csv");
  ASSERT_TRUE(csv.good());
  std::string line;
  std::getline(csv, line);
  const std::vector<std::string> header = split(line);
  ASSERT_GE(header.size(), 8U);
  ASSERT_EQ(header[0], "instance");
  ASSERT_EQ(header[3], "best_unserved");
  ASSERT_EQ(header[4], "best_quench_s");
  ASSERT_EQ(header[7], "bound_quench_s_at_least");
  // The route bound of the best plan under a longer clock (bench/bound_gaps.py --update-csv).
  const auto route = std::find(header.begin(), header.end(), "route_bound_quench_s_at_least");
  ASSERT_NE(route, header.end());
  const auto route_column = static_cast<std::size_t>(route - header.begin());
  int rows = 0, route_bounds = 0;
  while (std::getline(csv, line)) {
    const std::vector<std::string> f = split(line);
    ASSERT_GE(f.size(), 8U) << line;
    const std::string name = f[0];
    const Scenario s(io::read_scenario_file(folder + name + ".json"));
    EXPECT_EQ(s.num_fires(), std::stoi(f[1])) << name;
    EXPECT_EQ(s.num_uavs(), std::stoi(f[2])) << name;
    const std::string best = folder + name + ".best.json";
    const Routes routes = io::read_routes_file(best, s);
    const Objective o = evaluate_objective(s, routes);
    EXPECT_EQ(o.infeasible, std::stoi(f[3])) << name;
    // The CSV keeps 6 decimals.
    EXPECT_NEAR(o.total_quench, std::stod(f[4]), 1e-6 * o.total_quench + 1e-6) << name;
    EXPECT_LE(std::stod(f[7]), o.total_quench) << name;
    std::ifstream in(best);
    const nlohmann::json sol = nlohmann::json::parse(in);
    EXPECT_LE(sol.at("bound").at("quench_time_s_at_least").get<double>(), o.total_quench) << name;
    if (route_column < f.size() && !f[route_column].empty()) {
      EXPECT_LE(std::stod(f[route_column]), o.total_quench) << name;
      route_bounds += std::stod(f[route_column]) > std::stod(f[7]);
    }
    ++rows;
  }
  EXPECT_GE(route_bounds, 4);  // b100, b200 at least: the route bound is above the slot bound
  EXPECT_EQ(rows, 10);         // b100 … b2000, seeds 1 and 2
}

}  // namespace
}  // namespace garst
