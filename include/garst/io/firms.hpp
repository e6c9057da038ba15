// NASA FIRMS active-fire detections (CSV, MODIS or VIIRS columns) turned into a GeoJSON
// scenario. See docs/geo.md for the rules (filters, clustering, initial radius) and limits.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "garst/io/projection.hpp"

namespace garst::io {

// Limits: the file is read whole, so it must be at most kMaxFileBytes, the limit of every reader
// (io::read_input_file, docs/limits.md); at most kMaxFirmsDetections rows may pass the filters
// (clustering is linear in them, the scenario's fire limit kMaxFires applies after clustering).
inline constexpr std::size_t kMaxFirmsDetections = 200000;

// Acquisition time in UTC as one sortable number, YYYYMMDDhhmm (FIRMS times are UTC).
using FirmsTime = std::int64_t;

struct FirmsDetection {
  std::size_t line = 0;  // 1-based line in the file, for messages and ids
  LonLat at;
  FirmsTime acquired = 0;
  std::optional<double> frp;          // MW; absent when the file has no frp column
  std::string satellite, confidence;  // as written (MODIS: 0–100, VIIRS: l/n/h)
};

struct FirmsTable {
  std::string file;
  std::size_t rows = 0;        // data rows read
  std::size_t frp_column = 0;  // 1-based; 0 when there is none
  std::vector<FirmsDetection> detections;
};

// Header-driven: the columns may come in any order; latitude, longitude, acq_date and acq_time
// are required, frp, satellite and confidence used when present, others ignored. Errors are
// InputError "file:line:column: what (got "value")".
FirmsTable parse_firms_csv(std::string_view text, const std::string& file);
FirmsTable read_firms_csv(const std::string& path);

struct BBox {
  double west = -180, south = -90, east = 180, north = 90;
};

struct RadiusRule {
  bool from_frp = true;     // area = FRP / (σ·T⁴), see kFlameTemperature
  double fixed_radius = 0;  // m, when !from_frp
};

// A FIRMS acq_date "YYYY-MM-DD" (a real calendar day, year ≥ 1900) as YYYYMMDD, or nullopt.
std::optional<std::int64_t> parse_firms_date(std::string_view text);

// Seconds from 1970-01-01T00:00Z (UTC, no leap seconds, as POSIX counts) to a valid FirmsTime.
std::int64_t firms_epoch_seconds(FirmsTime t);
// "YYYY-MM-DDThh:mmZ" (ISO 8601, UTC) of a valid FirmsTime.
std::string firms_time_text(FirmsTime t);

// The FRP rule: a blackbody at a flaming temperature radiates σT⁴ per m², so a detection of
// FRP P MW is read as P / (σT⁴) m² of actively burning ground (the Stefan–Boltzmann reading
// of FRP; 1 MW ≈ 17.6 m² at 1000 K).
inline constexpr double kFlameTemperature = 1000;  // K
double frp_area(double frp_mw);

// A place that raises the priority of the fires near it (docs/geo.md#assets): a town, a
// structure, a power line's pylon. Every fire within radius_m of it (in the scenario's plane)
// gets `weight` added to its priority of 1.
struct Asset {
  LonLat at;
  double weight = 0, radius_m = 0;  // both > 0
  std::string name;                 // for people; "" when the file gives none
};
// Priorities add up to at most this (kMaxPriority, model/scenario.hpp).
inline constexpr double kMaxAssetWeight = 1e5;

// A refill point for import-firms (docs/geo.md#bases-and-water-points): where, its id ("" for
// the default) and its refill time (absent: the import's --refill-s).
struct GeoRefillPoint {
  LonLat at;
  std::string id;
  std::optional<double> refill_s;
};

struct FirmsImport {
  std::optional<BBox> bbox;
  std::optional<FirmsTime> since;
  RadiusRule radius;
  double cluster_distance = 0;  // m; 0 = one fire per detection
  std::vector<LonLat> uavs;     // at least one
  // Each fire appears (appears_s) when its first detection was acquired, counted from
  // `time_origin`, by default the earliest detection kept. false: every fire at 0 (a static plan).
  bool keep_times = true;
  std::optional<FirmsTime> time_origin;  // at or before the earliest detection kept
  // The day's mid-flame wind, given to every fire (docs/model.md#wind-driven-fires): m/s and the
  // bearing it blows from. Absent: the fires carry no wind (circles).
  std::optional<double> wind_speed, wind_from_deg;
  // Fires near these get priorities (docs/geo.md#assets); none: no fire has a priority field.
  std::vector<Asset> assets;
  // Water and batteries (docs/geo.md#bases-and-water-points): refill bases (a UAV at one starts
  // there), water points, the refill time of those that give none, and every UAV's tank and
  // endurance. All absent: the scenario is as before.
  std::vector<LonLat> bases{};
  std::vector<GeoRefillPoint> water_points{};
  double refill_s = 300;
  std::optional<double> tank_s{}, endurance_s{};
};

struct FirmsImportReport {
  std::size_t rows = 0, kept = 0, fires = 0;
  std::size_t prioritised = 0;  // fires near an asset (docs/geo.md#assets)
  // Detections left out under the frp rule for an FRP below 1e-6 MW, and the first one's line.
  std::size_t powerless = 0, first_powerless_line = 0;
  std::optional<FirmsTime> t0;  // the time origin, when times are kept
  double last_appears_s = 0;    // the latest appearance
};

// Filter, cluster and build the scenario FeatureCollection (readable by parse_geojson_scenario).
nlohmann::json firms_to_geojson(const FirmsTable& table, const FirmsImport& options,
                                FirmsImportReport* report = nullptr);

// Detections inside `bbox` (edges included) and acquired at or after `since`.
std::vector<FirmsDetection> filter_detections(const std::vector<FirmsDetection>& all,
                                              const std::optional<BBox>& bbox,
                                              const std::optional<FirmsTime>& since);

// Single-linkage clusters: two detections closer than `distance` m (in the local plane) are in
// one cluster, and clusters are closed under that relation. Returns, for each detection, the
// index of its cluster; clusters are numbered in order of their first detection.
std::vector<std::size_t> cluster_detections(const std::vector<PlanePoint>& points, double distance);

}  // namespace garst::io
