#include "garst/study/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>

#include "garst/util/error.hpp"
#include "montecarlo_plan.hpp"
#include "run_codec.hpp"

namespace garst {

const std::vector<PaperTable2Row>& paper_table2() {
  // Table II of the paper (Monte-Carlo analysis, m = 5, 100 runs).
  static const std::vector<PaperTable2Row> rows = {
      {15, 100, 5.18, 13.75, 1.10}, {20, 100, 9.86, 29.03, 1.90}, {25, 93, 15.23, 42.88, 1.95}};
  return rows;
}

namespace {

double squared_log_ratio(double ours, double paper) {
  if (!(ours > 0)) return std::numeric_limits<double>::infinity();
  const double r = std::log(ours / paper);
  return r * r;
}

}  // namespace

double table2_score(const std::vector<MonteCarloRow>& rows) {
  double score = 0;
  for (const PaperTable2Row& paper : paper_table2())
    for (const MonteCarloRow& ours : rows) {
      if (ours.fires != paper.fires) continue;
      score += squared_log_ratio(ours.mean_completion_min, paper.mean_completion_min) +
               squared_log_ratio(ours.mean_quench_min, paper.mean_quench_min) +
               squared_log_ratio(ours.mean_fer, paper.mean_fer);
    }
  return score;
}

std::vector<MonteCarloRow> pool_rows(const std::vector<std::vector<MonteCarloRow>>& studies) {
  std::map<int, MonteCarloRow> sums;  // by number of fires
  std::vector<int> order;
  for (const auto& study : studies)
    for (const MonteCarloRow& row : study) {
      auto [it, fresh] = sums.try_emplace(row.fires);
      MonteCarloRow& s = it->second;
      if (fresh) {
        order.push_back(row.fires);
        s.fires = row.fires;
        s.uavs = row.uavs;
        s.table1 = row.table1;  // the first study's run 0
      }
      s.runs += row.runs;
      s.success_rate += row.success_rate * row.runs;
      s.mean_completion_min += row.mean_completion_min * row.runs;
      s.mean_quench_min += row.mean_quench_min * row.runs;
      s.mean_fer += row.mean_fer * row.runs;
      s.mean_infeasible += row.mean_infeasible * row.runs;
    }
  std::vector<MonteCarloRow> pooled;
  for (int n : order) {
    MonteCarloRow row = sums[n];
    if (row.runs > 0)
      for (double* v : {&row.success_rate, &row.mean_completion_min, &row.mean_quench_min,
                        &row.mean_fer, &row.mean_infeasible})
        *v /= row.runs;
    pooled.push_back(row);
  }
  return pooled;
}

namespace {

// One Monte-Carlo study of the sweep: a spread rate and a study seed.
struct SweepStudy {
  std::size_t point = 0;
  MonteCarloOptions options;
  detail::MonteCarloPlan plan;
  int first_run = 0;  // its runs' indices in the sweep's one list of runs
};

std::vector<SweepStudy> plan_sweep(const CalibrationOptions& o) {
  std::vector<SweepStudy> studies;
  int runs = 0;
  for (std::size_t p = 0; p < o.spread_rates.size(); ++p)
    for (std::uint64_t seed : o.seeds) {
      MonteCarloOptions study = o.study;
      study.generator.spread_rate = o.spread_rates[p];
      study.seed = seed;
      study.progress = nullptr;
      detail::MonteCarloPlan plan = detail::plan_montecarlo(study);
      const int first = runs;
      runs += static_cast<int>(plan.runs.size());
      studies.push_back({p, std::move(study), std::move(plan), first});
    }
  return studies;
}

// The study that sweep run r belongs to.
const SweepStudy& study_of(const std::vector<SweepStudy>& studies, int r) {
  auto it = std::upper_bound(studies.begin(), studies.end(), r,
                             [](int run, const SweepStudy& s) { return run < s.first_run; });
  return *std::prev(it);
}

// The sweep's result over the runs in `results` (by sweep run index; null: not finished): each
// study assembled from its runs exactly as run_montecarlo would, then pooled per spread rate.
CalibrationResult result_of(const CalibrationOptions& o, const std::vector<SweepStudy>& studies,
                            const FinishedRuns& results,
                            const std::function<void(const CalibrationPoint&)>& on_point) {
  CalibrationResult result;
  std::vector<std::vector<std::vector<MonteCarloRow>>> rows(o.spread_rates.size());  // by point
  for (const SweepStudy& s : studies) {
    std::vector<MonteCarloRun> finished;
    for (std::size_t k = 0; k < s.plan.runs.size(); ++k)
      if (const auto& bytes = results[s.first_run + k])
        finished.push_back(codec::decode_montecarlo_run(*bytes));
    rows[s.point].push_back(
        detail::assemble_montecarlo(s.options, s.plan, std::move(finished)).rows);
  }
  for (std::size_t p = 0; p < o.spread_rates.size(); ++p) {
    CalibrationPoint point{o.spread_rates[p], pool_rows(rows[p]), 0};
    point.score = table2_score(point.rows);
    if (on_point) on_point(point);
    result.points.push_back(point);
    if (point.score < result.points[result.best].score) result.best = result.points.size() - 1;
  }
  return result;
}

}  // namespace

// Every run of every (spread rate, seed) study goes into one list for distribute_runs, so that
// threads and processes stay busy across study boundaries; each study is then assembled from
// its runs exactly as run_montecarlo would.
CalibrationResult calibrate_spread_rate(
    const CalibrationOptions& o, const std::function<void(const CalibrationPoint&)>& on_point) {
  if (o.spread_rates.empty()) throw InputError("calibrate: no spread rate to try");
  if (o.seeds.empty()) throw InputError("calibrate: no seed");
  make_solver(o.study.solver, o.study.solver_options);  // fail fast on an unknown name or option
  const std::vector<SweepStudy> studies = plan_sweep(o);
  const int total = studies.back().first_run + static_cast<int>(studies.back().plan.runs.size());
  DistributeOptions d;
  d.slots = o.study.threads;
  d.progress = o.progress;
  d.interrupt = o.study.solve.interrupt;
  d.describe = [&](int r) {
    const SweepStudy& s = study_of(studies, r);
    return "spread rate " + std::to_string(s.options.generator.spread_rate) + ", study seed " +
           std::to_string(s.options.seed) + ", " +
           detail::describe_montecarlo_run(s.options, s.plan.runs[r - s.first_run]);
  };
  if (o.checkpoint)
    d.checkpoint = [&](const FinishedRuns& so_far) {
      o.checkpoint(result_of(o, studies, so_far, nullptr));
    };
  const DistributedRuns done = distribute_runs(
      total,
      [&](int r) {
        const SweepStudy& s = study_of(studies, r);
        return codec::encode(detail::execute_montecarlo_run(s.options, s.plan, r - s.first_run));
      },
      d);
  CalibrationResult result = result_of(o, studies, done.results, on_point);
  result.failure = done.failure;
  return result;
}

void check_paper_rows(const std::vector<int>& fires, const std::string& flag) {
  std::string rows;
  for (const auto& p : paper_table2()) rows += (rows.empty() ? "" : ", ") + std::to_string(p.fires);
  for (const int n : fires) {
    bool found = false;
    for (const auto& p : paper_table2()) found = found || p.fires == n;
    if (!found)
      throw InputError(flag + ": the paper's Table II has no row for " + std::to_string(n) +
                       " fires, so it cannot be scored (it has " + rows + ")");
  }
}

std::vector<double> spread_rate_grid(double from, double to, double step) {
  if (!(from > 0) || !(step > 0) || !(to >= from))
    throw InputError("calibrate: the grid needs 0 < from <= to and step > 0");
  const auto count = static_cast<long>(std::floor((to - from) / step + 0.5)) + 1;
  if (count > 10000) throw InputError("calibrate: the grid has more than 10000 points");
  std::vector<double> grid;
  for (long k = 0; k < count; ++k)
    grid.push_back(std::round((from + static_cast<double>(k) * step) * 1e9) / 1e9);
  return grid;
}

}  // namespace garst
