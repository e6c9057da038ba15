// What the views need to know about a plan beyond the evaluator's schedule (private to src/plot).
#pragma once

#include <string>
#include <vector>

#include "garst/plot/svg.hpp"
#include "garst/plot/views.hpp"

namespace garst::plot::detail {

// A task the UAV flew to, with the time it left for it (its start position at t = 0, else the
// end of the previous task it flew to).
struct Leg {
  const Task* task = nullptr;
  double depart_s = 0;
};

// Per UAV, the legs it actually flies: under `skip` the tasks reached too late are left out.
std::vector<std::vector<Leg>> flown_legs(const Scenario& scenario, const Evaluation& evaluation,
                                         InfeasiblePolicy policy);

// "paper-n15: route map" (the scenario's name, or "garst" without one).
std::string view_title(const Scenario& scenario, const std::string& view);
// "15 fires, 5 UAVs · served 14/15 · total quench 123.4 min · completion 45.6 min · J = ... min"
std::string plan_subtitle(const Scenario& scenario, const Evaluation& evaluation, double kappa);

// Seconds to minutes, the unit every time axis uses.
inline double minutes(double seconds) { return seconds / 60.0; }

inline std::string fire_name(int fire) { return "F" + std::to_string(fire); }

}  // namespace garst::plot::detail
