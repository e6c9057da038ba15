// Every fire's area over time under the plan: free growth until a UAV arrives, then the
// mitigation curve down to 0; unserved fires grow freely to the end of the axis. A_c is drawn.
//
// The mitigation curve inverts the physics instead of integrating the ODE: from area a the
// remaining time to 0 is Q(a) (FireModel::quench_time), so area a is reached at
// t = T_s + Q(A(T_s)) − Q(a). Sampling a_k evenly from A(T_s) to 0 gives the curve exactly.
#include <algorithm>
#include <cmath>

#include "chart.hpp"
#include "garst/plot/views.hpp"
#include "mission_views.hpp"
#include "plan.hpp"

namespace garst::plot {

namespace {

using detail::Frame;
using detail::minutes;

constexpr double kWidth = 900, kHeight = 560;
constexpr int kSamples = 48;        // points per curve segment
constexpr double kHeadroom = 1.15;  // y axis top = 1.15 × the largest of A_c and served peaks

// One curve of the chart: a fire's area over a stretch of time, in the colour of the UAV that
// quenched it then, or red and dashed where nobody does (uav = -1).
struct Curve {
  int fire = 0;
  int uav = -1;                                   // -1: unserved
  std::vector<std::pair<double, double>> points;  // (t s, A m²)
  double peak_t = 0, peak_a = 0;
  double growth_t0 = 0, growth_a0 = 0;  // unserved: where its free growth starts
};

Curve served_curve(const Scenario& s, const Task& t) {
  Curve c{t.fire, t.uav, {}, t.start_s, t.start_area_m2};
  for (int k = 0; k <= kSamples; ++k) {
    const double time = t.start_s * k / kSamples;
    c.points.emplace_back(time, s.area_at(t.fire, time));
  }
  const FireModel& fire = s.fire_model(t.fire);
  const double q_rate = s.quench_rate(t.uav);
  const double q_start = fire.quench_time(t.start_area_m2, q_rate);
  for (int k = 1; k <= kSamples; ++k) {
    const double a = t.start_area_m2 * (1.0 - double(k) / kSamples);
    c.points.emplace_back(t.start_s + q_start - fire.quench_time(a, q_rate), a);
  }
  return c;
}

// Free growth of `fire` from area a0 at t0 to t1, drawn for `uav` (-1: nobody).
Curve growth_curve(const Scenario& s, int fire, int uav, double t0, double a0, double t1) {
  const FireModel& model = s.fire_model(fire);
  Curve c{fire, uav, {}, t1, model.area_after(a0, t1 - t0), t0, a0};
  for (int k = 0; k <= kSamples; ++k) {
    const double time = t0 + (t1 - t0) * k / kSamples;
    c.points.emplace_back(time, model.area_after(a0, time - t0));
  }
  return c;
}

// `points` (px) with every stretch above `limit` (a y smaller than it) laid along `limit`, the
// crossings kept: the clip path hides the same line, and no coordinate runs to the millions of
// pixels a fire grown for 40 hours would reach (which some renderers refuse to draw).
std::vector<Point> held_below(const std::vector<Point>& points, double limit) {
  std::vector<Point> out;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Point q = points[k];
    if (k > 0) {
      const Point p = points[k - 1];
      if ((p.y < limit) != (q.y < limit))  // the segment crosses the limit: keep where
        out.push_back({p.x + (limit - p.y) * (q.x - p.x) / (q.y - p.y), limit});
    }
    out.push_back({q.x, std::max(q.y, limit)});
  }
  return out;
}

// The time axis ends a little after the last completion (or the last deadline if none is served).
double axis_end_s(const Scenario& s, double completion_s) {
  double end = completion_s;
  if (!(end > 0))
    for (int u = 0; u < s.num_uavs(); ++u)
      for (int f = 0; f < s.num_fires(); ++f)
        if (std::isfinite(s.deadline(u, f))) end = std::max(end, s.deadline(u, f));
  return 60 * nice_range(0, std::max(minutes(end) * 1.05, 1e-3), 8).second;
}

// The chart of `curves` on [0, t_end] s: axes, A_c, the curves, their labels and the legend.
std::string area_chart_svg(const Scenario& s, const std::vector<Curve>& curves, double t_end,
                           const std::string& title, const std::string& subtitle) {
  using detail::Swatch;
  // A_c: one line when it is the same for every pair (the homogeneous case), else one per served
  // fire for its (UAV, fire) pair, in that UAV's colour.
  double a_max = 0;
  for (const auto& c : curves)
    if (c.uav >= 0) a_max = std::max(a_max, c.peak_a);
  for (int u = 0; u < s.num_uavs(); ++u)
    for (int f = 0; f < s.num_fires(); ++f) a_max = std::max(a_max, s.critical_area(u, f));
  if (s.num_uavs() == 0 || s.num_fires() == 0) a_max = std::max(a_max, 1.0);

  SvgWriter svg(kWidth, kHeight);
  detail::draw_title(svg, title, subtitle);
  const Frame frame{100, 70, kWidth - 100 - 30, kHeight - 70 - 110};
  const LinearScale x(0, minutes(t_end), frame.left, frame.right());
  const auto [y_lo, y_hi] = nice_range(0, a_max * kHeadroom, 6);
  const LinearScale y(y_lo, y_hi, frame.bottom(), frame.top);
  detail::draw_x_axis(svg, frame, x, nice_ticks(x.data_lo(), x.data_hi(), 8), "time (min)");
  detail::draw_y_axis(svg, frame, y, nice_ticks(y_lo, y_hi, 6), "fire area (m\u00b2)");

  // Unserved fires grow past the top: clip every curve to the frame.
  svg.open("defs");
  svg.open("clipPath", {{"id", "plot-frame"}});
  svg.rect(frame.left, frame.top, frame.width, frame.height);
  svg.close();
  svg.close();

  svg.open("g", {{"class", "critical-area"}});
  if (s.homogeneous() && s.num_uavs() > 0 && s.num_fires() > 0) {
    const double ac = s.critical_area(0, 0), py = y(ac);
    svg.line({frame.left, py}, {frame.right(), py},
             {{"stroke", kInkColour}, {"stroke-width", "1.5"}, {"stroke-dasharray", "8 4"}});
    svg.text({frame.right() - 6, py - 6}, "A_c = " + label_number(ac, 4) + " m\u00b2",
             {{"text-anchor", "end"}, {"font-size", "12"}, {"fill", kInkColour}});
  } else {
    for (const auto& c : curves) {
      if (c.uav < 0) continue;
      const double py = y(s.critical_area(c.uav, c.fire));
      svg.line({x(0), py}, {x(minutes(c.peak_t)), py},
               {{"stroke", palette(c.uav)}, {"stroke-width", "1"}, {"stroke-dasharray", "3 3"}});
    }
  }
  svg.close();

  svg.open("g", {{"class", "area-curves"}, {"clip-path", "url(#plot-frame)"}});
  for (const auto& c : curves) {
    std::vector<Point> points;
    for (const auto& [t, a] : c.points) points.push_back({x(minutes(t)), y(a)});
    points = held_below(points, frame.top - 4);  // 4 px: the stroke stays outside the frame
    Attributes style = {{"class", c.uav >= 0 ? "area-curve" : "area-curve unserved"},
                        {"fill", "none"},
                        {"stroke", c.uav >= 0 ? palette(c.uav) : kUnservedColour},
                        {"stroke-width", "1.6"}};
    if (c.uav < 0) style.push_back({"stroke-dasharray", "5 3"});
    svg.polyline(points, style);
  }
  svg.close();

  detail::LabelPlacer labels;
  svg.open("g", {{"class", "curve-labels"}});
  for (const auto& c : curves) {
    if (c.uav < 0) {
      // An unserved fire is named where it passes the smallest A_c over the UAVs (its deadline).
      double ac = INFINITY;
      for (int u = 0; u < s.num_uavs(); ++u) ac = std::min(ac, s.critical_area(u, c.fire));
      const double a = std::min(ac, y_hi);
      const double t =
          c.growth_t0 + std::max(s.fire_model(c.fire).growth_time(c.growth_a0, a), 0.0);
      const std::string name = detail::fire_name(s, c.fire) + " unserved";
      svg.text(labels.place({x(minutes(t)), y(a)}, name, 10, 4), name,
               {{"font-size", "10"}, {"fill", kUnservedColour}});
      continue;
    }
    const std::string name = detail::fire_name(s, c.fire);
    svg.text(labels.place({x(minutes(c.peak_t)), y(c.peak_a)}, name, 10, 2), name,
             {{"font-size", "10"}, {"fill", palette(c.uav)}});
  }
  svg.close();
  detail::draw_frame_border(svg, frame);

  std::vector<detail::LegendEntry> legend;
  for (int u = 0; u < s.num_uavs(); ++u)
    legend.push_back({Swatch::line, palette(u), "served by " + detail::uav_name(s, u)});
  if (std::any_of(curves.begin(), curves.end(), [](const Curve& c) { return c.uav < 0; }))
    legend.push_back({Swatch::dashed_line, kUnservedColour, "unserved (free growth)"});
  legend.push_back({Swatch::dashed_line, s.homogeneous() ? kInkColour : "#777777",
                    s.homogeneous() ? "critical area A_c" : "A_c of each (UAV, fire) pair"});
  detail::draw_legend_rows(svg, frame.left, frame.bottom() + 50, frame.width, legend);
  return svg.str();
}

}  // namespace

namespace {

// The curves of a plan with crews, read off the evaluator's record of each crew
// (FireOutcome::spray_changes), in the colour of the crew's first member; red and dashed where
// nobody sprays the fire, never or after its crew gave up.
std::vector<Curve> crew_curves(const Scenario& s, const Evaluation& e, double t_end) {
  std::vector<Curve> curves;
  for (int f = 0; f < s.num_fires(); ++f) {
    const FireOutcome& outcome = e.fires[f];
    const detail::CrewFireCurve drawn = detail::crew_fire_curve(s, f, outcome, kSamples, kSamples);
    if (drawn.points.empty()) {
      curves.push_back(growth_curve(s, f, -1, s.appears(f), s.initial_area(f), t_end));
      continue;
    }
    Curve c{f, outcome.crew.front(), drawn.points, 0, 0};
    for (const auto& [t, a] : c.points)
      if (a > c.peak_a) c.peak_t = t, c.peak_a = a;
    curves.push_back(std::move(c));
    if (drawn.given_up)
      curves.push_back(
          growth_curve(s, f, -1, drawn.given_up->first, drawn.given_up->second, t_end));
  }
  return curves;
}

}  // namespace

std::string areas_svg(const Scenario& s, const Evaluation& e, const PlotOptions& options) {
  const double t_end = axis_end_s(s, e.metrics.completion_time_s);
  std::vector<Curve> curves;
  if (e.crews && e.fires.size() == static_cast<std::size_t>(s.num_fires())) {
    curves = crew_curves(s, e, t_end);
  } else {
    for (const Task& t : e.schedule)
      if (t.feasible) curves.push_back(served_curve(s, t));
    for (const int f : unserved_fires(s, e))
      curves.push_back(growth_curve(s, f, -1, s.appears(f), s.initial_area(f), t_end));
  }
  return area_chart_svg(s, curves, t_end, detail::view_title(s, "fire areas"),
                        detail::plan_subtitle(s, e, options.kappa));
}

std::string mission_areas_svg(const Scenario& s, const mission::MissionResult& m) {
  double last = m.metrics.completion_time_s;
  for (const auto& t : m.tasks) last = std::max(last, t.end_s);
  const double t_end = axis_end_s(s, last);
  std::vector<Curve> curves;
  std::vector<char> out(s.num_fires(), 1);
  for (const int f : detail::fires_not_out(m)) out[f] = 0;
  for (int f = 0; f < s.num_fires(); ++f) {
    // From the report on: free growth to each quench, the quench as far as it went, and growth
    // again from what an unfinished quench left, until the fire is out or the axis ends.
    double t0 = s.appears(f), a0 = s.initial_area(f);
    for (const auto& t : m.tasks) {
      if (t.fire != f) continue;
      Curve c = growth_curve(s, f, t.uav, t0, a0, t.start_s);
      c.peak_t = t.start_s, c.peak_a = t.start_area_m2;
      const double q_rate = s.quench_rate(t.uav);
      const double span = t.end_s - t.start_s;
      for (int k = 0; k <= kSamples; ++k) {
        const double tau = span * k / kSamples;
        c.points.emplace_back(t.start_s + tau,
                              s.fire_model(f).area_under_mitigation(t.start_area_m2, q_rate, tau));
      }
      if (t.completed) c.points.back().second = 0;  // the record says it went out
      t0 = t.end_s, a0 = c.points.back().second;
      curves.push_back(std::move(c));
    }
    if (!out[f] && a0 > 0) curves.push_back(growth_curve(s, f, -1, t0, a0, t_end));
  }
  return area_chart_svg(s, curves, t_end, detail::view_title(s, "mission fire areas"),
                        detail::mission_subtitle(s, m));
}

}  // namespace garst::plot
