#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "garst/schedule/certificate.hpp"
#include "garst/schedule/evaluator.hpp"

namespace garst::cli {

// The readable summary of `garst solve`: one line per UAV with its route, one line per task,
// then the metrics, then the plan's certificate when given (docs/bound.md).
// Where a command's readable report goes: stdout, or stderr when one of its `outputs` is "-"
// (stdout then carries that file alone, e.g. `garst solve s.json -o - | jq`; docs/cli.md).
std::ostream& report_stream(const std::vector<std::string>& outputs);

void print_summary(std::ostream& out, const Scenario& scenario, const Evaluation& evaluation,
                   const std::string& solver, double runtime_s,
                   const PlanCertificate* bound = nullptr);

}  // namespace garst::cli
