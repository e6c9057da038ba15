// The results of the studies (compare, montecarlo, calibrate) as the JSON and CSV files the
// command line writes with --json and --csv. Numbers that are undefined (a gap with a different
// infeasible count, a median of no run) are JSON null.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "garst/study/calibration.hpp"
#include "garst/study/compare.hpp"
#include "garst/study/montecarlo.hpp"

namespace garst::io {

// "rows" (one per solver) and "runs" (every run with its metrics, routes and info, or its refusal).
nlohmann::json compare_to_json(const CompareResult& result);
// One line per run, with a header.
std::string compare_to_csv(const CompareResult& result);

// "solver", "seed", "rows" (Table II, with Table I when the solver reports it) and "runs" (every
// run's seeds and metrics).
nlohmann::json montecarlo_to_json(const MonteCarloResult& result, const std::string& solver,
                                  std::uint64_t seed);
std::string montecarlo_to_csv(const MonteCarloResult& result);

// "best_spread_rate" and every point (spread rate, score, pooled rows).
nlohmann::json calibration_to_json(const CalibrationResult& result);

}  // namespace garst::io
