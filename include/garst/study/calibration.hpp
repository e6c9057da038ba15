// Calibrating the spread rate φs, which the paper never states: run the paper's Monte-Carlo
// study for several φs and score how far our Table II magnitudes are from the paper's.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "garst/study/montecarlo.hpp"

namespace garst {

// One row of the paper's Table II (5 UAVs, 100 runs per n).
struct PaperTable2Row {
  int fires = 0;
  double success_rate = 0, mean_completion_min = 0, mean_quench_min = 0, mean_fer = 0;
};
const std::vector<PaperTable2Row>& paper_table2();

// Distance of our Table II to the paper's: for every n of the paper's table that `rows` holds, the
// sum over mean completion time, mean quench time and mean FER of ln(ours / paper)². Log-ratios
// weigh a factor 2 too high the same as a factor 2 too low and make minutes and FER comparable.
// Success rate is not scored (it is 100 % for most φs and saturates); it is reported beside.
// A zero or negative magnitude scores +infinity. Rows for other n are ignored.
double table2_score(const std::vector<MonteCarloRow>& rows);

// Means over several studies (e.g. several study seeds, i.e. several fire layouts), weighted by
// runs: the Table II of all their runs pooled. Rows are matched by number of fires.
std::vector<MonteCarloRow> pool_rows(const std::vector<std::vector<MonteCarloRow>>& studies);

// Refuses (InputError "FLAG: the paper's Table II has no row for N fires, ...") a number of fires
// the paper's Table II has no row for: it would score 0 at every spread rate and make the first
// one "best" (docs/limits.md). `flag` names the argument (--fires, fires).
void check_paper_rows(const std::vector<int>& fires, const std::string& flag);

struct CalibrationResult;

struct CalibrationOptions {
  MonteCarloOptions study;                            // everything but the spread rate and the seed
  std::vector<double> spread_rates;                   // φs values to try, m/s
  std::vector<std::uint64_t> seeds = {1};             // one study per seed, pooled
  std::function<void(int done, int total)> progress;  // runs done, over every study
  // The result over the runs finished so far, now and then while the sweep goes on (output
  // process only; DistributeOptions::checkpoint): what to keep should the process be killed.
  std::function<void(const CalibrationResult& so_far)> checkpoint;
};

struct CalibrationPoint {
  double spread_rate = 0;
  std::vector<MonteCarloRow> rows;  // pooled over the seeds
  double score = 0;
};

struct CalibrationResult {
  std::vector<CalibrationPoint> points;  // in the order of `spread_rates`
  std::size_t best = 0;                  // index of the lowest score (first one on ties)
  // Set when a run threw: the points then pool the runs that finished.
  std::optional<StudyFailure> failure;
};

CalibrationResult calibrate_spread_rate(
    const CalibrationOptions& options,
    const std::function<void(const CalibrationPoint&)>& on_point = nullptr);

// from, from + step, ..., up to `to` (inclusive within half a step), each rounded to 1e-9 m/s so
// that 0.03 + 4·0.01 prints as 0.07.
std::vector<double> spread_rate_grid(double from, double to, double step);

}  // namespace garst
