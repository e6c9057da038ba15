// The executed mission as a Gantt chart: one row per UAV with its flights and quenches as they
// happened (a diverted flight outlined, an unfinished quench hollow), a vertical line at every
// re-plan labelled with what triggered it, a triangle where each fire was reported, and each
// UAV's loss crossed with the rest of its row greyed.
#include <algorithm>
#include <cmath>

#include "gantt_rows.hpp"
#include "garst/plot/views.hpp"
#include "mission_views.hpp"
#include "plan.hpp"

namespace garst::plot {

namespace {

using detail::Frame;
using detail::kGanttRowHeight;
using detail::minutes;
using mission::MissionResult;

const char* const kReplanColour = "#3b3b98";
const char* const kLossColour = kInkColour;
constexpr double kReplanLabelSize = 9;
constexpr int kReplanLabelLevels = 3;

// The time axis covers every record, every report and every loss.
double time_axis_end_min(const Scenario& s, const MissionResult& m) {
  double end = 0;
  for (const auto& t : m.tasks) end = std::max(end, t.end_s);
  for (const auto& f : m.flights) end = std::max(end, f.arrive_s);
  for (const auto& r : m.replans) end = std::max(end, r.t_s);
  for (int f = 0; f < s.num_fires(); ++f) end = std::max(end, s.appears(f));
  for (int u = 0; u < s.num_uavs(); ++u)
    if (std::isfinite(s.lost(u))) end = std::max(end, s.lost(u));
  return nice_range(0, std::max(minutes(end), 1e-3), 8).second;
}

// "fire fire-10 appears, uav uav-2 lost" → "+fire-10 -uav-2"; anything else is cut to 14
// characters. The full text goes into the line's <title>.
std::string short_trigger(const std::string& trigger) {
  std::string out, rest = trigger;
  auto strip = [](const std::string& part, const std::string& head, const std::string& tail,
                  std::string& id) {
    if (part.size() <= head.size() + tail.size() || part.rfind(head, 0) != 0 ||
        part.compare(part.size() - tail.size(), tail.size(), tail) != 0)
      return false;
    id = part.substr(head.size(), part.size() - head.size() - tail.size());
    return true;
  };
  while (!rest.empty()) {
    const auto comma = rest.find(", ");
    const std::string part = rest.substr(0, comma);
    rest = comma == std::string::npos ? "" : rest.substr(comma + 2);
    std::string id;
    if (strip(part, "fire ", " appears", id))
      out += (out.empty() ? "+" : " +") + id;
    else if (strip(part, "uav ", " lost", id))
      out += (out.empty() ? "-" : " -") + id;
    else
      out += (out.empty() ? "" : " ") + part;
  }
  if (out.size() > 14) out = out.substr(0, 13) + "\u2026";
  return out;
}

// A vertical line per re-plan across every row, its short label above the frame on the first of
// a few levels where it overlaps no earlier label.
void draw_replans(SvgWriter& svg, const Frame& frame, const LinearScale& x,
                  const MissionResult& m) {
  std::vector<double> level_end(kReplanLabelLevels, -INFINITY);
  svg.open("g", {{"class", "replans"}});
  for (std::size_t k = 0; k < m.replans.size(); ++k) {
    const auto& r = m.replans[k];
    const double px = x(minutes(r.t_s));
    const std::string label = short_trigger(r.trigger);
    const double w = text_width(label, kReplanLabelSize);
    int level = 0;
    while (level + 1 < kReplanLabelLevels && level_end[level] > px - 2) ++level;
    level_end[level] = px + w;
    const double label_y = frame.top - 8 - 11.0 * (kReplanLabelLevels - 1 - level);
    svg.open("g", {{"class", "replan"}, {"data-t-s", svg_number(r.t_s)}});
    svg.title("plan " + std::to_string(k + 1) + " at " + label_number(minutes(r.t_s), 4) +
              " min: " + r.trigger + " (" + std::to_string(r.planned_fires) + " fires planned" +
              (r.budget_cut ? ", budget cut" : "") + ")");
    svg.line({px, label_y + 2}, {px, frame.bottom()},
             {{"class", "replan-line"},
              {"stroke", kReplanColour},
              {"stroke-width", "1.2"},
              {"stroke-opacity", "0.8"}});
    svg.text({px + 2, label_y}, label,
             {{"class", "replan-label"},
              {"font-size", svg_number(kReplanLabelSize)},
              {"fill", kReplanColour}});
    svg.close();
  }
  svg.close();
}

// A triangle at the frame's bottom edge where each fire reported after t = 0 was reported.
void draw_reports(SvgWriter& svg, const Scenario& s, const Frame& frame, const LinearScale& x) {
  svg.open("g", {{"class", "reports"}});
  for (int f = 0; f < s.num_fires(); ++f) {
    if (!(s.appears(f) > 0)) continue;
    svg.open("g", {{"class", "appears"}});
    svg.title(detail::fire_tooltip(s, f));
    detail::draw_swatch(svg, {x(minutes(s.appears(f))), frame.bottom() - 6},
                        detail::Swatch::triangle, kFireFill);
    svg.close();
  }
  svg.close();
}

void draw_row(SvgWriter& svg, const Scenario& s, const LinearScale& x, const Frame& frame, int uav,
              const MissionResult& m) {
  const double top = frame.top + kGanttRowHeight * uav, mid = top + kGanttRowHeight / 2;
  svg.open("g", {{"class", "gantt-row"}, {"data-uav", std::to_string(uav)}});
  if (std::isfinite(s.lost(uav))) {  // the rest of the row greyed out
    const double px = x(minutes(s.lost(uav)));
    svg.rect(px, top, frame.right() - px, kGanttRowHeight,
             {{"class", "after-loss"}, {"fill", "#000000"}, {"fill-opacity", "0.1"}});
  }
  for (const auto& f : m.flights) {
    if (f.uav != uav) continue;
    std::string css = std::string("flight") + (f.diverted ? " diverted" : "");
    Attributes style = {{"class", css}, {"fill", detail::kFlightColour}};
    if (f.diverted)
      style = {{"class", css},
               {"fill", "white"},
               {"stroke", detail::kFlightColour},
               {"stroke-width", "1.2"}};
    detail::draw_flight_bar(svg, x(minutes(f.depart_s)), x(minutes(f.arrive_s)), mid, style);
  }
  for (const StopVisit& stop : m.stops)  // with supplies: its refills, as the plan's Gantt
    if (stop.uav == uav && stop.end_s > stop.arrive_s)
      detail::draw_refill_bar(svg, x(minutes(stop.arrive_s)), x(minutes(stop.end_s)), mid);
  for (const auto& t : m.tasks)
    if (t.uav == uav)
      detail::draw_quench_bar(svg, s, x(minutes(t.start_s)), x(minutes(t.end_s)), mid, uav, t.fire,
                              t.completed);
  if (std::isfinite(s.lost(uav))) {
    const Point at{x(minutes(s.lost(uav))), mid};
    detail::draw_cross(svg, at, 6, kLossColour, "uav-lost");
    svg.text({at.x + 9, top + 11}, "lost", {{"font-size", "9"}, {"fill", kLossColour}});
  }
  svg.close();
}

}  // namespace

std::string mission_gantt_svg(const Scenario& s, const MissionResult& m) {
  using detail::Swatch;
  const Frame frame = detail::gantt_frame(s, 70 + 11.0 * kReplanLabelLevels);
  std::vector<detail::LegendEntry> legend = {
      {Swatch::thin_bar, detail::kFlightColour, "flight"},
      {Swatch::dashed_line, detail::kFlightColour, "diverted flight (outlined)"},
      {Swatch::bar, palette(0), "quench (UAV colour)"},
      {Swatch::hollow_bar, palette(0), "unfinished quench"},
      {Swatch::tick, kReplanColour, "re-plan (+fire reported, -UAV lost)"},
      {Swatch::triangle, kFireFill, "fire reported"},
      {Swatch::cross, kLossColour, "UAV lost"}};
  if (std::any_of(m.stops.begin(), m.stops.end(), [](auto& v) { return v.end_s > v.arrive_s; }))
    legend.push_back({Swatch::thin_bar, detail::kRefillColour, "refill"});
  const double legend_top = frame.bottom() + 50;
  const double height = legend_top + detail::legend_rows_height(frame.width, legend) + 12;

  SvgWriter svg(detail::kGanttWidth, height);
  detail::draw_title(svg, detail::view_title(s, "mission schedule"),
                     detail::mission_subtitle(s, m));
  const LinearScale x(0, time_axis_end_min(s, m), frame.left, frame.right());
  detail::draw_x_axis(svg, frame, x, nice_ticks(x.data_lo(), x.data_hi(), 8), "time (min)");
  detail::draw_gantt_rows(svg, s, frame);
  for (int u = 0; u < s.num_uavs(); ++u) draw_row(svg, s, x, frame, u, m);
  draw_reports(svg, s, frame, x);
  draw_replans(svg, frame, x, m);
  detail::draw_frame_border(svg, frame);
  detail::draw_legend_rows(svg, frame.left, legend_top, frame.width, legend);
  return svg.str();
}

}  // namespace garst::plot
