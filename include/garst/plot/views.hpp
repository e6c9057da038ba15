// garst's pictures, as standalone SVG documents (see docs/plots.md):
//   route_map_svg    the area, fires sized by their area when reached, UAV starts and paths
//   gantt_svg        one row per UAV: flight and quench bars, deadlines
//   convergence_svg  best and mean J per generation of a population-based solver
//   areas_svg        every fire's area over time under the plan, with A_c
//   mission_map_svg  an executed mission (garst simulate): fires (those reported later ringed),
//                    every flight leg as flown (diverted ones dashed), quench positions
//   mission_gantt_svg  the executed mission per UAV, with the re-plans and the losses
//   mission_areas_svg  every fire's area through the mission, partial quenches and regrowth
// Every view takes the evaluation of the routes by the one evaluator; none recomputes a schedule.
#pragma once

#include <string>
#include <vector>

#include "garst/mission/simulator.hpp"
#include "garst/schedule/evaluator.hpp"
#include "garst/schedule/history.hpp"

namespace garst::plot {

struct PlotOptions {
  // The policy the evaluation was made with, which the viewer names. The paths and flights drawn
  // are the evaluation's legs (Evaluation::legs), which follow that policy already: under `skip`
  // a UAV does not fly to a fire it reaches too late; under `visit` it does.
  InfeasiblePolicy policy = InfeasiblePolicy::skip;
  double kappa = 1e6;  // s, only for the subtitle's J
};

std::string route_map_svg(const Scenario& scenario, const Evaluation& evaluation,
                          const PlotOptions& options = {});
std::string gantt_svg(const Scenario& scenario, const Evaluation& evaluation,
                      const PlotOptions& options = {});
// An empty history draws the message "no history in this solution". `title` names the plot.
std::string convergence_svg(const std::vector<GenerationRecord>& history,
                            const std::string& title = "");
std::string areas_svg(const Scenario& scenario, const Evaluation& evaluation,
                      const PlotOptions& options = {});

// The executed mission draws what the file records; nothing is re-simulated.
std::string mission_map_svg(const Scenario& scenario, const mission::MissionResult& mission);
std::string mission_gantt_svg(const Scenario& scenario, const mission::MissionResult& mission);
// Every fire's area through the mission: growth from its report, each quench as far as it went
// (physics::area_under_mitigation), regrowth after an unfinished one, free growth when not put out.
std::string mission_areas_svg(const Scenario& scenario, const mission::MissionResult& mission);

// Fires that no UAV serves in time: in no route, or reached too late. Sorted, no duplicates.
std::vector<int> unserved_fires(const Scenario& scenario, const Evaluation& evaluation);

}  // namespace garst::plot
