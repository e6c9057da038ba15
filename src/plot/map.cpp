#include "map.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "plan.hpp"

namespace garst::plot::detail {

namespace {

constexpr double kCanvasWidth = 900;
constexpr double kMaxPlotSide = 600;  // px, the longer side of the area

struct Extent {
  double x0, y0, x1, y1;  // metres
};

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

}  // namespace

MapGeometry map_geometry(const Scenario& s) {
  const Extent e = map_extent(s);
  const double w = std::max(e.x1 - e.x0, 1e-9), h = std::max(e.y1 - e.y0, 1e-9);
  const double ppm = kMaxPlotSide / std::max(w, h);
  const Frame frame{80, 70, w * ppm, h * ppm};
  // y up: the area's bottom edge (y0) maps to the frame's bottom.
  return {frame, LinearScale(e.x0, e.x1, frame.left, frame.right()),
          LinearScale(e.y0, e.y1, frame.bottom(), frame.top), ppm};
}

SvgWriter begin_map_svg(const MapGeometry& g, const std::vector<LegendEntry>& legend,
                        const std::string& title, const std::string& subtitle) {
  const double legend_height = 18.0 * static_cast<double>(legend.size()) + 20;
  SvgWriter svg(std::max(kCanvasWidth, g.frame.right() + 30 + kMapLegendWidth),
                std::max(g.frame.bottom() + 55, g.frame.top + legend_height + 10));
  draw_title(svg, title, subtitle);
  draw_x_axis(svg, g.frame, g.x, nice_ticks(g.x.data_lo(), g.x.data_hi(), 6), "x (m)");
  draw_y_axis(svg, g.frame, g.y, nice_ticks(g.y.data_lo(), g.y.data_hi(), 6), "y (m)");
  svg.open("g", {{"class", "map"}});
  return svg;
}

std::string end_map_svg(SvgWriter& svg, const MapGeometry& g,
                        const std::vector<LegendEntry>& legend) {
  svg.close();
  draw_frame_border(svg, g.frame);
  draw_legend_column(svg, g.frame.right() + 30, g.frame.top, legend);
  return svg.str();
}

double radius_of(double area_m2) { return std::sqrt(std::max(area_m2, 0.0) / std::numbers::pi); }

namespace {

// The drawn radius (windless) or semi-major axis of a fire's outline at `area_m2`, px, in
// [min_px, max_px].
double outline_px(const MapGeometry& g, const FireModel& model, double area_m2, double min_px,
                  double max_px) {
  const double size_m = model.ellipse(std::max(area_m2, 0.0)).semi_major;  // the radius if windless
  return std::min(std::max(size_m * g.pixels_per_metre, min_px), max_px);
}

}  // namespace

double draw_fire_outline(SvgWriter& svg, const MapGeometry& g, const Scenario& s, int fire,
                         double area_m2, double min_px, double max_px,
                         const Attributes& attributes) {
  const FireSpec& spec = s.spec().fires[fire];
  const Point c = g.to_px(spec.x, spec.y);
  const FireModel& model = s.fire_model(fire);
  const double a = outline_px(g, model, area_m2, min_px, max_px);
  if (model.windless()) {  // a circle, drawn as before wind was modelled
    svg.circle(c, a, attributes);
    return a;
  }
  // The ignition point is the rear focus, e·a behind the centre (docs/model.md#wind-driven-fires).
  const double offset = model.eccentricity() * a;
  const double hx = model.heading_x(), hy = model.heading_y();
  const Point centre{c.x + offset * hx, c.y - offset * hy};  // the page's y is down
  const double angle = std::atan2(-hy, hx) * 180 / std::numbers::pi;
  svg.ellipse(centre, a, a / model.length_to_width(), angle, attributes);
  return offset + a;
}

double draw_reached_fire(SvgWriter& svg, const MapGeometry& g, const Scenario& s, int fire,
                         double reached_area_m2, const std::string& css_class) {
  const double reach = draw_fire_outline(svg, g, s, fire, reached_area_m2, kMinFireRadius, INFINITY,
                                         {{"class", css_class},
                                          {"fill", kFireFill},
                                          {"fill-opacity", "0.55"},
                                          {"stroke", kFireStroke}});
  // The size when first reported, inside (never larger than the outline above).
  const double a_outer =
      outline_px(g, s.fire_model(fire), reached_area_m2, kMinFireRadius, INFINITY);
  draw_fire_outline(svg, g, s, fire, s.initial_area(fire), 1.5, a_outer,
                    {{"class", "fire-initial"}, {"fill", kFireStroke}, {"fill-opacity", "0.3"}});
  return reach;
}

double draw_unserved_fire(SvgWriter& svg, const MapGeometry& g, const Scenario& s, int fire) {
  const double reach =
      draw_fire_outline(svg, g, s, fire, s.initial_area(fire), kMinUnservedRadius, INFINITY,
                        {{"class", "fire unserved"},
                         {"fill", kUnservedColour},
                         {"fill-opacity", "0.12"},
                         {"stroke", kUnservedColour},
                         {"stroke-width", "1.5"},
                         {"stroke-dasharray", "4 2"}});
  const FireSpec& spec = s.spec().fires[fire];
  const double cross = s.fire_model(fire).windless() ? reach : kMinUnservedRadius;
  draw_cross(svg, g.to_px(spec.x, spec.y), cross * 0.75, kUnservedColour, "unserved-mark");
  return reach;
}

void draw_uav_starts(SvgWriter& svg, const Scenario& s, const MapGeometry& g, LabelPlacer& labels) {
  svg.open("g", {{"class", "uav-starts"}});
  for (int u = 0; u < s.num_uavs(); ++u) {
    const Point c = g.to_px(s.spec().uavs[u].x, s.spec().uavs[u].y);
    draw_swatch(svg, c, Swatch::triangle, palette(u));
    const std::string& text = uav_name(s, u);
    svg.text(labels.place(c, text, 11, 7), text,
             {{"class", "uav-label"},
              {"font-size", "11"},
              {"font-weight", "bold"},
              {"fill", palette(u)}});
  }
  svg.close();
}

void draw_fire_labels(SvgWriter& svg, const Scenario& s, const MapGeometry& g,
                      const std::vector<int>& unserved, const std::vector<double>& clearance,
                      LabelPlacer& labels) {
  svg.open("g", {{"class", "fire-labels"}});
  for (int f = 0; f < s.num_fires(); ++f) {
    const auto& spec = s.spec().fires[f];
    const bool is_unserved = std::binary_search(unserved.begin(), unserved.end(), f);
    const std::string& text = fire_name(s, f);
    const Point at = labels.place(g.to_px(spec.x, spec.y), text, 11, clearance[f]);
    svg.text(at, text,
             {{"class", "fire-label"},
              {"font-size", "11"},
              {"font-weight", is_unserved ? "bold" : "normal"},
              {"fill", is_unserved ? kUnservedColour : kInkColour}});
  }
  svg.close();
}

void add_scale_entries(std::vector<LegendEntry>& entries, const Scenario& s) {
  entries.push_back({Swatch::text, kInkColour, "circles to scale"});
  entries.push_back({Swatch::text, kInkColour, "(at least " + svg_number(kMinFireRadius) + " px)"});
  for (int f = 0; f < s.num_fires(); ++f) {
    if (s.fire_model(f).windless()) continue;
    entries.push_back({Swatch::text, kInkColour, "ellipses: wind-driven,"});
    entries.push_back({Swatch::text, kInkColour, "head downwind"});
    return;
  }
}

}  // namespace garst::plot::detail
