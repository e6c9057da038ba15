#include "garst/study/work_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "garst/util/error.hpp"

namespace garst {
namespace {

// CPU seconds of a run: per unit of n·(n + m), the size of its distance tables, and per fire.
// Measured with the solvers' default options on the shared 2-core build machine
// (docs/limits.md#the-cost-model has the commands and numbers).
constexpr double kBuildSecondsPerUnit = 5e-8;
struct SolveCost {
  double per_unit = 0;  // s per n·(n + m): work on the tables (greedy's, cbba's auctions)
  double per_fire = 0;  // s per fire: a fixed number of plans scored, each linear in n
};
const std::map<std::string, SolveCost>& solve_costs() {
  static const std::map<std::string, SolveCost> table = {{"greedy", {1.5e-7, 0}},
                                                         {"garst", {0, 4.5e-4}},
                                                         {"random", {0, 4e-4}},
                                                         {"cbba", {1e-5, 0}},
                                                         {"memetic", {0, 2e-2}}};
  return table;
}

}  // namespace

double estimated_run_seconds(const std::string& solver, int fires, int uavs,
                             std::optional<double> time_limit_s) {
  const double size = double(fires) * (double(fires) + uavs);
  const auto cost = solve_costs().find(solver);
  double solve = cost == solve_costs().end()
                     ? 0
                     : cost->second.per_unit * size + cost->second.per_fire * fires;
  if (time_limit_s) solve = std::min(solve, *time_limit_s);
  return kBuildSecondsPerUnit * size + solve;
}

std::string duration_text(double seconds) {
  struct Unit {
    const char* name;
    double seconds;
  };
  static constexpr Unit kUnits[] = {
      {"years", 365 * 86400.0}, {"days", 86400}, {"hours", 3600}, {"minutes", 60}};
  for (const Unit& unit : kUnits)
    if (seconds >= 2 * unit.seconds) {
      char text[64];
      const double count = seconds / unit.seconds;
      std::snprintf(text, sizeof text, count < 10 ? "%.1f %s" : "%.0f %s", count, unit.name);
      return text;
    }
  return std::to_string(static_cast<long long>(std::ceil(seconds))) + " s";
}

std::optional<std::string> check_study_work(const StudyWork& work, const std::string& what,
                                            const std::string& option) {
  const std::string estimate = what + " would take about " + duration_text(work.wall_s()) + " on " +
                               std::to_string(work.parallel) +
                               (work.parallel == 1 ? " thread" : " threads") +
                               " (a rough estimate from the runs' sizes, docs/limits.md)";
  if (work.wall_s() > kRefuseStudySeconds)
    throw RefusedError(option + ": " + estimate +
                       "; studies estimated beyond a year are refused: use fewer runs, fewer fires "
                       "or more processes, or a --time-limit");
  if (work.wall_s() > kWarnStudySeconds) return "warning: " + estimate;
  return std::nullopt;
}

}  // namespace garst
