// garst import-firms: NASA FIRMS active-fire CSV -> GeoJSON scenario (docs/geo.md).
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "garst/io/firms.hpp"
#include "garst/io/firms_options.hpp"
#include "garst/io/geojson.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/model/scenario.hpp"
#include "garst/util/error.hpp"
#include "options.hpp"

namespace garst::cli {

namespace {

// ", appearing over 0–144000 s from t0 2020-09-30T05:45Z", or "" for a static scenario.
std::string appearances(const io::FirmsImportReport& report) {
  if (!report.t0) return "";
  return ", appearing over 0-" + std::to_string(std::llround(report.last_appears_s)) +
         " s from t0 " + io::firms_time_text(*report.t0);
}

}  // namespace

void add_import_firms(CLI::App& app) {
  struct Args {
    std::string csv, output, bbox, since, t0, radius = "frp", assets, water_points;
    std::vector<std::string> uavs, bases;
    double refill_s = 300;
    std::optional<double> tank_s, endurance_s;
    double cluster_distance = 0;
    std::optional<double> wind_speed, wind_from;
    bool static_fires = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "import-firms", "Turn NASA FIRMS active-fire detections (CSV) into a GeoJSON scenario");
  cmd->add_option("FILE", args->csv, "FIRMS CSV (MODIS or VIIRS columns)")->required();
  cmd->add_option("--bbox", args->bbox, "Keep detections in W,S,E,N (degrees, edges included)");
  cmd->add_option("--since", args->since,
                  "Keep detections acquired at or after YYYY-MM-DD[Thh:mm] (UTC)");
  cmd->add_option("--uav", args->uavs, "A UAV base LON,LAT (repeat once per UAV; at least one)");
  cmd->add_option("--radius-from", args->radius,
                  "Initial fire radius: frp (from fire radiative power) or fixed:R (m)")
      ->capture_default_str();
  cmd->add_option("--cluster-distance", args->cluster_distance,
                  "Merge detections closer than this (m) into one fire; 0 = one fire per detection")
      ->capture_default_str()
      ->check(finite_range(options::kClusterDistance));
  cmd->add_option("--wind-speed", args->wind_speed,
                  "The day's mid-flame wind, m/s, given to every fire (docs/model.md)")
      ->check(finite_range(options::kWindSpeed));
  cmd->add_option("--wind-from", args->wind_from,
                  "Where that wind blows from, degrees clockwise from north (default 0)")
      ->check(finite_range(options::kWindFrom));
  cmd->add_flag("--static", args->static_fires,
                "Every fire at t = 0 (no appears_s): drop the acquisition times");
  cmd->add_option("--t0", args->t0,
                  "t = 0 of appears_s, YYYY-MM-DD[Thh:mm] (UTC; default: the earliest detection "
                  "kept)")
      ->excludes("--static");
  cmd->add_option("--assets", args->assets,
                  "GeoJSON points with a weight and a radius (m): each fire within an asset's "
                  "radius gets its weight added to its priority of 1 (docs/geo.md#assets)");
  cmd->add_option("--base", args->bases,
                  "A refill base LON,LAT, where UAVs refill and swap batteries (repeat; a --uav "
                  "at one starts there; docs/geo.md#bases-and-water-points)");
  cmd->add_option("--water-points", args->water_points,
                  "GeoJSON points where UAVs refill their tanks (optional id and refill_s)");
  cmd->add_option("--refill-s", args->refill_s,
                  "How long a refill takes at a base, or a water point that gives none, s")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e9));
  cmd->add_option("--tank-s", args->tank_s, "Every UAV's tank: seconds of spraying")
      ->check(CLI::Range(1e-12, 1e12));
  cmd->add_option("--endurance-s", args->endurance_s,
                  "Every UAV's battery: seconds away from a base")
      ->check(CLI::Range(1e-12, 1e12));
  cmd->add_option("-o,--output", args->output, "Scenario file (.geojson; default and - : stdout)");
  cmd->callback([args] {
    io::check_output_paths({args->output}, {args->csv, args->assets, args->water_points});
    io::FirmsImport options;
    if (!args->bbox.empty()) options.bbox = io::parse_bbox(args->bbox, "--bbox");
    if (!args->since.empty()) options.since = io::parse_firms_time(args->since, "--since");
    options.radius = io::parse_radius_rule(args->radius, "--radius-from");
    options.cluster_distance = args->cluster_distance;
    options.keep_times = !args->static_fires;
    options.wind_speed = args->wind_speed;
    options.wind_from_deg = args->wind_from;
    if (!args->t0.empty()) options.time_origin = io::parse_firms_time(args->t0, "--t0");
    for (const auto& u : args->uavs) options.uavs.push_back(io::parse_lonlat(u, "--uav"));
    if (!args->assets.empty()) options.assets = io::read_assets_file(args->assets);
    for (const auto& b : args->bases) options.bases.push_back(io::parse_lonlat(b, "--base"));
    if (!args->water_points.empty())
      options.water_points = io::read_water_points_file(args->water_points);
    options.refill_s = args->refill_s;
    options.tank_s = args->tank_s;
    options.endurance_s = args->endurance_s;
    if (options.uavs.empty())
      throw InputError(
          "import-firms needs at least one UAV base: give --uav LON,LAT (once per UAV)");

    io::FirmsImportReport report;
    const nlohmann::json doc =
        io::firms_to_geojson(io::read_firms_csv(args->csv), options, &report);
    if (report.powerless > 0)
      std::cerr << "warning: " << args->csv << ": " << report.powerless
                << " detection(s) with an frp below 1e-6 MW left out (the first on line "
                << report.first_powerless_line
                << "): no power to size a fire from; --radius-from fixed:R keeps them\n";
    io::parse_geojson_scenario(doc, args->output.empty() ? "<output>"
                                                         : args->output);  // it must read back
    const std::string output = args->output.empty() ? "-" : args->output;
    io::write_file_atomic(output, doc.dump(1) + "\n");
    std::cerr << args->csv << ": " << report.rows << " detections, " << report.kept
              << " kept by the filters, " << report.fires << " fires, " << options.uavs.size()
              << " UAV bases" << appearances(report)
              << (options.assets.empty() ? ""
                                         : ", " + std::to_string(report.prioritised) +
                                               " fires near an asset given a priority")
              << (io::is_stdio(output) ? "" : "; written to " + output) << "\n";
  });
}

}  // namespace garst::cli
