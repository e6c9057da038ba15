// Pieces of the map views (private to src/plot), shared by the plan's route map and the mission
// map: the area to scale, fire circles, UAV starts, fire labels and the list of unserved fires.
#pragma once

#include <string>
#include <vector>

#include "chart.hpp"
#include "garst/model/scenario.hpp"
#include "garst/plot/svg.hpp"

namespace garst::plot::detail {

inline constexpr double kMinFireRadius = 3;  // px: a fire stays visible however small it is
inline constexpr double kMinUnservedRadius = 7;
inline constexpr double kMapLegendWidth = 200;  // px, the panel right of the map

// The area to scale: equal metres per pixel on both axes, y up.
struct MapGeometry {
  Frame frame;
  LinearScale x, y;
  double pixels_per_metre;
  Point to_px(double mx, double my) const { return {x(mx), y(my)}; }
};

// spec.area when the file gives one (origin at 0, 0); else the bounding box of UAVs and fires
// widened by 5 % of its larger side (at least 10 m) so that nothing sits on the border.
MapGeometry map_geometry(const Scenario& s);
// A map view's canvas, sized for the map and `legend` beside it, with the title and the axes in
// metres; it ends inside the group the map is drawn in. end_map_svg closes that group and adds
// the frame and the legend.
SvgWriter begin_map_svg(const MapGeometry& g, const std::vector<LegendEntry>& legend,
                        const std::string& title, const std::string& subtitle);
std::string end_map_svg(SvgWriter& svg, const MapGeometry& g,
                        const std::vector<LegendEntry>& legend);

double radius_of(double area_m2);  // m, of a disc of that area

// Fire `fire`'s outline when its area is `area_m2` (Scenario::fire_model: a circle without wind,
// the wind's ellipse with its head downwind otherwise), its radius or semi-major axis kept in
// [min_px, max_px]. Returns how far the outline reaches from the fire's point (px).
double draw_fire_outline(SvgWriter& svg, const MapGeometry& g, const Scenario& s, int fire,
                         double area_m2, double min_px, double max_px,
                         const Attributes& attributes);
// A fire drawn at the area it had when reached; its size at first report (faint) inside.
// Returns how far it reaches from the fire's point (px).
double draw_reached_fire(SvgWriter& svg, const MapGeometry& g, const Scenario& s, int fire,
                         double reached_area_m2, const std::string& css_class);
// A fire nobody put out: a red dashed outline with a cross. Returns its reach (px).
double draw_unserved_fire(SvgWriter& svg, const MapGeometry& g, const Scenario& s, int fire);

// UAV starts as triangles with their names.
void draw_uav_starts(SvgWriter& svg, const Scenario& s, const MapGeometry& g, LabelPlacer& labels);
// Every fire's name, kept `clearance[f]` px from its centre; unserved ones (sorted) in red.
void draw_fire_labels(SvgWriter& svg, const Scenario& s, const MapGeometry& g,
                      const std::vector<int>& unserved, const std::vector<double>& clearance,
                      LabelPlacer& labels);

// Legend lines saying that circles (and ellipses: wind-driven fires) are to scale.
void add_scale_entries(std::vector<LegendEntry>& entries, const Scenario& s);

}  // namespace garst::plot::detail
