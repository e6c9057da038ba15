// Solver "exact" with crews (docs/exact.md#crews): a depth-first branch and bound over plans in
// which several UAVs may name a fire, each plan scored whole by the one evaluator. Internal to
// src/solvers (exact.cpp calls it after its single-UAV proof, whose plan is the incumbent).
#pragma once

#include <cstdint>
#include <string>

#include "garst/schedule/evaluator.hpp"
#include "garst/solvers/budget.hpp"

namespace garst::exact_detail {

// The routes every UAV could fly: (Σ_k n!/(n−k)!)^m plans, the size limit of the search; a
// saturated int64 past it.
std::int64_t crew_plan_count(int fires, int uavs);

struct CrewSearch {
  Routes routes;               // the best plan found (the incumbent when nothing beats it)
  bool complete = false;       // the search ran to its end: `routes` is the optimum
  std::int64_t plans = 0;      // plans scored
  std::int64_t set_nodes = 0;  // choices of a UAV's set of fires the bound was asked about
  std::int64_t pruned = 0;     // of those, the ones it cut
};

// The optimum over every plan with crews, or the best found when `stop` says stop (its clock or
// its evaluation limit; each scored plan is one evaluation). `incumbent` is a valid plan.
CrewSearch crew_optimum(const Scenario& s, const Routes& incumbent, InfeasiblePolicy policy,
                        SolveBudget& stop);

}  // namespace garst::exact_detail
