#include "garst/io/firms.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numbers>
#include <numeric>
#include <unordered_map>

#include "garst/io/geojson.hpp"
#include "garst/io/json_fields.hpp"
#include "garst/io/output.hpp"
#include "garst/io/scenario_io.hpp"
#include "garst/util/error.hpp"
#include "garst/util/text.hpp"

namespace garst::io {

using nlohmann::json;

namespace {

std::optional<int> to_int(std::string_view text) {
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

bool leap(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

}  // namespace

std::optional<std::int64_t> parse_firms_date(std::string_view t) {
  if (t.size() != 10 || t[4] != '-' || t[7] != '-') return std::nullopt;
  const auto y = to_int(t.substr(0, 4)), m = to_int(t.substr(5, 2)), d = to_int(t.substr(8, 2));
  if (!y || !m || !d || *y < 1900 || *m < 1 || *m > 12 || *d < 1) return std::nullopt;
  static constexpr int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (*d > kDays[*m - 1] + (*m == 2 && leap(*y) ? 1 : 0)) return std::nullopt;
  return std::int64_t{*y} * 10000 + std::int64_t{*m} * 100 + *d;
}

namespace {

// FIRMS acq_time "hhmm" (leading zeros sometimes dropped: "5" is 00:05) as hhmm, or nullopt.
std::optional<int> parse_hhmm(std::string_view t) {
  if (t.empty() || t.size() > 4 ||
      !std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  const int v = *to_int(t);
  if (v / 100 > 23 || v % 100 > 59) return std::nullopt;
  return v;
}

}  // namespace

std::int64_t firms_epoch_seconds(FirmsTime t) {
  using namespace std::chrono;
  const year_month_day day{year(static_cast<int>(t / 100000000)),
                           month(static_cast<unsigned>(t / 1000000 % 100)),
                           std::chrono::day(static_cast<unsigned>(t / 10000 % 100))};
  const std::int64_t days = sys_days(day).time_since_epoch().count();
  return days * 86400 + (t / 100 % 100) * 3600 + (t % 100) * 60;
}

std::string firms_time_text(FirmsTime t) {
  char text[32];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02dZ", static_cast<int>(t / 100000000),
                static_cast<int>(t / 1000000 % 100), static_cast<int>(t / 10000 % 100),
                static_cast<int>(t / 100 % 100), static_cast<int>(t % 100));
  return text;
}

namespace {

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    std::string_view field = line.substr(
        begin, comma == std::string_view::npos ? std::string_view::npos : comma - begin);
    while (!field.empty() && (field.front() == ' ' || field.front() == '\t'))
      field.remove_prefix(1);
    while (!field.empty() && (field.back() == ' ' || field.back() == '\t')) field.remove_suffix(1);
    // Some exports quote every field; FIRMS fields never contain commas, so quotes are just
    // dropped.
    if (field.size() >= 2 && field.front() == '"' && field.back() == '"')
      field = field.substr(1, field.size() - 2);
    fields.push_back(field);
    if (comma == std::string_view::npos) return fields;
    begin = comma + 1;
  }
}

// Lines of `text` without their end, with 1-based numbers. A line ends with "\n", "\r\n" or a
// lone "\r" (old Mac files, some spreadsheet exports), so a CR-only file is not one long line.
template <class F>
void for_each_line(std::string_view text, F&& f) {
  std::size_t begin = 0, number = 0;
  while (begin < text.size()) {
    std::size_t end = text.find_first_of("\r\n", begin);
    if (end == std::string_view::npos) end = text.size();
    f(++number, text.substr(begin, end - begin));
    begin = end + (text.substr(end, 2) == "\r\n" ? 2 : 1);
  }
}

struct Columns {
  std::size_t latitude = 0, longitude = 0, acq_date = 0, acq_time = 0, frp = 0, satellite = 0,
              confidence = 0;
  std::size_t count = 0;
};

Columns read_header(std::string_view header, const std::string& file) {
  if (header.size() >= 3 && header.substr(0, 3) == "\xEF\xBB\xBF")
    header.remove_prefix(3);  // UTF-8 BOM
  const auto names = split_fields(header);
  Columns c;
  c.count = names.size();
  std::map<std::string, std::size_t*> wanted = {{"latitude", &c.latitude},
                                                {"longitude", &c.longitude},
                                                {"acq_date", &c.acq_date},
                                                {"acq_time", &c.acq_time},
                                                {"frp", &c.frp},
                                                {"satellite", &c.satellite},
                                                {"confidence", &c.confidence}};
  for (std::size_t k = 0; k < names.size(); ++k) {
    const auto it = wanted.find(std::string(names[k]));
    if (it == wanted.end()) continue;
    if (*it->second != 0)
      throw InputError(file + ":1:" + std::to_string(k + 1) + ": column " + in_quotes(names[k]) +
                       " appears twice");
    *it->second = k + 1;
  }
  for (const char* required : {"latitude", "longitude", "acq_date", "acq_time"})
    if (*wanted[required] == 0)
      throw InputError(
          file + ":1: the header has no " + required +
          " column (a FIRMS CSV has latitude,longitude,...,acq_date,acq_time,...; got " +
          in_quotes(header) + ")");
  return c;
}

class Row {
 public:
  Row(const std::string& file, std::size_t line, std::vector<std::string_view> fields)
      : file_(file), line_(line), fields_(std::move(fields)) {}

  std::string_view text(std::size_t column) const {
    return column ? fields_[column - 1] : std::string_view();
  }

  [[noreturn]] void fail(std::size_t column, const std::string& name,
                         const std::string& what) const {
    throw InputError(file_ + ":" + std::to_string(line_) + ":" + std::to_string(column) + ": " +
                     name + " " + what + " (got " + in_quotes(text(column)) + ")");
  }

  // A short text copied into the scenario: printable ASCII only, so the JSON stays valid UTF-8.
  std::string label(std::size_t column, const std::string& name) const {
    const std::string_view t = text(column);
    if (t.size() > 32 ||
        !std::all_of(t.begin(), t.end(), [](char ch) { return ch >= 0x20 && ch < 0x7f; }))
      fail(column, name, "must be at most 32 printable ASCII characters");
    return std::string(t);
  }

  double number_in(std::size_t column, const std::string& name, double low, double high) const {
    const auto v = finite_number(text(column));
    if (!v || *v < low || *v > high)
      fail(column, name, "must be a number in [" + shortest(low) + ", " + shortest(high) + "]");
    return *v;
  }

 private:
  static std::string shortest(double v) {
    char t[32];
    std::snprintf(t, sizeof t, "%g", v);
    return t;
  }
  const std::string& file_;
  std::size_t line_;
  std::vector<std::string_view> fields_;
};

FirmsDetection read_detection(const Row& row, const Columns& c, std::size_t line) {
  FirmsDetection d;
  d.line = line;
  d.at.lat = row.number_in(c.latitude, "latitude", -90, 90);
  d.at.lon = row.number_in(c.longitude, "longitude", -180, 180);
  const auto date = parse_firms_date(row.text(c.acq_date));
  if (!date) row.fail(c.acq_date, "acq_date", "must be a date YYYY-MM-DD");
  const auto hhmm = parse_hhmm(row.text(c.acq_time));
  if (!hhmm) row.fail(c.acq_time, "acq_time", "must be a UTC time hhmm");
  d.acquired = *date * 10000 + *hhmm;
  if (c.frp) d.frp = row.number_in(c.frp, "frp", 0, 1e6);  // MW; the largest ever seen are ~1e4
  d.satellite = row.label(c.satellite, "satellite");
  d.confidence = row.label(c.confidence, "confidence");
  return d;
}

}  // namespace

FirmsTable parse_firms_csv(std::string_view text, const std::string& file) {
  if (text.size() > kMaxFileBytes)
    throw InputError(file + ": is larger than the limit of " + std::to_string(kMaxFileBytes >> 20) +
                     " MiB");
  if (text.find('\0') != std::string_view::npos)
    throw InputError(file + ": is not a text file (it holds NUL bytes)");
  FirmsTable table;
  table.file = file;
  std::optional<Columns> columns;
  for_each_line(text, [&](std::size_t line, std::string_view content) {
    if (!columns) {
      columns = read_header(content, file);
      table.frp_column = columns->frp;
      return;
    }
    if (content.empty()) return;  // blank lines, e.g. at the end
    auto fields = split_fields(content);
    if (fields.size() != columns->count)
      throw InputError(file + ":" + std::to_string(line) + ": has " +
                       std::to_string(fields.size()) + " fields, the header has " +
                       std::to_string(columns->count));
    ++table.rows;
    table.detections.push_back(read_detection(Row(file, line, std::move(fields)), *columns, line));
  });
  if (!columns) throw InputError(file + ": is empty (a FIRMS CSV starts with a header line)");
  return table;
}

FirmsTable read_firms_csv(const std::string& path) {
  return parse_firms_csv(read_input_file(path, kMaxFileBytes), input_label(path));
}

double frp_area(double frp_mw) {
  constexpr double kStefanBoltzmann = 5.670374419e-8;                     // W m⁻² K⁻⁴
  const double flux = kStefanBoltzmann * std::pow(kFlameTemperature, 4);  // W/m²
  return frp_mw * 1e6 / flux;
}

// ---- filtering, clustering, the scenario -----------------------------------------------------

std::vector<FirmsDetection> filter_detections(const std::vector<FirmsDetection>& all,
                                              const std::optional<BBox>& bbox,
                                              const std::optional<FirmsTime>& since) {
  std::vector<FirmsDetection> kept;
  for (const FirmsDetection& d : all) {
    if (bbox && (d.at.lon < bbox->west || d.at.lon > bbox->east || d.at.lat < bbox->south ||
                 d.at.lat > bbox->north))
      continue;
    if (since && d.acquired < *since) continue;
    kept.push_back(d);
  }
  return kept;
}

namespace {

struct DisjointSets {
  std::vector<std::size_t> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  // The smaller root wins, so a cluster's root is its first detection.
  void join(std::size_t a, std::size_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

}  // namespace

std::vector<std::size_t> cluster_detections(const std::vector<PlanePoint>& points,
                                            double distance) {
  DisjointSets sets(points.size());
  if (distance > 0) {
    // A grid of cells `distance` wide: a partner closer than `distance` is in one of the 3×3
    // cells around a point, so the work is linear for spread-out data.
    // Cells are no narrower than 1 mm, so that a tiny distance (5e-324) cannot make cell
    // numbers beyond 2^63: a wider cell still holds every partner, only more candidates, each
    // checked exactly. The clamp keeps the conversion defined for any coordinate.
    const double width = std::max(distance, 1e-3);
    auto cell = [width](double v) {
      return static_cast<std::int64_t>(std::clamp(std::floor(v / width), -1e15, 1e15));
    };
    auto key = [](std::int64_t cx, std::int64_t cy) {  // wraps (unsigned) for huge cells
      return static_cast<std::uint64_t>(cx) * 4000003u + static_cast<std::uint64_t>(cy);
    };
    std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid;
    for (std::size_t k = 0; k < points.size(); ++k)
      grid[key(cell(points[k].x), cell(points[k].y))].push_back(k);
    for (std::size_t k = 0; k < points.size(); ++k) {
      const std::int64_t cx = cell(points[k].x), cy = cell(points[k].y);
      for (std::int64_t dx = -1; dx <= 1; ++dx)
        for (std::int64_t dy = -1; dy <= 1; ++dy) {
          const auto it = grid.find(key(cx + dx, cy + dy));
          if (it == grid.end()) continue;
          for (std::size_t other : it->second)
            if (other > k &&
                std::hypot(points[k].x - points[other].x, points[k].y - points[other].y) < distance)
              sets.join(k, other);
        }
    }
  }
  std::vector<std::size_t> cluster(points.size());
  std::vector<std::size_t> number_of_root(points.size(), SIZE_MAX);
  std::size_t next = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const std::size_t root = sets.find(k);
    if (number_of_root[root] == SIZE_MAX) number_of_root[root] = next++;
    cluster[k] = number_of_root[root];
  }
  return cluster;
}

namespace {

double detection_area(const FirmsTable& table, const FirmsDetection& d, const RadiusRule& rule) {
  if (!rule.from_frp) return std::numbers::pi * rule.fixed_radius * rule.fixed_radius;
  if (!d.frp)
    throw InputError(
        table.file +
        ": has no frp column, needed to size fires from their FRP (give a fixed radius)");
  // 1 W: the smallest power whose blackbody area (1.8e-5 m²) a scenario file still accepts
  // with margin (sizes must be at least 1e-12); real detections are above 0.1 MW.
  if (!(*d.frp >= 1e-6))
    throw InputError(table.file + ":" + std::to_string(d.line) + ":" +
                     std::to_string(table.frp_column) +
                     ": frp must be at least 1e-6 MW to size a fire from its FRP (got " +
                     in_quotes(json(*d.frp).dump()) + "); give a fixed radius");
  return frp_area(*d.frp);
}

struct Cluster {
  std::vector<const FirmsDetection*> members;
  double area = 0, frp = 0, weight = 0, wx = 0, wy = 0;
  bool all_frp = true;
};

// Where each asset is in the import's plane; an asset too far to project is nowhere near.
std::vector<PlanePoint> asset_positions(const LocalProjection& projection,
                                        const std::vector<Asset>& assets) {
  std::vector<PlanePoint> out;
  for (const Asset& a : assets) {
    try {
      out.push_back(projection.forward(a.at));
    } catch (const std::runtime_error&) {
      out.push_back({INFINITY, INFINITY});
    }
  }
  return out;
}

// 1 + the weights of the assets within their radius of the fire's centre, capped at
// kMaxPriority (docs/geo.md#assets); nullopt when no asset is that near (priority 1, not
// written, so that an import without assets is what it was). `at`: asset_positions().
std::optional<double> asset_priority(const Cluster& c, const std::vector<Asset>& assets,
                                     const std::vector<PlanePoint>& at) {
  double priority = 1;
  bool near = false;
  for (std::size_t k = 0; k < assets.size(); ++k) {
    if (std::hypot(at[k].x - c.wx / c.weight, at[k].y - c.wy / c.weight) <= assets[k].radius_m) {
      priority += assets[k].weight;
      near = true;
    }
  }
  if (!near) return std::nullopt;
  return std::min(priority, kMaxPriority);
}

// A fire appears when its first detection was acquired (a merged fire: its earliest member),
// counted in seconds from t0; nullopt = a static scenario (no appears_s written).
json fire_feature(const Cluster& c, const LocalProjection& projection, std::size_t number,
                  std::optional<FirmsTime> t0, const FirmsImport& options) {
  const LonLat at = projection.inverse({c.wx / c.weight, c.wy / c.weight});
  FirmsTime first = c.members.front()->acquired, last = first;
  for (const auto* m : c.members)
    first = std::min(first, m->acquired), last = std::max(last, m->acquired);
  const FirmsDetection& head = *c.members.front();
  json p = {{"role", "fire"},
            {"id", c.members.size() == 1 ? "firms-line-" + std::to_string(head.line)
                                         : "cluster-" + std::to_string(number)},
            {"radius", std::sqrt(c.area / std::numbers::pi)},
            {"detections", c.members.size()},
            {"first_line", head.line},
            {"first_seen", firms_time_text(first)},
            {"last_seen", firms_time_text(last)}};
  if (c.all_frp) p["frp_mw"] = c.frp;
  if (options.wind_speed) p["wind_speed"] = *options.wind_speed;
  if (options.wind_from_deg) p["wind_from_deg"] = *options.wind_from_deg;
  if (t0)
    p["appears_s"] = static_cast<double>(firms_epoch_seconds(first) - firms_epoch_seconds(*t0));
  if (c.members.size() == 1 && !head.confidence.empty()) p["confidence"] = head.confidence;
  if (c.members.size() == 1 && !head.satellite.empty()) p["satellite"] = head.satellite;
  auto round9 = [](double v) { return std::round(v * 1e9) / 1e9; };
  return {{"type", "Feature"},
          {"geometry", {{"type", "Point"}, {"coordinates", {round9(at.lon), round9(at.lat)}}}},
          {"properties", p}};
}

json uav_feature(LonLat at, std::size_t k) {
  return {{"type", "Feature"},
          {"geometry", {{"type", "Point"}, {"coordinates", {at.lon, at.lat}}}},
          {"properties", {{"role", "uav"}, {"id", "base-" + std::to_string(k + 1)}}}};
}

// A UAV's tank and battery, and the base it starts at (the first --base at its position).
void add_supplies(json& properties, LonLat at, const FirmsImport& options) {
  if (options.tank_s) properties["tank_s"] = *options.tank_s;
  if (options.endurance_s) properties["endurance_s"] = *options.endurance_s;
  for (std::size_t k = 0; k < options.bases.size(); ++k)
    if (options.bases[k].lon == at.lon && options.bases[k].lat == at.lat) {
      properties["base"] = "station-" + std::to_string(k + 1);
      return;
    }
}

json point_feature(LonLat at, json properties) {
  return {{"type", "Feature"},
          {"geometry", {{"type", "Point"}, {"coordinates", {at.lon, at.lat}}}},
          {"properties", std::move(properties)}};
}

void add_refill_features(json& features, const FirmsImport& options) {
  for (std::size_t k = 0; k < options.bases.size(); ++k)
    features.push_back(point_feature(options.bases[k], {{"role", "base"},
                                                        {"id", "station-" + std::to_string(k + 1)},
                                                        {"refill_s", options.refill_s}}));
  for (std::size_t k = 0; k < options.water_points.size(); ++k) {
    const GeoRefillPoint& w = options.water_points[k];
    features.push_back(
        point_feature(w.at, {{"role", "water_point"},
                             {"id", w.id.empty() ? "water-" + std::to_string(k + 1) : w.id},
                             {"refill_s", w.refill_s.value_or(options.refill_s)}}));
  }
}

// How far `p` is from the centre of `projection`, m (infinite where it cannot project).
double distance_from_centre(const LocalProjection& projection, LonLat p) {
  try {
    const PlanePoint xy = projection.forward(p);
    return std::hypot(xy.x, xy.y);
  } catch (const std::runtime_error&) {
    return INFINITY;
  }
}

// The detections and bases spread past the plane garst plans in: a base far from detections
// that fit is named, with its numbers (a --uav with latitude and longitude swapped is the usual
// cause); otherwise the detections themselves are too spread out.
[[noreturn]] void refuse_spread(const std::vector<FirmsDetection>& kept,
                                const std::vector<LonLat>& uavs, double farthest) {
  char text[240];
  std::vector<LonLat> fires;
  for (const auto& d : kept) fires.push_back(d.at);
  const LocalProjection alone(centre_of(fires));
  double fires_reach = 0;
  for (const LonLat& p : fires) fires_reach = std::max(fires_reach, distance_from_centre(alone, p));
  if (fires_reach <= LocalProjection::kMaxRadius) {
    std::vector<double> away;
    for (const LonLat& u : uavs) away.push_back(distance_from_centre(alone, u));
    const std::size_t worst =
        static_cast<std::size_t>(std::max_element(away.begin(), away.end()) - away.begin());
    std::snprintf(text, sizeof text,
                  "import-firms: UAV base %zu (--uav %.6g,%.6g) is %.0f km from the detections "
                  "kept; garst plans within %.0f km: check its longitude and latitude (LON,LAT, "
                  "in that order)",
                  worst + 1, uavs[worst].lon, uavs[worst].lat, away[worst] / 1000,
                  LocalProjection::kMaxRadius / 1000);
    throw InputError(text);
  }
  std::snprintf(text, sizeof text,
                "import-firms: the detections kept and the UAV bases reach %.0f km from their "
                "centre; garst plans within %.0f km of it: narrow the bounding box",
                farthest / 1000, LocalProjection::kMaxRadius / 1000);
  throw InputError(text);
}

LocalProjection projection_for(const std::vector<FirmsDetection>& kept,
                               const std::vector<LonLat>& uavs, std::vector<PlanePoint>& fire_xy) {
  std::vector<LonLat> all = uavs;
  for (const auto& d : kept) all.push_back(d.at);
  LocalProjection projection(centre_of(all));
  double farthest = 0;
  for (const LonLat& p : all) farthest = std::max(farthest, distance_from_centre(projection, p));
  if (!(farthest <= LocalProjection::kMaxRadius)) refuse_spread(kept, uavs, farthest);
  for (const auto& d : kept) fire_xy.push_back(projection.forward(d.at));
  return projection;
}

}  // namespace

namespace {

// Under the frp rule a detection with no measurable power (FRP below 1e-6 MW: 0 in some
// exports) has no burning ground to size a fire from: it is left out and counted, rather than
// ending the whole import; only when it is all there is does the import stop on it.
void leave_out_powerless(const FirmsTable& table, const FirmsImport& options,
                         std::vector<FirmsDetection>& kept, FirmsImportReport& report) {
  if (!options.radius.from_frp || kept.empty() || !kept.front().frp) return;
  std::vector<FirmsDetection> sized;
  for (FirmsDetection& d : kept) {
    if (d.frp && *d.frp >= 1e-6) {
      sized.push_back(std::move(d));
    } else {
      if (report.powerless == 0) report.first_powerless_line = d.line;
      ++report.powerless;
    }
  }
  if (sized.empty()) {
    detection_area(table, kept.front(), options.radius);  // throws, naming the line
    return;
  }
  kept = std::move(sized);
}

std::vector<FirmsDetection> kept_detections(const FirmsTable& table, const FirmsImport& options,
                                            FirmsImportReport& report) {
  std::vector<FirmsDetection> kept =
      filter_detections(table.detections, options.bbox, options.since);
  leave_out_powerless(table, options, kept, report);
  if (kept.empty())
    throw InputError(table.file + ": no detection passes the filters (" +
                     std::to_string(table.rows) +
                     " rows; check the bounding box and the start time)");
  if (kept.size() > kMaxFirmsDetections)
    throw InputError(table.file + ": " + std::to_string(kept.size()) +
                     " detections pass the filters, more than " +
                     std::to_string(kMaxFirmsDetections) +
                     ": narrow the bounding box or the time span");
  return kept;
}

std::vector<Cluster> build_clusters(const FirmsTable& table, const FirmsImport& options,
                                    const std::vector<FirmsDetection>& kept,
                                    const std::vector<PlanePoint>& xy) {
  const std::vector<std::size_t> cluster_of = cluster_detections(xy, options.cluster_distance);
  std::vector<Cluster> clusters(*std::max_element(cluster_of.begin(), cluster_of.end()) + 1);
  if (clusters.size() > kMaxFires)
    throw InputError(table.file + ": " + std::to_string(clusters.size()) +
                     " fires, more than the limit " + std::to_string(kMaxFires) +
                     ": narrow the bounding box or the time span, or raise the cluster distance");
  for (std::size_t k = 0; k < kept.size(); ++k) {
    Cluster& c = clusters[cluster_of[k]];
    c.members.push_back(&kept[k]);
    c.area += detection_area(table, kept[k], options.radius);
    c.all_frp = c.all_frp && kept[k].frp && *kept[k].frp > 0;
    c.frp += kept[k].frp.value_or(0);
  }
  // The fire sits at the FRP-weighted centroid of its detections (in the plane) when every one
  // has an FRP > 0, at their plain mean otherwise.
  for (std::size_t k = 0; k < kept.size(); ++k) {
    Cluster& c = clusters[cluster_of[k]];
    const double w = c.all_frp ? *kept[k].frp : 1.0;
    c.weight += w;
    c.wx += w * xy[k].x;
    c.wy += w * xy[k].y;
  }
  return clusters;
}

// t = 0 of appears_s: --t0, else the earliest detection kept (so the mission opens with its first
// report, whatever the filters cut); nullopt when times are not kept.
std::optional<FirmsTime> time_origin(const FirmsImport& options,
                                     const std::vector<FirmsDetection>& kept) {
  if (!options.keep_times) return std::nullopt;
  auto by_time = [](const FirmsDetection& a, const FirmsDetection& b) {
    return a.acquired < b.acquired;
  };
  const auto [earliest, latest] = std::minmax_element(kept.begin(), kept.end(), by_time);
  const FirmsTime t0 = options.time_origin.value_or(earliest->acquired);
  if (t0 > earliest->acquired)
    throw InputError("import-firms: --t0 " + firms_time_text(t0) +
                     " is after the earliest detection kept (" +
                     firms_time_text(earliest->acquired) + ", line " +
                     std::to_string(earliest->line) + "): no fire may appear before t = 0");
  constexpr std::int64_t kMaxAppearance = 1000000000;  // s, the scenario readers' time limit
  if (firms_epoch_seconds(latest->acquired) - firms_epoch_seconds(t0) > kMaxAppearance)
    throw InputError("import-firms: --t0 " + firms_time_text(t0) +
                     " is more than 1e9 s before the latest detection kept (" +
                     firms_time_text(latest->acquired) + ")");
  return t0;
}

// The mission: the default rates written out, and how the scenario was made.
json mission_properties(const FirmsTable& table, const FirmsImport& options, std::size_t detections,
                        std::optional<FirmsTime> t0) {
  const std::filesystem::path source(table.file);
  json mission = {{"name", one_line(source.stem().string())},
                  {"speed", kDefaultSpeed},
                  {"quench_rate", kDefaultQuenchRate},
                  {"spread_rate", kDefaultSpreadRate},
                  {"source", one_line(source.filename().string())},
                  {"radius_rule", options.radius.from_frp
                                      ? std::string("frp")
                                      : "fixed:" + json(options.radius.fixed_radius).dump()},
                  {"cluster_distance_m", options.cluster_distance},
                  {"detections", detections}};
  // Wall-clock time of t = 0, for people: ScenarioSpec has no field for it, so the readers
  // ignore it like the other provenance properties.
  if (t0) mission["t0_utc"] = firms_time_text(*t0);
  return mission;
}

}  // namespace

json firms_to_geojson(const FirmsTable& table, const FirmsImport& options,
                      FirmsImportReport* report) {
  if (options.uavs.empty()) throw InputError("import-firms needs at least one UAV base");
  if (options.uavs.size() > kMaxUavs)
    throw InputError("import-firms: at most " + std::to_string(kMaxUavs) + " UAV bases");
  FirmsImportReport counts;
  const std::vector<FirmsDetection> kept = kept_detections(table, options, counts);
  std::vector<PlanePoint> xy;
  const LocalProjection projection = projection_for(kept, options.uavs, xy);
  const std::vector<Cluster> clusters = build_clusters(table, options, kept, xy);
  const std::optional<FirmsTime> t0 = time_origin(options, kept);

  json features = json::array();
  double last_appears = 0;
  const std::vector<PlanePoint> asset_xy = asset_positions(projection, options.assets);
  std::size_t prioritised = 0;
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    features.push_back(fire_feature(clusters[k], projection, k + 1, t0, options));
    json& properties = features.back()["properties"];
    last_appears = std::max(last_appears, properties.value("appears_s", 0.0));
    if (const auto priority = asset_priority(clusters[k], options.assets, asset_xy)) {
      properties["priority"] = *priority;
      ++prioritised;
    }
  }
  for (std::size_t k = 0; k < options.uavs.size(); ++k) {
    features.push_back(uav_feature(options.uavs[k], k));
    add_supplies(features.back()["properties"], options.uavs[k], options);
  }
  add_refill_features(features, options);
  if (report) {
    counts.rows = table.rows;
    counts.kept = kept.size();
    counts.fires = clusters.size();
    counts.prioritised = prioritised;
    counts.t0 = t0;
    counts.last_appears_s = last_appears;
    *report = counts;
  }
  features.push_back(mission_feature(mission_properties(table, options, kept.size(), t0)));
  return feature_collection(std::move(features));
}

}  // namespace garst::io
