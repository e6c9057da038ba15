// The map of an executed mission: the area to scale as on the route map, each fire at the area
// it had when first reached (ringed when it was reported after t = 0), every flight leg as flown
// (dashed up to the turn point when the UAV was diverted, ending in a cross where a UAV was
// lost), the quenches at their fires, and the fires never put out in red.
#include <algorithm>
#include <cmath>

#include "garst/plot/views.hpp"
#include "map.hpp"
#include "mission_views.hpp"
#include "plan.hpp"

namespace garst::plot {

namespace {

using detail::MapGeometry;
using mission::ExecutedTask;
using mission::Flight;
using mission::MissionResult;

const char* const kLossColour = kInkColour;

// Returns each fire's drawn radius (px), which its label keeps clear of.
std::vector<double> draw_fires(SvgWriter& svg, const Scenario& s, const MapGeometry& g,
                               const MissionResult& m, const std::vector<int>& not_out) {
  std::vector<double> reached_area(s.num_fires(), -1);
  for (auto t = m.tasks.rbegin(); t != m.tasks.rend(); ++t)  // the first quench wins
    reached_area[t->fire] = t->start_area_m2;
  std::vector<double> clearance(s.num_fires(), 0);
  svg.open("g", {{"class", "fires"}});
  for (int f = 0; f < s.num_fires(); ++f) {
    const FireSpec& spec = s.spec().fires[f];
    const bool later = s.appears(f) > 0;
    svg.open("g", {{"class", later ? "fire-group appeared" : "fire-group"}});
    svg.title(detail::fire_tooltip(s, f));
    const bool is_out = !std::binary_search(not_out.begin(), not_out.end(), f);
    clearance[f] = is_out && reached_area[f] >= 0
                       ? detail::draw_reached_fire(svg, g, s, f, reached_area[f], "fire")
                       : detail::draw_unserved_fire(svg, g, s, f);
    if (later) {
      clearance[f] += 3;
      svg.circle(g.to_px(spec.x, spec.y), clearance[f],
                 {{"class", "appeared-ring"},
                  {"fill", "none"},
                  {"stroke", kFireStroke},
                  {"stroke-width", "1.5"}});
    }
    svg.close();
  }
  svg.close();
  return clearance;
}

// One <line> per leg, classed "leg", "leg diverted" and/or "leg lost".
void draw_legs(SvgWriter& svg, const MapGeometry& g, const MissionResult& m) {
  svg.open("g", {{"class", "legs"}});
  for (const Flight& f : m.flights) {
    const Point a = g.to_px(f.from[0], f.from[1]), b = g.to_px(f.to[0], f.to[1]);
    std::string css = "leg";
    if (f.diverted) css += " diverted";
    if (f.lost) css += " lost";
    Attributes style = {{"class", css},
                        {"stroke", palette(f.uav)},
                        {"stroke-width", "2.2"},
                        {"stroke-linecap", "round"},
                        {"stroke-opacity", "0.9"}};
    if (f.diverted) style.push_back({"stroke-dasharray", "6 4"});
    svg.line(a, b, style);
  }
  // The ends, over every leg.
  for (const Flight& f : m.flights) {
    const Point b = g.to_px(f.to[0], f.to[1]);
    if (f.lost)
      detail::draw_cross(svg, b, 6, kLossColour, "lost-mark");
    else if (f.diverted)
      svg.circle(b, 4,
                 {{"class", "turn-point"},
                  {"fill", "white"},
                  {"stroke", palette(f.uav)},
                  {"stroke-width", "2"}});
  }
  svg.close();
}

// A dot in the UAV's colour on each quenched fire (hollow when the quench was not finished),
// spread around the centre when several UAVs quenched one fire.
void draw_quenches(SvgWriter& svg, const Scenario& s, const MapGeometry& g,
                   const MissionResult& m) {
  std::vector<int> seen(s.num_fires(), 0);
  svg.open("g", {{"class", "quenches"}});
  for (const ExecutedTask& t : m.tasks) {
    const FireSpec& f = s.spec().fires[t.fire];
    const int k = seen[t.fire]++;
    const Point c = g.to_px(f.x, f.y);
    const Point at{c.x + 7.0 * k, c.y};
    svg.circle(at, 3.5,
               {{"class", t.completed ? "quench-at" : "quench-at unfinished"},
                {"fill", t.completed ? palette(t.uav) : "white"},
                {"stroke", palette(t.uav)},
                {"stroke-width", "1.5"}});
  }
  svg.close();
}

std::vector<detail::LegendEntry> mission_legend(const Scenario& s, const MissionResult& m,
                                                const std::vector<int>& not_out) {
  using detail::Swatch;
  std::vector<detail::LegendEntry> entries;
  for (int u = 0; u < s.num_uavs(); ++u) {
    int quenches = 0;
    for (const ExecutedTask& t : m.tasks) quenches += t.uav == u && t.completed;
    entries.push_back({Swatch::line, palette(u),
                       detail::uav_name(s, u) + ": " + std::to_string(quenches) + " put out" +
                           (std::isfinite(s.lost(u)) ? ", lost" : "")});
  }
  entries.push_back({Swatch::triangle, "#ffffff", "UAV start"});
  entries.push_back({Swatch::dashed_line, kInkColour, "diverted leg (o: turn)"});
  entries.push_back({Swatch::cross, kLossColour, "UAV lost"});
  entries.push_back({Swatch::circle, kFireFill, "fire when first reached"});
  entries.push_back({Swatch::ring, kFireFill, "fire reported after t = 0"});
  entries.push_back({Swatch::faint_circle, kFireStroke, "fire when reported"});
  detail::add_unserved_entries(entries, s, "never put out", not_out);
  detail::add_scale_entries(entries, s);
  return entries;
}

}  // namespace

std::string mission_map_svg(const Scenario& s, const MissionResult& m) {
  const MapGeometry g = detail::map_geometry(s);
  const auto not_out = detail::fires_not_out(m);
  const auto legend = mission_legend(s, m, not_out);
  SvgWriter svg = detail::begin_map_svg(g, legend, detail::view_title(s, "mission map"),
                                        detail::mission_subtitle(s, m));
  detail::LabelPlacer labels;
  const auto clearance = draw_fires(svg, s, g, m, not_out);
  draw_legs(svg, g, m);
  draw_quenches(svg, s, g, m);
  detail::draw_uav_starts(svg, s, g, labels);
  detail::draw_fire_labels(svg, s, g, not_out, clearance, labels);
  return detail::end_map_svg(svg, g, legend);
}

}  // namespace garst::plot
