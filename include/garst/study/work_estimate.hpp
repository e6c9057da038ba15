// How long a study may take, estimated before any run from a per-run cost model, so that a study
// that cannot finish is refused or named up front rather than found out from an ETA of 88 days
// (docs/limits.md#studies-that-cannot-finish). The model is rough (within a factor of a few on
// the machine it was measured on): it only has to tell a day from a year.
#pragma once

#include <optional>
#include <string>

namespace garst {

// One run's CPU seconds: building its scenario (the n × n distance table) and solving it with
// the solver's default options, capped by the time limit when one is given. Solvers the model
// has no figure for (exact) count their scenario only.
double estimated_run_seconds(const std::string& solver, int fires, int uavs,
                             std::optional<double> time_limit_s);

struct StudyWork {
  double cpu_s = 0;  // sum of the runs' estimates
  int parallel = 1;  // runs at a time: processes × threads per process
  double wall_s() const { return cpu_s / parallel; }
};

constexpr double kWarnStudySeconds = 86400.0;          // a day: warn on stderr
constexpr double kRefuseStudySeconds = 365 * 86400.0;  // a year: refuse (exit 2)

// Throws InputError naming `option` when the study's wall time is estimated beyond a year;
// returns the warning line when beyond a day, else nothing. `what` names the study
// ("montecarlo: 3000000 runs").
std::optional<std::string> check_study_work(const StudyWork& work, const std::string& what,
                                            const std::string& option);

// "88 days", "3.1 years", "5 hours".
std::string duration_text(double seconds);

}  // namespace garst
