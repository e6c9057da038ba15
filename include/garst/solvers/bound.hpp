// Lower bounds on the objective of any plan (docs/bound.md): at least how many fires stay
// unserved, and, for plans serving exactly q fires, at least how much total quench time. A
// certificate beside every plan: the plan's gap to the bound says how far from the best possible
// it can at most be. Used by `solve` (summary and solution file) and by `exact` (pruning).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "garst/model/scenario.hpp"
#include "garst/schedule/certificate.hpp"
#include "garst/schedule/evaluator.hpp"

namespace garst {

struct PlanBound {
  int unserved_at_least = 0;
  // quench_at_least[q]: a lower bound on the total quench time of any plan serving exactly q
  // fires, for q = 0 .. n − unserved_at_least (no plan serves more).
  std::vector<double> quench_at_least;
  std::string method;  // "slots-per-uav", "slots-per-level", "trivial" (see plan_lower_bound)

  // The bound for plans serving `served` fires; +inf when no plan can serve that many.
  double quench_for(int served) const;
};

enum class BoundMethod {
  relaxation,  // the slot assignment of docs/bound.md (per UAV when small, per level when large)
  trivial,     // each fire at its earliest possible start by any UAV (for comparison)
};

// The slot costs of the relaxation take two evaluator tasks per (UAV, position, fire still
// feasible there). Past `max_slot_tasks` of them it falls back to the trivial bound (m·n tasks),
// method "trivial (past the slot bound's work limit)", so that the certificate costs a few
// seconds at most beside a plan (docs/bound.md#work-limit). A count, not a clock: a scenario gets
// the same bound on every machine.
constexpr std::int64_t kMaxBoundSlotTasks = 40'000'000;

PlanBound plan_lower_bound(const Scenario& scenario, BoundMethod method = BoundMethod::relaxation,
                           std::int64_t max_slot_tasks = kMaxBoundSlotTasks);

// A plan's objective beside the bound for its own number of served fires.
PlanCertificate certify(const Scenario& scenario, const PlanBound& bound, const Objective& plan,
                        bool crews = false);

}  // namespace garst
