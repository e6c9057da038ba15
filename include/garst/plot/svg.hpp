// A small hand-rolled SVG toolkit for garst's pictures: an element writer that escapes every
// attribute and text, a linear (and logarithmic) scale with "nice" ticks, and one palette.
// No plotting library: the views in views.hpp are built from these pieces only.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "garst/util/xml.hpp"

namespace garst::plot {

using garst::xml_escape;  // util/xml.hpp

// A number for an SVG attribute: at most 2 decimals, no trailing zeros ("12.5", "3", "-0.25").
std::string svg_number(double value);

// A number for a human label: `digits` significant digits, no exponent for everyday magnitudes.
std::string label_number(double value, int digits = 3);

struct Point {
  double x = 0, y = 0;
};

// Attributes in the order given; values are escaped when written.
using Attributes = std::vector<std::pair<std::string, std::string>>;

// Builds one SVG document. Elements are written in call order (later ones paint over earlier
// ones); open()/close() make groups. str() closes what is still open.
class SvgWriter {
 public:
  SvgWriter(double width, double height);

  double width() const { return width_; }
  double height() const { return height_; }

  void open(std::string_view tag, const Attributes& attributes = {});
  void close();
  // An element with no content, e.g. <circle .../>.
  void element(std::string_view tag, const Attributes& attributes);
  // <title> with escaped content: the tooltip of the element (group) it is written in.
  void title(std::string_view content);
  // <text> with escaped content.
  void text(Point at, std::string_view content, const Attributes& attributes = {});

  void line(Point a, Point b, const Attributes& attributes = {});
  void rect(double x, double y, double w, double h, const Attributes& attributes = {});
  void circle(Point centre, double radius, const Attributes& attributes = {});
  // An ellipse with semi-axes rx (along its major axis) and ry, turned `rotate_deg` clockwise on
  // the page (SVG's y is down) about its centre.
  void ellipse(Point centre, double rx, double ry, double rotate_deg,
               const Attributes& attributes = {});
  void polyline(const std::vector<Point>& points, const Attributes& attributes = {});
  // A comment, e.g. to name a section; "--" is replaced so the comment stays well-formed.
  void comment(std::string_view text);

  std::string str();

 private:
  void write_attributes(const Attributes& attributes);

  double width_, height_;
  std::string out_;
  std::vector<std::string> open_tags_;
};

// Maps a data interval onto a pixel interval; the pixel interval may run backwards (SVG's y axis
// points down, a plot's up).
class LinearScale {
 public:
  LinearScale(double data_lo, double data_hi, double pixel_lo, double pixel_hi);
  double operator()(double value) const;
  double data_lo() const { return data_lo_; }
  double data_hi() const { return data_hi_; }
  double pixel_lo() const { return pixel_lo_; }
  double pixel_hi() const { return pixel_hi_; }
  double pixels_per_unit() const;  // signed

 private:
  double data_lo_, data_hi_, pixel_lo_, pixel_hi_;
};

// Tick values on [lo, hi] with a step of 1, 2 or 5 × 10^k chosen so that there are about
// `target` of them (at least 2 when lo < hi); every tick lies in [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

// The "nice" step nice_ticks uses, and [lo, hi] widened outwards to multiples of it.
double nice_step(double lo, double hi, int target = 6);
std::pair<double, double> nice_range(double lo, double hi, int target = 6);

// Categorical colours, one per UAV: 10 distinct hues without red (red means "unserved"),
// repeating after 10.
const std::string& palette(int index);

// Colours with a fixed meaning in every view.
inline constexpr const char* kUnservedColour = "#d62728";  // red: a fire nobody serves in time
inline constexpr const char* kFireFill = "#f08a24";        // orange: a fire
inline constexpr const char* kFireStroke = "#8a3b00";      // its outline
inline constexpr const char* kInkColour = "#222222";       // axes and text
inline constexpr const char* kGridColour = "#e4e4e4";

// Rough width of a text in pixels for layout (average glyph ≈ 0.58 em in sans-serif).
double text_width(std::string_view text, double font_size);

}  // namespace garst::plot
