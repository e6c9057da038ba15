#include "garst/solvers/budget.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "garst/solvers/bound.hpp"

namespace garst {

std::int64_t SolveBudget::evaluations_left(std::int64_t pending) const {
  if (limit_ <= 0) return std::numeric_limits<std::int64_t>::max();
  return std::max<std::int64_t>(0, limit_ - (evaluations_ + pending));
}

void SolveBudget::record(SolveReport& report) const {
  report.interrupted = cut_by_clock_ && clock_.interrupted();
  report.stopped_by_time_limit = cut_by_clock_ && !report.interrupted;
  report.stopped_by_evaluation_limit = cut_by_evaluations_;
}

double default_time_limit_s(const Scenario& scenario) {
  return std::max(60.0, scenario.num_fires() / 20.0);
}

std::optional<double> default_budget_s(const Solver& solver, const Scenario& scenario,
                                       const SolveOptions& options) {
  if (!solver.takes_default_budget() || options.evaluation_limit > 0) return std::nullopt;
  return default_time_limit_s(scenario);
}

std::string progress_line(std::string_view solver, double elapsed_s, const Scenario& scenario,
                          const Objective& best, const SolveOptions& options,
                          std::string_view detail) {
  char head[160];
  std::snprintf(head, sizeof head, ": %.1f s, best %d unserved, %.1f s quench", elapsed_s,
                best.infeasible, best.total_quench);
  std::string line = std::string(solver) + head;
  if (options.bound) {
    const PlanCertificate c = certify(scenario, *options.bound, best);
    char gap[96];
    std::snprintf(gap, sizeof gap, ", gap %.2f %% to the bound", 100 * c.gap);
    line += gap;
  }
  if (!detail.empty()) line += "; " + std::string(detail);
  return line;
}

}  // namespace garst
