#include "garst/study/calibration.hpp"

#include <cmath>
#include <limits>
#include <map>

#include "garst/util/error.hpp"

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

CalibrationResult calibrate_spread_rate(
    const CalibrationOptions& o, const std::function<void(const CalibrationPoint&)>& on_point) {
  if (o.spread_rates.empty()) throw InputError("calibrate: no spread rate to try");
  if (o.seeds.empty()) throw InputError("calibrate: no seed");
  CalibrationResult result;
  const int total = static_cast<int>(o.spread_rates.size() * o.seeds.size());
  int done = 0;
  for (double phi : o.spread_rates) {
    std::vector<std::vector<MonteCarloRow>> studies;
    for (std::uint64_t seed : o.seeds) {
      MonteCarloOptions study = o.study;
      study.generator.spread_rate = phi;
      study.seed = seed;
      // Runs of this study counted on from the studies done, so the caller hears every run.
      if (o.progress)
        study.progress = [&o, &done, total](int runs, int runs_per_study) {
          o.progress(done * runs_per_study + runs, total * runs_per_study);
        };
      studies.push_back(run_montecarlo(study).rows);
      ++done;
    }
    CalibrationPoint point{phi, pool_rows(studies), 0};
    point.score = table2_score(point.rows);
    if (on_point) on_point(point);
    result.points.push_back(point);
    if (point.score < result.points[result.best].score) result.best = result.points.size() - 1;
  }
  return result;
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
