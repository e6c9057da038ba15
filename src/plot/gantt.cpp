// The schedule as a Gantt chart: one row per UAV, a thin bar per flight, a full bar per quench,
// a red tick at the deadline of each fire the row's UAV serves, a red cross where it arrives too
// late. With water and batteries (docs/model.md#tank-and-battery-levels) a blue bar per refill
// and, across each row of a UAV with a tank or a battery limit, its levels as the evaluator
// records them (Evaluation::levels): empty at the row's foot, full at its head.
#include <algorithm>
#include <cmath>

#include "gantt_rows.hpp"
#include "garst/plot/views.hpp"
#include "plan.hpp"

namespace garst::plot {

namespace {

using detail::Frame;
using detail::minutes;

using detail::kFlightColour;
using detail::kGanttRowHeight;
const char* const kDeadlineColour = "#d62728";
const char* const kBatteryColour = "#b35900";  // dark orange, apart from every UAV colour

// The time axis covers every task's and stop's end and every deadline of a task on the chart.
double time_axis_end_min(const Scenario& s, const Evaluation& e) {
  double end = 0;
  for (const Task& t : e.schedule) {
    end = std::max(end, t.end_s);
    const double td = s.deadline(t.uav, t.fire);
    if (std::isfinite(td)) end = std::max(end, td);
  }
  for (const StopVisit& stop : e.stops) end = std::max(end, stop.end_s);  // the flights home too
  return nice_range(0, std::max(minutes(end), 1e-3), 8).second;
}

void draw_row(SvgWriter& svg, const Scenario& s, const LinearScale& x, double row_top, int uav,
              const Evaluation& e, detail::LabelPlacer& labels) {
  const double mid = row_top + kGanttRowHeight / 2;
  svg.open("g", {{"class", "gantt-row"}, {"data-uav", std::to_string(uav)}});
  // The evaluator's legs: under `skip` no flight to a fire reached too late. A UAV that arrives
  // before a fire's report waits between its flight and its quench.
  for (const Leg& leg : e.legs_of(uav)) {
    detail::draw_flight_bar(svg, x(minutes(leg.depart_s)), x(minutes(leg.arrive_s)), mid);
    if (leg.task < 0) {  // a stop at a refill point: the flight there, then the refill
      const StopVisit& stop = e.stops[leg.stop];
      if (stop.end_s > stop.arrive_s)
        detail::draw_refill_bar(svg, x(minutes(stop.arrive_s)), x(minutes(stop.end_s)), mid);
      continue;
    }
    const Task& t = e.schedule[leg.task];
    if (t.feasible)
      detail::draw_quench_bar(svg, s, x(minutes(t.start_s)), x(minutes(t.end_s)), mid, uav, t.fire);
  }
  // Deadlines of the fires this UAV serves, and the tasks it reaches too late.
  for (const Task& t : e.schedule) {
    if (t.uav != uav) continue;
    const double td = s.deadline(uav, t.fire);
    if (t.feasible && std::isfinite(td) && td >= 0) {
      const double px = x(minutes(td));
      svg.line({px, row_top + 3}, {px, row_top + kGanttRowHeight - 3},
               {{"class", "deadline"}, {"stroke", kDeadlineColour}, {"stroke-width", "1.5"}});
      const std::string name = detail::fire_name(s, t.fire);
      const Point at = labels.place({px, row_top + kGanttRowHeight - 6}, name, 9, 0);
      svg.text(at, name, {{"font-size", "9"}, {"fill", kDeadlineColour}});
    } else if (!t.feasible) {
      const Point at{x(minutes(t.start_s)), mid};
      detail::draw_cross(svg, at, 5, kUnservedColour, "too-late");
      svg.text({at.x + 8, at.y - 7}, detail::fire_name(s, t.fire) + " late",
               {{"font-size", "9"}, {"fill", kUnservedColour}});
    }
  }
  svg.close();
}

// UAV `uav`'s tank and battery levels as lines across its row, each as a share of the full level
// (a battery past its endurance stays at the row's foot).
void draw_levels(SvgWriter& svg, const Scenario& s, const LinearScale& x, double row_top, int uav,
                 const Evaluation& e) {
  std::vector<Point> tank, battery;
  const auto y = [&](double share) {
    return row_top + 2 + (1 - std::clamp(share, 0.0, 1.0)) * (kGanttRowHeight - 4);
  };
  for (const LevelPoint& p : e.levels) {
    if (p.uav != uav) continue;
    const double px = x(minutes(p.t_s));
    if (std::isfinite(p.tank_s)) tank.push_back({px, y(p.tank_s / s.tank(uav))});
    if (std::isfinite(p.battery_s)) battery.push_back({px, y(p.battery_s / s.endurance(uav))});
  }
  if (tank.size() > 1)
    svg.polyline(tank, {{"class", "tank-level"},
                        {"fill", "none"},
                        {"stroke", detail::kRefillColour},
                        {"stroke-width", "1.2"}});
  if (battery.size() > 1)
    svg.polyline(battery, {{"class", "battery-level"},
                           {"fill", "none"},
                           {"stroke", kBatteryColour},
                           {"stroke-width", "1.2"},
                           {"stroke-dasharray", "4 2"}});
}

std::vector<int> unassigned_fires(const Scenario& s, const Evaluation& e) {
  std::vector<char> in_route(s.num_fires(), 0);
  for (const Task& t : e.schedule) in_route[t.fire] = 1;
  std::vector<int> fires;
  for (int f = 0; f < s.num_fires(); ++f)
    if (!in_route[f]) fires.push_back(f);
  return fires;
}

}  // namespace

std::string gantt_svg(const Scenario& s, const Evaluation& e, const PlotOptions& options) {
  using detail::Swatch;
  const Frame frame = detail::gantt_frame(s, 70);
  std::vector<detail::LegendEntry> legend = {
      {Swatch::thin_bar, kFlightColour, "flight"},
      {Swatch::bar, palette(0), "quench (UAV colour)"},
      {Swatch::tick, kDeadlineColour, "deadline T_d of a served fire"},
      {Swatch::cross, kUnservedColour, "reached too late"}};
  if (!e.stops.empty())
    legend.push_back({Swatch::thin_bar, detail::kRefillColour, "refill at a stop"});
  bool tanks = false, batteries = false;
  for (const LevelPoint& p : e.levels) {
    tanks = tanks || std::isfinite(p.tank_s);
    batteries = batteries || std::isfinite(p.battery_s);
  }
  if (tanks)
    legend.push_back({Swatch::line, detail::kRefillColour, "tank level (full at the row's head)"});
  if (batteries)
    legend.push_back(
        {Swatch::dashed_line, kBatteryColour, "battery level (full at the row's head)"});
  // Listed 5 to a line and at most 8 lines, the rest counted: 157 names on one line ran off
  // the page.
  const std::vector<int> unassigned = unassigned_fires(s, e);
  if (!unassigned.empty()) detail::add_unserved_entries(legend, s, "in no route", unassigned);
  const double legend_top = frame.bottom() + 50;
  const double height = legend_top + detail::legend_rows_height(frame.width, legend) + 12;

  SvgWriter svg(detail::kGanttWidth, height);
  detail::draw_title(svg, detail::view_title(s, "schedule"),
                     detail::plan_subtitle(s, e, options.kappa));
  const LinearScale x(0, time_axis_end_min(s, e), frame.left, frame.right());
  detail::draw_x_axis(svg, frame, x, nice_ticks(x.data_lo(), x.data_hi(), 8), "time (min)");
  detail::LabelPlacer labels;
  detail::draw_gantt_rows(svg, s, frame);
  for (int u = 0; u < s.num_uavs(); ++u) {
    draw_row(svg, s, x, frame.top + kGanttRowHeight * u, u, e, labels);
    draw_levels(svg, s, x, frame.top + kGanttRowHeight * u, u, e);
  }
  detail::draw_frame_border(svg, frame);
  detail::draw_legend_rows(svg, frame.left, legend_top, frame.width, legend);
  return svg.str();
}

}  // namespace garst::plot

namespace garst::plot::detail {

Frame gantt_frame(const Scenario& s, double top) {
  const int rows = std::max(s.num_uavs(), 1);
  return {80, top, kGanttWidth - 80 - 30, kGanttRowHeight * rows};
}

void draw_gantt_rows(SvgWriter& svg, const Scenario& s, const Frame& frame) {
  for (int u = 0; u < s.num_uavs(); ++u) {
    const double top = frame.top + kGanttRowHeight * u;
    if (u % 2 == 1)
      svg.rect(frame.left, top, frame.width, kGanttRowHeight,
               {{"fill", "#000000"}, {"fill-opacity", "0.035"}});
    svg.text({frame.left - 10, top + kGanttRowHeight / 2 + 4}, detail::uav_name(s, u),
             {{"text-anchor", "end"},
              {"font-size", "12"},
              {"fill", palette(u)},
              {"font-weight", "bold"}});
  }
}

void draw_flight_bar(SvgWriter& svg, double x0, double x1, double mid, const Attributes& style) {
  svg.rect(x0, mid - 3, x1 - x0, 6, style);
}

void draw_refill_bar(SvgWriter& svg, double x0, double x1, double mid) {
  svg.rect(x0, mid - 5, x1 - x0, 10, {{"class", "refill"}, {"fill", kRefillColour}});
}

void draw_quench_bar(SvgWriter& svg, const Scenario& s, double x0, double x1, double mid, int uav,
                     int fire, bool finished) {
  if (finished)
    svg.rect(x0, mid - 11, x1 - x0, 22,
             {{"class", "quench"},
              {"fill", palette(uav)},
              {"stroke", "white"},
              {"stroke-width", "0.5"}});
  else
    svg.rect(x0, mid - 11, x1 - x0, 22,
             {{"class", "quench unfinished"},
              {"fill", palette(uav)},
              {"fill-opacity", "0.25"},
              {"stroke", palette(uav)},
              {"stroke-width", "1.5"},
              {"stroke-dasharray", "3 2"}});
  const std::string name = fire_name(s, fire);
  if (x1 - x0 > text_width(name, 10) + 4)
    svg.text({(x0 + x1) / 2, mid + 3.5}, name,
             {{"text-anchor", "middle"},
              {"font-size", "10"},
              {"fill", finished ? "white" : kInkColour},
              {"class", "task-label"}});
  else
    svg.text({(x0 + x1) / 2, mid - 14}, name,
             {{"text-anchor", "middle"},
              {"font-size", "9"},
              {"fill", kInkColour},
              {"class", "task-label"}});
}

}  // namespace garst::plot::detail
