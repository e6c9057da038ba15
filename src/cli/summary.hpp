#pragma once

#include <ostream>
#include <string>

#include "garst/schedule/evaluator.hpp"

namespace garst::cli {

// The readable summary of `garst solve`: one line per UAV with its route, one line per task,
// then the metrics.
void print_summary(std::ostream& out, const Scenario& scenario, const Evaluation& evaluation,
                   const std::string& solver, double runtime_s);

}  // namespace garst::cli
