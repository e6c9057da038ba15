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
#include "garst/solvers/route_bound.hpp"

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

// The route bound's share of a solve's time limit (docs/bound.md#budget): the solver gets the
// limit less this share (and less the setup), the bound what is left when the solver returns.
// Without a time limit the bound gets this share of the default budget (default_time_limit_s).
// Either way it gets no more than the share's worth of the solver's own time (share/(1 − share)
// of it), and at least kRouteBoundFloorSeconds: a solver that answers at once (greedy) is not
// made to wait for a bound many times its own time.
// Below kRouteBoundMinSeconds it is not tried: the certificate is the slot bound's.
constexpr double kRouteBoundShare = 0.1;
constexpr double kRouteBoundFloorSeconds = 1.0;
constexpr double kRouteBoundMinSeconds = 0.02;
// The time limit the solver gets of a solve's `time_limit_s` after `setup_s` of setup.
double solver_time_limit_s(double time_limit_s, double setup_s);
// The route bound's clock: what remains of a finite limit after `elapsed_s`, else the share of
// the default budget; in both cases at most the share's worth of the solver's `solve_s`, and at
// least kRouteBoundFloorSeconds (within a finite limit's remainder).
double route_bound_time_s(const Scenario& scenario, double time_limit_s, double elapsed_s,
                          double solve_s);

// The certificate of a finished plan, `garst solve`'s: certify()'s, raised to the route bound
// (route_bound.hpp, computed within `limits`) when that is larger, method "routes" (or "routes
// (stopped by ...)", still valid). Plans with crews get certify()'s "none"; so does a plan
// under a scenario with priorities when the route bound is not available.
PlanCertificate certify_plan(const Scenario& scenario, const PlanBound& bound, const Routes& routes,
                             const Objective& plan, bool crews, const RouteBoundLimits& limits);

}  // namespace garst
