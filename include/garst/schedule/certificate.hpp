// A plan's certificate (docs/bound.md): lower bounds that no plan can beat, beside the plan's
// gap to them. It lives below the solvers, like report.hpp, so that io writes it without
// depending on the bound's code (garst/solvers/bound.hpp computes it).
#pragma once

#include <string>

namespace garst {

struct PlanCertificate {
  int unserved_at_least = 0;          // no plan leaves fewer fires unserved
  double quench_time_s_at_least = 0;  // no plan serving as many fires as this one quenches less
  double gap = 0;  // (plan quench − bound) / plan quench, 0 when the plan's quench is 0
  std::string method;
};

}  // namespace garst
