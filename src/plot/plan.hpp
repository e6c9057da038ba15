// What the views need to know about a plan beyond the evaluator's schedule and legs (private to
// src/plot).
#pragma once

#include <string>
#include <vector>

#include "garst/plot/svg.hpp"
#include "garst/plot/views.hpp"

namespace garst::plot::detail {

// "paper-n15: route map" (the scenario's name, or "garst" without one).
std::string view_title(const Scenario& scenario, const std::string& view);
// "15 fires, 5 UAVs · served 14/15 · total quench 123.4 min · completion 45.6 min · J = ... min"
std::string plan_subtitle(const Scenario& scenario, const Evaluation& evaluation, double kappa);

// Seconds to minutes, the unit every time axis uses.
inline double minutes(double seconds) { return seconds / 60.0; }

inline std::string fire_name(int fire) { return "F" + std::to_string(fire); }

}  // namespace garst::plot::detail
