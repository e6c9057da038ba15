// Both lower bounds of docs/bound.md beside one plan (not a test: no assertions):
//   ./build/bench/bench_bound SCENARIO PLAN [route-bound seconds] [ng size]
// PLAN is a solution or routes file. One line: the plan's unserved count and quench, the slot
// bound (today's, plan_lower_bound) and its gap, the route bound and its gap, with their
// methods, rounds, labels and wall times. bench/bound_gaps.py runs it over the instance sets.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "garst/io/geojson.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/solvers/bound.hpp"
#include "garst/solvers/route_bound.hpp"

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: bench_bound SCENARIO PLAN [seconds] [ng size]\n");
    return 2;
  }
  const garst::Scenario scenario(garst::io::read_any_scenario(argv[1]));
  const garst::Routes routes = garst::io::read_routes_file(argv[2], scenario);
  garst::RouteBoundLimits limits;
  if (argc > 3) limits.time_limit_s = std::atof(argv[3]);
  if (argc > 4) limits.ng_size = std::atoi(argv[4]);
  const garst::Objective plan = garst::evaluate_objective(scenario, routes);

  auto t0 = std::chrono::steady_clock::now();
  const garst::PlanBound slots = garst::plan_lower_bound(scenario);
  const double slots_s = seconds_since(t0);
  const garst::PlanCertificate c = garst::certify(scenario, slots, plan);

  t0 = std::chrono::steady_clock::now();
  const garst::RouteBound r = garst::route_lower_bound(
      scenario, routes, scenario.total_weight() - plan.unserved_weight, limits);
  const double routes_s = seconds_since(t0);
  const double gap =
      plan.total_quench > 0 ? (plan.total_quench - r.quench_at_least) / plan.total_quench : 0.0;
  std::printf(
      "n=%d m=%d unserved=%d quench=%.6f slots=%.6f slots_gap=%.6f slots_method=%s slots_s=%.3f "
      "routes=%.6f routes_gap=%.6f available=%d converged=%d stopped_by=%s rounds=%d "
      "exact_rounds=%d "
      "labels=%lld routes_s=%.3f\n",
      scenario.num_fires(), scenario.num_uavs(), plan.infeasible, plan.total_quench,
      c.quench_time_s_at_least, c.gap, c.method.c_str(), slots_s, r.quench_at_least, gap,
      r.available ? 1 : 0, r.converged ? 1 : 0, r.stopped_by.empty() ? "-" : r.stopped_by.c_str(),
      r.rounds, r.exact_rounds, static_cast<long long>(r.labels), routes_s);
}
