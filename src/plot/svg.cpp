#include "garst/plot/svg.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "garst/util/error.hpp"

namespace garst::plot {

namespace {

// printf into a std::string, then strip trailing zeros after a decimal point.
std::string trimmed(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  std::string s(buffer);
  if (s.find('.') != std::string::npos && s.find('e') == std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

}  // namespace

std::string svg_number(double value) {
  if (!std::isfinite(value)) return "0";  // never write nan/inf into an attribute
  return trimmed("%.2f", value);
}

std::string label_number(double value, int digits) {
  if (!std::isfinite(value)) return value > 0 ? "inf" : "nan";
  const double magnitude = std::fabs(value);
  if (magnitude != 0 && (magnitude >= 1e7 || magnitude < 1e-3)) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
    return buffer;
  }
  // Enough decimals for `digits` significant digits, none beyond the units for big numbers.
  const int integer_digits =
      magnitude >= 1 ? static_cast<int>(std::floor(std::log10(magnitude))) + 1 : 0;
  const int decimals = std::clamp(digits - integer_digits, 0, 6);
  char format[16];
  std::snprintf(format, sizeof format, "%%.%df", decimals);
  return trimmed(format, value);
}

SvgWriter::SvgWriter(double width, double height) : width_(width), height_(height) {
  out_ = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  open("svg", {{"xmlns", "http://www.w3.org/2000/svg"},
               {"width", svg_number(width)},
               {"height", svg_number(height)},
               {"viewBox", "0 0 " + svg_number(width) + " " + svg_number(height)},
               {"font-family", "DejaVu Sans, Helvetica, Arial, sans-serif"},
               {"font-size", "13"}});
  rect(0, 0, width, height, {{"fill", "white"}});
}

void SvgWriter::write_attributes(const Attributes& attributes) {
  for (const auto& [key, value] : attributes) out_ += " " + key + "=\"" + xml_escape(value) + "\"";
}

void SvgWriter::open(std::string_view tag, const Attributes& attributes) {
  out_ += std::string(open_tags_.size(), ' ') + "<" + std::string(tag);
  write_attributes(attributes);
  out_ += ">\n";
  open_tags_.emplace_back(tag);
}

void SvgWriter::close() {
  if (open_tags_.empty()) return;
  const std::string tag = open_tags_.back();
  open_tags_.pop_back();
  out_ += std::string(open_tags_.size(), ' ') + "</" + tag + ">\n";
}

void SvgWriter::element(std::string_view tag, const Attributes& attributes) {
  out_ += std::string(open_tags_.size(), ' ') + "<" + std::string(tag);
  write_attributes(attributes);
  out_ += "/>\n";
}

void SvgWriter::title(std::string_view content) {
  out_ += std::string(open_tags_.size(), ' ') + "<title>" + xml_escape(content) + "</title>\n";
}

void SvgWriter::text(Point at, std::string_view content, const Attributes& attributes) {
  Attributes all = {{"x", svg_number(at.x)}, {"y", svg_number(at.y)}};
  all.insert(all.end(), attributes.begin(), attributes.end());
  out_ += std::string(open_tags_.size(), ' ') + "<text";
  write_attributes(all);
  out_ += ">" + xml_escape(content) + "</text>\n";
}

void SvgWriter::line(Point a, Point b, const Attributes& attributes) {
  Attributes all = {{"x1", svg_number(a.x)},
                    {"y1", svg_number(a.y)},
                    {"x2", svg_number(b.x)},
                    {"y2", svg_number(b.y)}};
  all.insert(all.end(), attributes.begin(), attributes.end());
  element("line", all);
}

void SvgWriter::rect(double x, double y, double w, double h, const Attributes& attributes) {
  Attributes all = {{"x", svg_number(x)},
                    {"y", svg_number(y)},
                    {"width", svg_number(std::max(w, 0.0))},
                    {"height", svg_number(std::max(h, 0.0))}};
  all.insert(all.end(), attributes.begin(), attributes.end());
  element("rect", all);
}

void SvgWriter::circle(Point centre, double radius, const Attributes& attributes) {
  Attributes all = {
      {"cx", svg_number(centre.x)}, {"cy", svg_number(centre.y)}, {"r", svg_number(radius)}};
  all.insert(all.end(), attributes.begin(), attributes.end());
  element("circle", all);
}

void SvgWriter::ellipse(Point centre, double rx, double ry, double rotate_deg,
                        const Attributes& attributes) {
  Attributes all = {{"cx", svg_number(centre.x)},
                    {"cy", svg_number(centre.y)},
                    {"rx", svg_number(rx)},
                    {"ry", svg_number(ry)},
                    {"transform", "rotate(" + svg_number(rotate_deg) + " " + svg_number(centre.x) +
                                      " " + svg_number(centre.y) + ")"}};
  all.insert(all.end(), attributes.begin(), attributes.end());
  element("ellipse", all);
}

void SvgWriter::polyline(const std::vector<Point>& points, const Attributes& attributes) {
  std::string list;
  for (const Point& p : points)
    list += (list.empty() ? "" : " ") + svg_number(p.x) + "," + svg_number(p.y);
  Attributes all = {{"points", list}};
  all.insert(all.end(), attributes.begin(), attributes.end());
  element("polyline", all);
}

void SvgWriter::comment(std::string_view text) {
  std::string safe(text);
  for (std::size_t at; (at = safe.find("--")) != std::string::npos;) safe.replace(at, 2, "- ");
  out_ += std::string(open_tags_.size(), ' ') + "<!-- " + safe + " -->\n";
}

std::string SvgWriter::str() {
  while (!open_tags_.empty()) close();
  return out_;
}

LinearScale::LinearScale(double data_lo, double data_hi, double pixel_lo, double pixel_hi)
    : data_lo_(data_lo), data_hi_(data_hi), pixel_lo_(pixel_lo), pixel_hi_(pixel_hi) {
  // An empty data interval would divide by zero; centre it in a unit interval instead.
  if (!(data_hi_ > data_lo_)) {
    data_lo_ -= 0.5;
    data_hi_ = data_lo_ + 1.0;
  }
}

double LinearScale::operator()(double value) const {
  return pixel_lo_ + (value - data_lo_) * pixels_per_unit();
}

double LinearScale::pixels_per_unit() const {
  return (pixel_hi_ - pixel_lo_) / (data_hi_ - data_lo_);
}

double nice_step(double lo, double hi, int target) {
  const double span = hi - lo;
  if (!(span > 0) || !std::isfinite(span)) return 1.0;
  const double raw = span / std::max(target, 1);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw) return m * decade;
  return 10.0 * decade;
}

std::pair<double, double> nice_range(double lo, double hi, int target) {
  const double step = nice_step(lo, hi, target);
  return {std::floor(lo / step) * step, std::ceil(hi / step) * step};
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo) || !std::isfinite(hi - lo)) return {lo};
  const double step = nice_step(lo, hi, target);
  std::vector<double> ticks;
  const double tolerance = step * 1e-9;  // so that hi itself counts despite rounding
  for (double k = std::ceil((lo - tolerance) / step);; ++k) {
    const double t = k * step;
    if (t > hi + tolerance) break;
    ticks.push_back(std::fabs(t) < tolerance ? 0.0 : t);
  }
  return ticks;
}

const std::string& palette(int index) {
  static const std::array<std::string, 10> colours = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd",
                                                      "#8c564b", "#e377c2", "#17becf", "#bcbd22",
                                                      "#7f7f7f", "#393b79"};
  const int n = static_cast<int>(colours.size());
  return colours[((index % n) + n) % n];
}

double text_width(std::string_view text, double font_size) {
  return 0.58 * font_size * static_cast<double>(text.size());
}

}  // namespace garst::plot
