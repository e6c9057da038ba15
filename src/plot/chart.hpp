// Pieces shared by the views (private to src/plot): the plot frame, axes with ticks and grid,
// titles, a legend and a label placer that avoids overlaps.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "garst/model/scenario.hpp"
#include "garst/plot/svg.hpp"

namespace garst::plot::detail {

// The rectangle data is drawn in, in pixels.
struct Frame {
  double left = 0, top = 0, width = 0, height = 0;
  double right() const { return left + width; }
  double bottom() const { return top + height; }
};

using TickFormat = std::function<std::string(double)>;
std::string default_tick_format(double value);

void draw_title(SvgWriter& svg, const std::string& title, const std::string& subtitle);

// Axes along the frame's bottom / left edge with tick labels, light grid lines across the frame
// and the axis label (which should carry the unit, e.g. "time (min)").
void draw_x_axis(SvgWriter& svg, const Frame& frame, const LinearScale& x,
                 const std::vector<double>& ticks, const std::string& label,
                 const TickFormat& format = default_tick_format);
void draw_y_axis(SvgWriter& svg, const Frame& frame, const LinearScale& y,
                 const std::vector<double>& ticks, const std::string& label,
                 const TickFormat& format = default_tick_format);
void draw_frame_border(SvgWriter& svg, const Frame& frame);

// A legend entry's symbol.
enum class Swatch {
  line,
  dashed_line,
  bar,
  hollow_bar,
  thin_bar,
  circle,
  faint_circle,
  ring,
  cross,
  triangle,
  badge,
  tick,
  text
};

struct LegendEntry {
  Swatch swatch;
  std::string colour;
  std::string label;
};

// Entries stacked in one column at (x, y); returns the height used.
double draw_legend_column(SvgWriter& svg, double x, double y,
                          const std::vector<LegendEntry>& entries);
// Entries laid out in rows across `width`, starting at (x, y); returns the height used.
double draw_legend_rows(SvgWriter& svg, double x, double y, double width,
                        const std::vector<LegendEntry>& entries);
// Height draw_legend_rows would use, to size the canvas first.
double legend_rows_height(double width, const std::vector<LegendEntry>& entries);

// Draws one symbol centred at `at`.
void draw_swatch(SvgWriter& svg, Point at, Swatch swatch, const std::string& colour);
void draw_cross(SvgWriter& svg, Point at, double half, const std::string& colour,
                const std::string& css_class);

// Greedy label placement: a label goes to the first of a few candidate offsets around its anchor
// whose box overlaps no label placed before (else to the first candidate).
class LabelPlacer {
 public:
  // Returns the text's baseline-left position for a label of `text` at font size `size`
  // near `anchor`, keeping `clearance` pixels from it (e.g. a circle's radius).
  Point place(Point anchor, const std::string& text, double size, double clearance);
  // Reserve a box nothing may overlap (x, y = top-left).
  void reserve(double x, double y, double w, double h);

 private:
  struct Box {
    double x, y, w, h;
  };
  bool free(const Box& b) const;
  std::vector<Box> boxes_;
};

// Legend lines: "<what>: N", then the fires by name, 5 per line, at most 8 lines (the rest
// counted): the route maps' panel and the Gantt's list under the chart.
void add_unserved_entries(std::vector<LegendEntry>& entries, const Scenario& s,
                          const std::string& what, const std::vector<int>& unserved);

}  // namespace garst::plot::detail
