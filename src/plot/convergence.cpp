// Best and mean J per generation. J carries κ per infeasible task, so early generations can be
// orders of magnitude above the final ones: then the y axis is logarithmic (documented choice).
#include <algorithm>
#include <cmath>

#include "chart.hpp"
#include "garst/plot/views.hpp"
#include "plan.hpp"

namespace garst::plot {

namespace {

using detail::Frame;

constexpr double kWidth = 900, kHeight = 520;
constexpr double kLogRatio = 20;  // max/min J beyond which the y axis turns logarithmic
const char* const kBestColour = "#1f77b4";
const char* const kMeanColour = "#ff7f0e";

// y axis in minutes of J, linear or log10; `value` maps J (min) to the scale's data space.
struct JAxis {
  bool log = false;
  double lo = 0, hi = 1;  // in data space (log10 of minutes when log)
  double value(double j_min) const { return log ? std::log10(j_min) : j_min; }
};

JAxis j_axis(const std::vector<GenerationRecord>& history) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& g : history)
    for (const double j : {g.best_J / 60, g.mean_J / 60})
      lo = std::min(lo, j), hi = std::max(hi, j);
  JAxis a;
  a.log = lo > 0 && hi / lo > kLogRatio;
  if (a.log) {
    a.lo = std::floor(std::log10(lo));
    a.hi = std::ceil(std::log10(hi));
  } else {
    const double pad = std::max((hi - lo) * 0.08, std::max(std::fabs(hi) * 0.02, 1e-6));
    std::tie(a.lo, a.hi) = nice_range(std::min(lo, hi) - pad, hi + pad, 6);
    if (lo >= 0) a.lo = std::max(a.lo, 0.0);
  }
  return a;
}

// Log axis ticks: 1, 2, 5 × 10^k inside [lo, hi] (in log10 units); only decades when many.
std::vector<double> log_ticks(double lo, double hi) {
  std::vector<double> ticks;
  const bool decades_only = hi - lo > 4;
  for (double k = lo; k <= hi + 1e-9; ++k)
    for (const double m : decades_only ? std::vector<double>{1} : std::vector<double>{1, 2, 5}) {
      const double t = k + std::log10(m);
      if (t <= hi + 1e-9) ticks.push_back(t);
    }
  return ticks;
}

// The points of a series, at most about 4·kMaxBuckets of them: a history of 10^6 records would
// make a 27 MB SVG that no viewer renders, while the frame is under 800 px wide. Consecutive
// records are grouped into kMaxBuckets runs and each run keeps its first, lowest, highest and
// last point (in record order), so the drawn line has the same envelope and ends as the full one.
constexpr std::size_t kMaxBuckets = 1000;

std::vector<Point> thinned(const std::vector<Point>& points) {
  if (points.size() <= 4 * kMaxBuckets) return points;
  std::vector<Point> kept;
  const std::size_t n = points.size();
  for (std::size_t b = 0; b < kMaxBuckets; ++b) {
    const std::size_t first = n * b / kMaxBuckets, last = n * (b + 1) / kMaxBuckets - 1;
    std::size_t low = first, high = first;
    for (std::size_t i = first; i <= last; ++i) {
      if (points[i].y < points[low].y) low = i;
      if (points[i].y > points[high].y) high = i;
    }
    std::vector<std::size_t> picks = {first, low, high, last};
    std::sort(picks.begin(), picks.end());
    picks.erase(std::unique(picks.begin(), picks.end()), picks.end());
    for (const std::size_t i : picks) kept.push_back(points[i]);
  }
  return kept;
}

void draw_series(SvgWriter& svg, const LinearScale& x, const LinearScale& y, const JAxis& axis,
                 const std::vector<GenerationRecord>& history, bool best) {
  std::vector<Point> points;
  points.reserve(history.size());
  for (const auto& g : history)
    points.push_back({x(g.generation), y(axis.value((best ? g.best_J : g.mean_J) / 60))});
  points = thinned(points);
  const char* colour = best ? kBestColour : kMeanColour;
  Attributes style = {{"class", best ? "best-J" : "mean-J"},
                      {"fill", "none"},
                      {"stroke", colour},
                      {"stroke-width", "2.2"}};
  if (!best) style.push_back({"stroke-dasharray", "6 3"});
  svg.polyline(points, style);
  if (history.size() <= 120)
    for (const Point& p : points) svg.circle(p, 2.5, {{"fill", colour}});
}

}  // namespace

std::string convergence_svg(const std::vector<GenerationRecord>& history,
                            const std::string& title) {
  using detail::Swatch;
  SvgWriter svg(kWidth, kHeight);
  detail::draw_title(svg, (title.empty() ? std::string("garst") : title) + ": convergence",
                     history.empty() ? "" : std::to_string(history.size()) + " generations");
  const Frame frame{100, 70, kWidth - 100 - 30, kHeight - 70 - 100};
  if (history.empty()) {
    detail::draw_frame_border(svg, frame);
    svg.text({frame.left + frame.width / 2, frame.top + frame.height / 2},
             "no history in this solution",
             {{"class", "no-history"},
              {"text-anchor", "middle"},
              {"font-size", "18"},
              {"fill", "#666666"}});
    return svg.str();
  }
  double g_lo = INFINITY, g_hi = -INFINITY;
  for (const auto& g : history)
    g_lo = std::min(g_lo, double(g.generation)), g_hi = std::max(g_hi, double(g.generation));
  const LinearScale x(g_lo, std::max(g_hi, g_lo + 1), frame.left, frame.right());
  const JAxis axis = j_axis(history);
  const LinearScale y(axis.lo, axis.hi, frame.bottom(), frame.top);

  std::vector<double> x_ticks;
  for (const double t : nice_ticks(x.data_lo(), x.data_hi(), 10))
    if (std::floor(t) == t) x_ticks.push_back(t);  // generations are whole numbers
  detail::draw_x_axis(svg, frame, x, x_ticks, "generation");
  if (axis.log)
    detail::draw_y_axis(svg, frame, y, log_ticks(axis.lo, axis.hi), "J (min, log scale)",
                        [](double t) { return label_number(std::pow(10.0, t), 3); });
  else
    detail::draw_y_axis(svg, frame, y, nice_ticks(axis.lo, axis.hi, 6), "J (min)");
  draw_series(svg, x, y, axis, history, false);
  draw_series(svg, x, y, axis, history, true);
  detail::draw_frame_border(svg, frame);

  const auto& last = history.back();
  const std::vector<detail::LegendEntry> legend = {
      {Swatch::line, kBestColour, "best J (final " + label_number(last.best_J / 60, 5) + " min)"},
      {Swatch::dashed_line, kMeanColour,
       "mean J (final " + label_number(last.mean_J / 60, 5) + " min)"},
      {Swatch::text, kInkColour, "J = total quench + \u03ba \u00b7 infeasible"}};
  detail::draw_legend_rows(svg, frame.left, frame.bottom() + 50, frame.width, legend);
  return svg.str();
}

}  // namespace garst::plot
