// What the views need to know about a plan beyond the evaluator's schedule and legs (private to
// src/plot).
#pragma once

#include <optional>
#include <string>
#include <utility>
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

// The names the pictures give fires and UAVs: the scenario's ids ("fire-3", "firms-line-113",
// "uav-0", "base-1"), as the viewer, the GeoJSON and the command line's summary give them.
inline const std::string& fire_name(const Scenario& s, int fire) { return s.spec().fires[fire].id; }
inline const std::string& uav_name(const Scenario& s, int uav) { return s.spec().uavs[uav].id; }

// A fire of a plan with crews, over time, from the evaluator's record of its crew
// (FireOutcome::spray_changes): (t s, area m²) from its report, `growth_samples` + 1 points of
// free growth to its first spray, then `spray_samples` + 1 per change of the crew, ending at 0
// when it is put out, or at the moment its crew gives up (the growth after that is the caller's:
// `given_up` holds that moment's time and area). Empty for a fire never sprayed.
struct CrewFireCurve {
  std::vector<std::pair<double, double>> points;
  std::optional<std::pair<double, double>> given_up;
};
CrewFireCurve crew_fire_curve(const Scenario& scenario, int fire, const FireOutcome& outcome,
                              int growth_samples, int spray_samples);

}  // namespace garst::plot::detail
