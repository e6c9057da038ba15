#include "chart.hpp"

#include <algorithm>
#include <cmath>

#include "plan.hpp"

namespace garst::plot::detail {

namespace {
constexpr double kTickFont = 11;
constexpr double kLabelFont = 13;
constexpr double kLegendFont = 12;
constexpr double kLegendRow = 18;    // px per legend line
constexpr double kSwatchWidth = 22;  // px of symbol before each legend label
}  // namespace

std::string default_tick_format(double value) { return label_number(value, 4); }

void draw_title(SvgWriter& svg, const std::string& title, const std::string& subtitle) {
  svg.text(
      {20, 26}, title,
      {{"font-size", "17"}, {"font-weight", "bold"}, {"fill", kInkColour}, {"class", "title"}});
  if (!subtitle.empty()) svg.text({20, 46}, subtitle, {{"font-size", "12"}, {"fill", "#555555"}});
}

void draw_x_axis(SvgWriter& svg, const Frame& frame, const LinearScale& x,
                 const std::vector<double>& ticks, const std::string& label,
                 const TickFormat& format) {
  svg.open("g", {{"class", "x-axis"}});
  for (const double t : ticks) {
    const double px = x(t);
    svg.line({px, frame.top}, {px, frame.bottom()}, {{"stroke", kGridColour}});
    svg.line({px, frame.bottom()}, {px, frame.bottom() + 5}, {{"stroke", kInkColour}});
    svg.text(
        {px, frame.bottom() + 18}, format(t),
        {{"text-anchor", "middle"}, {"font-size", svg_number(kTickFont)}, {"fill", kInkColour}});
  }
  svg.text(
      {frame.left + frame.width / 2, frame.bottom() + 38}, label,
      {{"text-anchor", "middle"}, {"font-size", svg_number(kLabelFont)}, {"fill", kInkColour}});
  svg.close();
}

void draw_y_axis(SvgWriter& svg, const Frame& frame, const LinearScale& y,
                 const std::vector<double>& ticks, const std::string& label,
                 const TickFormat& format) {
  svg.open("g", {{"class", "y-axis"}});
  double widest = 0;
  for (const double t : ticks) {
    const double py = y(t);
    const std::string text = format(t);
    widest = std::max(widest, text_width(text, kTickFont));
    svg.line({frame.left, py}, {frame.right(), py}, {{"stroke", kGridColour}});
    svg.line({frame.left - 5, py}, {frame.left, py}, {{"stroke", kInkColour}});
    svg.text({frame.left - 8, py + 4}, text,
             {{"text-anchor", "end"}, {"font-size", svg_number(kTickFont)}, {"fill", kInkColour}});
  }
  const Point at{frame.left - widest - 20, frame.top + frame.height / 2};
  svg.text(at, label,
           {{"text-anchor", "middle"},
            {"font-size", svg_number(kLabelFont)},
            {"fill", kInkColour},
            {"transform", "rotate(-90 " + svg_number(at.x) + " " + svg_number(at.y) + ")"}});
  svg.close();
}

void draw_frame_border(SvgWriter& svg, const Frame& frame) {
  svg.rect(frame.left, frame.top, frame.width, frame.height,
           {{"fill", "none"}, {"stroke", kInkColour}, {"stroke-width", "1"}, {"class", "frame"}});
}

void draw_cross(SvgWriter& svg, Point at, double half, const std::string& colour,
                const std::string& css_class) {
  svg.open("g", {{"class", css_class},
                 {"stroke", colour},
                 {"stroke-width", "2.5"},
                 {"stroke-linecap", "round"}});
  svg.line({at.x - half, at.y - half}, {at.x + half, at.y + half});
  svg.line({at.x - half, at.y + half}, {at.x + half, at.y - half});
  svg.close();
}

void draw_swatch(SvgWriter& svg, Point at, Swatch swatch, const std::string& colour) {
  const Point a{at.x - 9, at.y}, b{at.x + 9, at.y};
  switch (swatch) {
    case Swatch::line: svg.line(a, b, {{"stroke", colour}, {"stroke-width", "2.5"}}); break;
    case Swatch::dashed_line:
      svg.line(a, b, {{"stroke", colour}, {"stroke-width", "2"}, {"stroke-dasharray", "5 3"}});
      break;
    case Swatch::bar: svg.rect(at.x - 9, at.y - 6, 18, 12, {{"fill", colour}}); break;
    case Swatch::hollow_bar:
      svg.rect(at.x - 9, at.y - 6, 18, 12,
               {{"fill", colour},
                {"fill-opacity", "0.25"},
                {"stroke", colour},
                {"stroke-dasharray", "3 2"}});
      break;
    case Swatch::thin_bar: svg.rect(at.x - 9, at.y - 3, 18, 6, {{"fill", colour}}); break;
    case Swatch::circle:
      svg.circle(at, 6, {{"fill", colour}, {"fill-opacity", "0.55"}, {"stroke", "#8a3b00"}});
      break;
    case Swatch::faint_circle:
      svg.circle(at, 6,
                 {{"fill", colour},
                  {"fill-opacity", "0.3"},
                  {"stroke", colour},
                  {"stroke-opacity", "0.6"}});
      break;
    case Swatch::ring:
      svg.circle(at, 4, {{"fill", colour}, {"fill-opacity", "0.55"}, {"stroke", kFireStroke}});
      svg.circle(at, 7, {{"fill", "none"}, {"stroke", kFireStroke}, {"stroke-width", "1.5"}});
      break;
    case Swatch::cross: draw_cross(svg, at, 5, colour, "legend-cross"); break;
    case Swatch::triangle:
      svg.element("polygon",
                  {{"points", svg_number(at.x) + "," + svg_number(at.y - 7) + " " +
                                  svg_number(at.x - 6) + "," + svg_number(at.y + 5) + " " +
                                  svg_number(at.x + 6) + "," + svg_number(at.y + 5)},
                   {"fill", colour},
                   {"stroke", kInkColour}});
      break;
    case Swatch::badge:
      svg.circle(at, 7, {{"fill", "white"}, {"stroke", colour}, {"stroke-width", "1.5"}});
      svg.text({at.x, at.y + 3.5}, "1",
               {{"text-anchor", "middle"}, {"font-size", "10"}, {"fill", colour}});
      break;
    case Swatch::tick:
      svg.line({at.x, at.y - 7}, {at.x, at.y + 7}, {{"stroke", colour}, {"stroke-width", "2"}});
      break;
    case Swatch::text: break;
  }
}

namespace {
double entry_width(const LegendEntry& e) {
  return (e.swatch == Swatch::text ? 0 : kSwatchWidth + 4) + text_width(e.label, kLegendFont) + 18;
}
void draw_entry(SvgWriter& svg, double x, double y, const LegendEntry& e) {
  double text_x = x;
  if (e.swatch != Swatch::text) {
    draw_swatch(svg, {x + kSwatchWidth / 2, y - 4}, e.swatch, e.colour);
    text_x += kSwatchWidth + 4;
  }
  // Text-only entries carry their colour in the text (e.g. the red list of unserved fires).
  svg.text({text_x, y}, e.label,
           {{"font-size", svg_number(kLegendFont)},
            {"fill", e.swatch == Swatch::text ? e.colour : kInkColour}});
}
}  // namespace

double draw_legend_column(SvgWriter& svg, double x, double y,
                          const std::vector<LegendEntry>& entries) {
  svg.open("g", {{"class", "legend"}});
  double row_y = y + 12;
  for (const auto& e : entries) {
    draw_entry(svg, x, row_y, e);
    row_y += kLegendRow;
  }
  svg.close();
  return row_y - y;
}

double legend_rows_height(double width, const std::vector<LegendEntry>& entries) {
  double line_x = 0;
  int lines = entries.empty() ? 0 : 1;
  for (const auto& e : entries) {
    if (line_x > 0 && line_x + entry_width(e) > width) {
      ++lines;
      line_x = 0;
    }
    line_x += entry_width(e);
  }
  return lines * kLegendRow;
}

double draw_legend_rows(SvgWriter& svg, double x, double y, double width,
                        const std::vector<LegendEntry>& entries) {
  svg.open("g", {{"class", "legend"}});
  double line_x = 0, row_y = y + 12;
  for (const auto& e : entries) {
    if (line_x > 0 && line_x + entry_width(e) > width) {
      row_y += kLegendRow;
      line_x = 0;
    }
    draw_entry(svg, x + line_x, row_y, e);
    line_x += entry_width(e);
  }
  svg.close();
  return legend_rows_height(width, entries);
}

bool LabelPlacer::free(const Box& b) const {
  return std::none_of(boxes_.begin(), boxes_.end(), [&](const Box& o) {
    return b.x < o.x + o.w && o.x < b.x + b.w && b.y < o.y + o.h && o.y < b.y + b.h;
  });
}

void LabelPlacer::reserve(double x, double y, double w, double h) {
  boxes_.push_back({x, y, w, h});
}

Point LabelPlacer::place(Point anchor, const std::string& text, double size, double clearance) {
  const double w = text_width(text, size), h = size;
  const double c = clearance + 2;
  // Top-left corners of the candidate boxes: upper right, lower right, upper left, lower left,
  // above, below, then further out.
  const std::vector<Point> candidates = {{anchor.x + c * 0.7, anchor.y - c * 0.7 - h},
                                         {anchor.x + c * 0.7, anchor.y + c * 0.7},
                                         {anchor.x - c * 0.7 - w, anchor.y - c * 0.7 - h},
                                         {anchor.x - c * 0.7 - w, anchor.y + c * 0.7},
                                         {anchor.x - w / 2, anchor.y - c - h},
                                         {anchor.x - w / 2, anchor.y + c},
                                         {anchor.x + c + 6, anchor.y - h / 2},
                                         {anchor.x - c - 6 - w, anchor.y - h / 2},
                                         {anchor.x - w / 2, anchor.y - c - 2 * h},
                                         {anchor.x - w / 2, anchor.y + c + h}};
  Box chosen{candidates[0].x, candidates[0].y, w, h};
  for (const Point& p : candidates) {
    const Box b{p.x, p.y, w, h};
    if (free(b)) {
      chosen = b;
      break;
    }
  }
  boxes_.push_back(chosen);
  return {chosen.x, chosen.y + h * 0.85};  // baseline
}

namespace {

std::string join_fires(const Scenario& s, const std::vector<int>& fires, std::size_t from,
                       std::size_t count) {
  std::string out;
  for (std::size_t i = from; i < std::min(fires.size(), from + count); ++i)
    out += (out.empty() ? "" : ", ") + fire_name(s, fires[i]);
  return out;
}

}  // namespace

void add_unserved_entries(std::vector<LegendEntry>& entries, const Scenario& s,
                          const std::string& what, const std::vector<int>& unserved) {
  entries.push_back(
      {Swatch::cross, kUnservedColour, what + ": " + std::to_string(unserved.size())});
  // The fires by name, 5 per line so that the panel keeps its width; past 8 lines the rest is
  // counted, not listed (the map marks every one of them).
  constexpr std::size_t kPerLine = 5, kMaxListed = 8 * kPerLine;
  const std::size_t listed = std::min(unserved.size(), kMaxListed);
  for (std::size_t i = 0; i < listed; i += kPerLine)
    entries.push_back({Swatch::text, kUnservedColour,
                       "  " + join_fires(s, unserved, i, std::min(kPerLine, listed - i))});
  if (unserved.size() > listed)
    entries.push_back({Swatch::text, kUnservedColour,
                       "  and " + std::to_string(unserved.size() - listed) + " more"});
}

}  // namespace garst::plot::detail
