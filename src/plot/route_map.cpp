// The route map: the mission area to scale (equal metres per pixel on both axes, y up), fires as
// circles of the area they have when a UAV reaches them, UAV starts and paths with visit order.
#include <algorithm>
#include <span>

#include "garst/plot/views.hpp"
#include "map.hpp"
#include "plan.hpp"

namespace garst::plot {

namespace {

using detail::MapGeometry;

Point place_px(const Scenario& s, const MapGeometry& g, int uav, const Place& place) {
  const auto [x, y] = place_position(s, uav, place);
  return g.to_px(x, y);
}

// Each UAV's legs (the evaluator's: under `skip` none to a fire reached too late) as one path.
void draw_paths(SvgWriter& svg, const Scenario& s, const MapGeometry& g, const Evaluation& e) {
  svg.open("g", {{"class", "paths"}});
  for (int u = 0; u < s.num_uavs(); ++u) {
    const std::span<const Leg> legs = e.legs_of(u);
    if (legs.empty()) continue;
    std::vector<Point> points = {place_px(s, g, u, legs.front().from)};
    for (const Leg& leg : legs) points.push_back(place_px(s, g, u, leg.to));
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
                      const Evaluation& e) {
  svg.open("g", {{"class", "visit-order"}});
  for (int u = 0; u < s.num_uavs(); ++u) {
    const std::span<const Leg> legs = e.legs_of(u);
    for (std::size_t k = 0; k < legs.size(); ++k) {
      const Point from = place_px(s, g, u, legs[k].from), to = place_px(s, g, u, legs[k].to);
      const Point at{from.x + 0.55 * (to.x - from.x), from.y + 0.55 * (to.y - from.y)};
      svg.circle(at, 7.5, {{"fill", "white"}, {"stroke", palette(u)}, {"stroke-width", "1.5"}});
      svg.text({at.x, at.y + 3.5}, std::to_string(k + 1),
               {{"text-anchor", "middle"},
                {"font-size", "10"},
                {"font-weight", "bold"},
                {"fill", palette(u)}});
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
    clearance[f] = reached_area[f] >= 0
                       ? detail::draw_reached_fire(svg, g, s, f, reached_area[f], "fire")
                       : detail::draw_unserved_fire(svg, g, s, f);
  }
  svg.close();
  return clearance;
}

std::vector<detail::LegendEntry> map_legend(const Scenario& s, const Evaluation& e,
                                            const std::vector<int>& unserved) {
  using detail::Swatch;
  std::vector<detail::LegendEntry> entries;
  for (int u = 0; u < s.num_uavs(); ++u) {
    const std::size_t k = e.legs_of(u).size();
    entries.push_back(
        {Swatch::line, palette(u),
         detail::uav_name(s, u) + ": " + std::to_string(k) + (k == 1 ? " fire" : " fires")});
  }
  entries.push_back({Swatch::triangle, "#ffffff", "UAV start"});
  entries.push_back({Swatch::badge, kInkColour, "visit order"});
  entries.push_back({Swatch::circle, kFireFill, "fire when reached"});
  entries.push_back({Swatch::faint_circle, kFireStroke, "fire at t = 0"});
  detail::add_unserved_entries(entries, s, "unserved", unserved);
  detail::add_scale_entries(entries, s);
  return entries;
}

}  // namespace

std::string route_map_svg(const Scenario& s, const Evaluation& e, const PlotOptions& options) {
  const MapGeometry g = detail::map_geometry(s);
  const auto unserved = unserved_fires(s, e);
  const auto legend = map_legend(s, e, unserved);
  SvgWriter svg = detail::begin_map_svg(g, legend, detail::view_title(s, "route map"),
                                        detail::plan_subtitle(s, e, options.kappa));
  detail::LabelPlacer labels;
  const auto clearance = draw_fires(svg, s, g, e);
  draw_paths(svg, s, g, e);
  draw_visit_order(svg, s, g, e);
  detail::draw_uav_starts(svg, s, g, labels);
  detail::draw_fire_labels(svg, s, g, unserved, clearance, labels);
  return detail::end_map_svg(svg, g, legend);
}

}  // namespace garst::plot
