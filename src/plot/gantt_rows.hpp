// Pieces of the Gantt views (private to src/plot), shared by the plan's schedule and the executed
// mission: one row per UAV, flight bars and quench bars with their fire's name.
#pragma once

#include "chart.hpp"
#include "garst/model/scenario.hpp"
#include "garst/plot/svg.hpp"

namespace garst::plot::detail {

inline constexpr double kGanttWidth = 900;
inline constexpr double kGanttRowHeight = 40;
inline constexpr const char* kFlightColour = "#9a9a9a";
inline constexpr const char* kRefillColour = "#3b7dd8";  // as the viewer's refills (html/viewer.js)

// The rectangle of the rows: one per UAV (at least one), starting `top` px down.
Frame gantt_frame(const Scenario& s, double top);
// Every other row shaded, each UAV's name left of its row.
void draw_gantt_rows(SvgWriter& svg, const Scenario& s, const Frame& frame);

// A thin bar from x0 to x1 on the row whose middle is `mid`.
void draw_flight_bar(SvgWriter& svg, double x0, double x1, double mid,
                     const Attributes& style = {{"class", "flight"}, {"fill", kFlightColour}});
// A refill at a stop, from x0 to x1: a blue bar of class `refill`
// (docs/model.md#water-and-batteries).
void draw_refill_bar(SvgWriter& svg, double x0, double x1, double mid);
// A full-height bar in the UAV's colour (an outline only when unfinished) with the fire's name
// inside, or above when it does not fit.
void draw_quench_bar(SvgWriter& svg, const Scenario& s, double x0, double x1, double mid, int uav,
                     int fire, bool finished = true);

}  // namespace garst::plot::detail
