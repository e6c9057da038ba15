// The schedule as a Gantt chart: one row per UAV, a thin bar per flight, a full bar per quench,
// a red tick at the deadline of each fire the row's UAV serves, a red cross where it arrives too
// late.
#include <algorithm>
#include <cmath>

#include "chart.hpp"
#include "garst/plot/views.hpp"
#include "plan.hpp"

namespace garst::plot {

namespace {

using detail::Frame;
using detail::minutes;

constexpr double kWidth = 900;
constexpr double kRowHeight = 40;
const char* const kFlightColour = "#9a9a9a";
const char* const kDeadlineColour = "#d62728";

// The time axis covers every task's end and every deadline of a task on the chart.
double time_axis_end_min(const Scenario& s, const Evaluation& e) {
  double end = 0;
  for (const Task& t : e.schedule) {
    end = std::max(end, t.end_s);
    const double td = s.deadline(t.uav, t.fire);
    if (std::isfinite(td)) end = std::max(end, td);
  }
  return nice_range(0, std::max(minutes(end), 1e-3), 8).second;
}

void draw_row(SvgWriter& svg, const Scenario& s, const LinearScale& x, double row_top, int uav,
              const std::vector<detail::Leg>& legs, const Evaluation& e,
              detail::LabelPlacer& labels) {
  const double mid = row_top + kRowHeight / 2;
  svg.open("g", {{"class", "gantt-row"}, {"data-uav", std::to_string(uav)}});
  for (const auto& leg : legs) {
    const Task& t = *leg.task;
    const double x0 = x(minutes(leg.depart_s)), x1 = x(minutes(t.start_s));
    svg.rect(x0, mid - 3, x1 - x0, 6, {{"class", "flight"}, {"fill", kFlightColour}});
    if (!t.feasible) continue;
    const double q0 = x1, q1 = x(minutes(t.end_s));
    svg.rect(q0, mid - 11, q1 - q0, 22,
             {{"class", "quench"},
              {"fill", palette(uav)},
              {"stroke", "white"},
              {"stroke-width", "0.5"}});
    const std::string name = detail::fire_name(t.fire);
    if (q1 - q0 > text_width(name, 10) + 4)
      svg.text({(q0 + q1) / 2, mid + 3.5}, name,
               {{"text-anchor", "middle"},
                {"font-size", "10"},
                {"fill", "white"},
                {"class", "task-label"}});
    else
      svg.text({(q0 + q1) / 2, mid - 14}, name,
               {{"text-anchor", "middle"},
                {"font-size", "9"},
                {"fill", kInkColour},
                {"class", "task-label"}});
  }
  // Deadlines of the fires this UAV serves, and the tasks it reaches too late.
  for (const Task& t : e.schedule) {
    if (t.uav != uav) continue;
    const double td = s.deadline(uav, t.fire);
    if (t.feasible && std::isfinite(td) && td >= 0) {
      const double px = x(minutes(td));
      svg.line({px, row_top + 3}, {px, row_top + kRowHeight - 3},
               {{"class", "deadline"}, {"stroke", kDeadlineColour}, {"stroke-width", "1.5"}});
      const std::string name = detail::fire_name(t.fire);
      const Point at = labels.place({px, row_top + kRowHeight - 6}, name, 9, 0);
      svg.text(at, name, {{"font-size", "9"}, {"fill", kDeadlineColour}});
    } else if (!t.feasible) {
      const Point at{x(minutes(t.start_s)), mid};
      detail::draw_cross(svg, at, 5, kUnservedColour, "too-late");
      svg.text({at.x + 8, at.y - 7}, detail::fire_name(t.fire) + " late",
               {{"font-size", "9"}, {"fill", kUnservedColour}});
    }
  }
  svg.close();
}

std::string unassigned_text(const Scenario& s, const Evaluation& e) {
  std::vector<char> in_route(s.num_fires(), 0);
  for (const Task& t : e.schedule) in_route[t.fire] = 1;
  std::string list;
  for (int f = 0; f < s.num_fires(); ++f)
    if (!in_route[f]) list += (list.empty() ? "" : ", ") + detail::fire_name(f);
  return list.empty() ? "" : "in no route: " + list;
}

}  // namespace

std::string gantt_svg(const Scenario& s, const Evaluation& e, const PlotOptions& options) {
  using detail::Swatch;
  const int rows = std::max(s.num_uavs(), 1);
  const Frame frame{80, 70, kWidth - 80 - 30, kRowHeight * rows};
  std::vector<detail::LegendEntry> legend = {
      {Swatch::thin_bar, kFlightColour, "flight"},
      {Swatch::bar, palette(0), "quench (UAV colour)"},
      {Swatch::tick, kDeadlineColour, "deadline T_d of a served fire"},
      {Swatch::cross, kUnservedColour, "reached too late"}};
  const std::string unassigned = unassigned_text(s, e);
  if (!unassigned.empty()) legend.push_back({Swatch::text, kUnservedColour, unassigned});
  const double legend_top = frame.bottom() + 50;
  const double height = legend_top + detail::legend_rows_height(frame.width, legend) + 12;

  SvgWriter svg(kWidth, height);
  detail::draw_title(svg, detail::view_title(s, "schedule"),
                     detail::plan_subtitle(s, e, options.kappa));
  const LinearScale x(0, time_axis_end_min(s, e), frame.left, frame.right());
  detail::draw_x_axis(svg, frame, x, nice_ticks(x.data_lo(), x.data_hi(), 8), "time (min)");
  const auto legs = detail::flown_legs(s, e, options.policy);
  detail::LabelPlacer labels;
  for (int u = 0; u < s.num_uavs(); ++u) {
    const double top = frame.top + kRowHeight * u;
    if (u % 2 == 1)
      svg.rect(frame.left, top, frame.width, kRowHeight,
               {{"fill", "#000000"}, {"fill-opacity", "0.035"}});
    svg.text({frame.left - 10, top + kRowHeight / 2 + 4}, "UAV " + std::to_string(u),
             {{"text-anchor", "end"},
              {"font-size", "12"},
              {"fill", palette(u)},
              {"font-weight", "bold"}});
    draw_row(svg, s, x, top, u, legs[u], e, labels);
  }
  detail::draw_frame_border(svg, frame);
  detail::draw_legend_rows(svg, frame.left, legend_top, frame.width, legend);
  return svg.str();
}

}  // namespace garst::plot
