// The one table of what a user may set: the range of every numeric option that the command line
// (src/cli) and the Python module (python/) both take. Each front end reads its checks from here
// and words the refusal in its own way (`--threads: "0" is not in [1, 256]`,
// `threads must be in [1, 256] (got 0)`), so a range is written once. The names of an enum
// option's values are written once too, next to their enum, because the files garst writes use
// them as well: kInfeasiblePolicies (schedule/evaluator.hpp), kReplanPolicies
// (mission/simulator.hpp). The fields of a scenario file have their limits in the readers
// (docs/limits.md); a solver's own options are in its option table (solvers/options.hpp).
#pragma once

#include <cstdint>

#include "garst/io/scenario_io.hpp"
#include "garst/model/scenario.hpp"

namespace garst::options {

// A closed range [lo, hi] of finite values.
template <class T>
struct Range {
  T lo, hi;
};

// Generated scenarios: garst generate, compare, montecarlo and calibrate, and their Python
// functions.
inline constexpr Range<int> kFires{1, static_cast<int>(io::kMaxFires)};
inline constexpr Range<int> kUavs{1, static_cast<int>(io::kMaxUavs)};
inline constexpr Range<double> kSpreadRate{1e-6, 1e3};  // m/s; calibrate's grid too
inline constexpr Range<double> kAreaSide{1, 1e7};       // width and height, m
inline constexpr Range<double> kSpeed{1e-6, 1e6};       // m/s
inline constexpr Range<double> kQuenchRate{1e-6, 1e6};  // m²/s
inline constexpr Range<double> kRadius{1e-3, 1e6};      // the fires' initial radii, m

// Solving and evaluating.
inline constexpr Range<double> kTimeLimit{0, 1e9};  // s; a re-plan's too
inline constexpr Range<int> kThreads{1, 256};
inline constexpr Range<std::int64_t> kEvaluationLimit{0, 1'000'000'000'000};  // 0 = none
inline constexpr Range<double> kKappa{0, 1e12};  // keeps J = Q + κ·(infeasible) finite

// Missions: garst simulate and replan.
inline constexpr Range<std::int64_t> kReplanEvaluations{1, std::int64_t{1} << 50};
inline constexpr Range<double> kStateAt{0, 1e9};  // s

// Studies.
inline constexpr Range<int> kRuns{1, 1'000'000};     // montecarlo and calibrate, per point
inline constexpr Range<int> kInstances{1, 100'000};  // compare

// import-firms.
inline constexpr Range<double> kClusterDistance{0, 1e5};  // m
inline constexpr Range<double> kWindSpeed{0, kMaxWindSpeed};
inline constexpr Range<double> kWindFrom{0, 360};  // degrees

}  // namespace garst::options
