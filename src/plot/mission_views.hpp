// What both mission views say about an executed mission (private to src/plot).
#pragma once

#include <string>
#include <vector>

#include "garst/plot/views.hpp"

namespace garst::plot::detail {

// Fires the mission did not put out (escaped, or still burning at its end), sorted.
std::vector<int> fires_not_out(const mission::MissionResult& mission);

// "15 fires (5 reported later), 5 UAVs (1 lost) · put out 15/15 · 7 plans · total quench
// 5.65 min (clairvoyant 5.37) · completion 10.6 min"
std::string mission_subtitle(const Scenario& scenario, const mission::MissionResult& mission);

// "F10 (fire-10): reported at 1 min": the tooltip of a fire.
std::string fire_tooltip(const Scenario& scenario, int fire);

}  // namespace garst::plot::detail
