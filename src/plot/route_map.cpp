// The route map: the mission area to scale (equal metres per pixel on both axes, y up), fires as
// circles of the area they have when a UAV reaches them, UAV starts and paths with visit order.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "chart.hpp"
#include "garst/plot/views.hpp"
#include "plan.hpp"

namespace garst::plot {

namespace {

using detail::Frame;

constexpr double kCanvasWidth = 900;
constexpr double kMaxPlotSide = 600;  // px, the longer side of the area
constexpr double kLegendWidth = 200;  // px, the panel right of the map
constexpr double kMinFireRadius = 3;  // px: a fire stays visible however small it is
constexpr double kMinUnservedRadius = 7;
const char* const kFireFill = "#f08a24";
const char* const kFireStroke = "#8a3b00";

struct Extent {
  double x0, y0, x1, y1;  // metres
};

// spec.area when the file gives one (origin at 0, 0); else the bounding box of UAVs and fires
// widened by 5 % of its larger side (at least 10 m) so that nothing sits on the border.
Extent map_extent(const Scenario& s) {
  if (s.spec().area) return {0, 0, s.spec().area->width, s.spec().area->height};
  Extent e{INFINITY, INFINITY, -INFINITY, -INFINITY};
  auto include = [&](double x, double y) {
    e.x0 = std::min(e.x0, x), e.y0 = std::min(e.y0, y), e.x1 = std::max(e.x1, x),
    e.y1 = std::max(e.y1, y);
  };
  for (const auto& u : s.spec().uavs) include(u.x, u.y);
  for (const auto& f : s.spec().fires) include(f.x, f.y);
  if (!std::isfinite(e.x0)) return {0, 0, 1000, 1000};  // nothing to show
  const double margin = std::max(10.0, 0.05 * std::max(e.x1 - e.x0, e.y1 - e.y0));
  return {e.x0 - margin, e.y0 - margin, e.x1 + margin, e.y1 + margin};
}

struct MapGeometry {
  Frame frame;
  LinearScale x, y;
  double pixels_per_metre;
  Point to_px(double mx, double my) const { return {x(mx), y(my)}; }
};

MapGeometry map_geometry(const Extent& e) {
  const double w = std::max(e.x1 - e.x0, 1e-9), h = std::max(e.y1 - e.y0, 1e-9);
  const double ppm = kMaxPlotSide / std::max(w, h);
  const Frame frame{80, 70, w * ppm, h * ppm};
  // y up: the area's bottom edge (y0) maps to the frame's bottom.
  return {frame, LinearScale(e.x0, e.x1, frame.left, frame.right()),
          LinearScale(e.y0, e.y1, frame.bottom(), frame.top), ppm};
}

double radius_of(double area_m2) { return std::sqrt(std::max(area_m2, 0.0) / std::numbers::pi); }

void draw_paths(SvgWriter& svg, const Scenario& s, const MapGeometry& g,
                const std::vector<std::vector<detail::Leg>>& legs) {
  svg.open("g", {{"class", "paths"}});
  for (int u = 0; u < s.num_uavs(); ++u) {
    if (legs[u].empty()) continue;
    std::vector<Point> points = {g.to_px(s.spec().uavs[u].x, s.spec().uavs[u].y)};
    for (const auto& leg : legs[u])
      points.push_back(g.to_px(s.spec().fires[leg.task->fire].x, s.spec().fires[leg.task->fire].y));
    svg.polyline(points, {{"class", "uav-path"},
                          {"fill", "none"},
                          {"stroke", palette(u)},
                          {"stroke-width", "2.2"},
                          {"stroke-linejoin", "round"},
                          {"stroke-opacity", "0.9"}});
  }
  svg.close();
}

// A numbered badge on each leg, at 55 % of the way so that two opposite legs between the same
// fires do not hide each other's numbers.
void draw_visit_order(SvgWriter& svg, const Scenario& s, const MapGeometry& g,
                      const std::vector<std::vector<detail::Leg>>& legs) {
  svg.open("g", {{"class", "visit-order"}});
  for (int u = 0; u < s.num_uavs(); ++u) {
    Point from = g.to_px(s.spec().uavs[u].x, s.spec().uavs[u].y);
    for (std::size_t k = 0; k < legs[u].size(); ++k) {
      const auto& f = s.spec().fires[legs[u][k].task->fire];
      const Point to = g.to_px(f.x, f.y);
      const Point at{from.x + 0.55 * (to.x - from.x), from.y + 0.55 * (to.y - from.y)};
      svg.circle(at, 7.5, {{"fill", "white"}, {"stroke", palette(u)}, {"stroke-width", "1.5"}});
      svg.text({at.x, at.y + 3.5}, std::to_string(k + 1),
               {{"text-anchor", "middle"},
                {"font-size", "10"},
                {"font-weight", "bold"},
                {"fill", palette(u)}});
      from = to;
    }
  }
  svg.close();
}

// Returns each fire's drawn radius (px), which its label keeps clear of.
std::vector<double> draw_fires(SvgWriter& svg, const Scenario& s, const MapGeometry& g,
                               const Evaluation& e) {
  std::vector<double> reached_area(s.num_fires(), -1);
  for (const Task& t : e.schedule)
    if (t.feasible) reached_area[t.fire] = t.start_area_m2;
  std::vector<double> clearance(s.num_fires(), 0);
  svg.open("g", {{"class", "fires"}});
  for (int f = 0; f < s.num_fires(); ++f) {
    const auto& spec = s.spec().fires[f];
    const Point c = g.to_px(spec.x, spec.y);
    const double r0 = std::max(radius_of(spec.initial_area) * g.pixels_per_metre, 1.5);
    if (reached_area[f] >= 0) {
      const double r = std::max(radius_of(reached_area[f]) * g.pixels_per_metre, kMinFireRadius);
      svg.circle(c, r,
                 {{"class", "fire"},
                  {"fill", kFireFill},
                  {"fill-opacity", "0.55"},
                  {"stroke", kFireStroke}});
      svg.circle(c, std::min(r0, r),
                 {{"class", "fire-initial"}, {"fill", kFireStroke}, {"fill-opacity", "0.3"}});
      clearance[f] = r;
    } else {
      const double r = std::max(r0, kMinUnservedRadius);
      svg.circle(c, r,
                 {{"class", "fire unserved"},
                  {"fill", kUnservedColour},
                  {"fill-opacity", "0.12"},
                  {"stroke", kUnservedColour},
                  {"stroke-width", "1.5"},
                  {"stroke-dasharray", "4 2"}});
      detail::draw_cross(svg, c, r * 0.75, kUnservedColour, "unserved-mark");
      clearance[f] = r;
    }
  }
  svg.close();
  return clearance;
}

// Labels last, so that no path paints over them.
void draw_fire_labels(SvgWriter& svg, const Scenario& s, const MapGeometry& g,
                      const std::vector<int>& unserved, const std::vector<double>& clearance,
                      detail::LabelPlacer& labels) {
  svg.open("g", {{"class", "fire-labels"}});
  for (int f = 0; f < s.num_fires(); ++f) {
    const auto& spec = s.spec().fires[f];
    const bool is_unserved = std::binary_search(unserved.begin(), unserved.end(), f);
    const std::string text = detail::fire_name(f);
    const Point at = labels.place(g.to_px(spec.x, spec.y), text, 11, clearance[f]);
    svg.text(at, text,
             {{"class", "fire-label"},
              {"font-size", "11"},
              {"font-weight", is_unserved ? "bold" : "normal"},
              {"fill", is_unserved ? kUnservedColour : kInkColour}});
  }
  svg.close();
}

void draw_uav_starts(SvgWriter& svg, const Scenario& s, const MapGeometry& g,
                     detail::LabelPlacer& labels) {
  svg.open("g", {{"class", "uav-starts"}});
  for (int u = 0; u < s.num_uavs(); ++u) {
    const Point c = g.to_px(s.spec().uavs[u].x, s.spec().uavs[u].y);
    detail::draw_swatch(svg, c, detail::Swatch::triangle, palette(u));
    const std::string text = "U" + std::to_string(u);
    svg.text(labels.place(c, text, 11, 7), text,
             {{"class", "uav-label"},
              {"font-size", "11"},
              {"font-weight", "bold"},
              {"fill", palette(u)}});
  }
  svg.close();
}

std::string join_fires(const std::vector<int>& fires, std::size_t from, std::size_t count) {
  std::string out;
  for (std::size_t i = from; i < std::min(fires.size(), from + count); ++i)
    out += (out.empty() ? "" : ", ") + detail::fire_name(fires[i]);
  return out;
}

std::vector<detail::LegendEntry> map_legend(const Scenario& s,
                                            const std::vector<std::vector<detail::Leg>>& legs,
                                            const std::vector<int>& unserved) {
  using detail::Swatch;
  std::vector<detail::LegendEntry> entries;
  for (int u = 0; u < s.num_uavs(); ++u) {
    const std::size_t k = legs[u].size();
    entries.push_back(
        {Swatch::line, palette(u),
         "UAV " + std::to_string(u) + ": " + std::to_string(k) + (k == 1 ? " fire" : " fires")});
  }
  entries.push_back({Swatch::triangle, "#ffffff", "UAV start"});
  entries.push_back({Swatch::badge, kInkColour, "visit order"});
  entries.push_back({Swatch::circle, kFireFill, "fire when reached"});
  entries.push_back({Swatch::faint_circle, kFireStroke, "fire at t = 0"});
  entries.push_back(
      {Swatch::cross, kUnservedColour, "unserved: " + std::to_string(unserved.size())});
  // The unserved fires by name, 5 per line so that the panel keeps its width; past 8 lines
  // the rest is counted, not listed (the map marks every one of them).
  constexpr std::size_t kPerLine = 5, kMaxListed = 8 * kPerLine;
  const std::size_t listed = std::min(unserved.size(), kMaxListed);
  for (std::size_t i = 0; i < listed; i += kPerLine)
    entries.push_back({Swatch::text, kUnservedColour,
                       "  " + join_fires(unserved, i, std::min(kPerLine, listed - i))});
  if (unserved.size() > listed)
    entries.push_back({Swatch::text, kUnservedColour,
                       "  and " + std::to_string(unserved.size() - listed) + " more"});
  entries.push_back({Swatch::text, kInkColour, "circles to scale"});
  entries.push_back({Swatch::text, kInkColour, "(at least " + svg_number(kMinFireRadius) + " px)"});
  return entries;
}

}  // namespace

std::string route_map_svg(const Scenario& s, const Evaluation& e, const PlotOptions& options) {
  const MapGeometry g = map_geometry(map_extent(s));
  const auto legs = detail::flown_legs(s, e, options.policy);
  const auto unserved = unserved_fires(s, e);
  const auto legend = map_legend(s, legs, unserved);
  const double legend_height = 18.0 * static_cast<double>(legend.size()) + 20;
  const double height = std::max(g.frame.bottom() + 55, g.frame.top + legend_height + 10);
  const double width = std::max(kCanvasWidth, g.frame.right() + 30 + kLegendWidth);

  SvgWriter svg(width, height);
  detail::draw_title(svg, detail::view_title(s, "route map"),
                     detail::plan_subtitle(s, e, options.kappa));
  const auto ticks_x = nice_ticks(g.x.data_lo(), g.x.data_hi(), 6);
  const auto ticks_y = nice_ticks(g.y.data_lo(), g.y.data_hi(), 6);
  detail::draw_x_axis(svg, g.frame, g.x, ticks_x, "x (m)");
  detail::draw_y_axis(svg, g.frame, g.y, ticks_y, "y (m)");

  detail::LabelPlacer labels;
  svg.open("g", {{"class", "map"}});
  const auto clearance = draw_fires(svg, s, g, e);
  draw_paths(svg, s, g, legs);
  draw_visit_order(svg, s, g, legs);
  draw_uav_starts(svg, s, g, labels);
  draw_fire_labels(svg, s, g, unserved, clearance, labels);
  svg.close();
  detail::draw_frame_border(svg, g.frame);
  detail::draw_legend_column(svg, g.frame.right() + 30, g.frame.top, legend);
  return svg.str();
}

}  // namespace garst::plot
