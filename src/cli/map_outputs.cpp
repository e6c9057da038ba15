#include "map_outputs.hpp"

#include <filesystem>
#include <iostream>
#include <system_error>

#include "garst/io/kml.hpp"
#include "garst/util/error.hpp"
#include "options.hpp"

namespace garst::cli {

namespace {

namespace fs = std::filesystem;

// The files --qgc-plan writes for the UAVs of `s`: DIR/<stem>.plan and DIR/<stem>.waypoints.
std::vector<std::string> qgc_paths(const std::string& dir, const Scenario& s) {
  std::vector<std::string> ids;
  for (const UavSpec& u : s.spec().uavs) ids.push_back(u.id);
  std::vector<std::string> out;
  for (const std::string& stem : io::qgc_file_stems(ids))
    for (const char* extension : {".plan", ".waypoints"})
      out.push_back((fs::path(dir) / (stem + extension)).string());
  return out;
}

bool is_folder(const std::string& path) {
  std::error_code error;
  return fs::is_directory(path, error);
}

}  // namespace

void add_map_options(CLI::App& cmd, MapArgs& args, const std::string& what) {
  cmd.add_option("--geojson", args.geojson,
                 "Also write " + what + " as GeoJSON (needs a .geojson scenario)");
  cmd.add_option("--kml", args.kml,
                 "Also write " + what + " as KML for Google Earth (needs a .geojson scenario)");
  cmd.add_option("--qgc-plan", args.qgc_dir,
                 "Also write " + what +
                     " as one QGroundControl .plan and one QGC WPL .waypoints file per UAV in "
                     "this folder (needs a .geojson scenario; docs/qgc.md)");
  cmd.add_option("--qgc-altitude", args.qgc_altitude,
                 "Height of every --qgc-plan item, m above the UAV's home")
      ->capture_default_str()
      ->check(finite_range(io::kMinQgcAltitude, io::kMaxQgcAltitude));
}

std::vector<std::string> map_output_paths(const MapArgs& args) {
  std::vector<std::string> out{args.geojson, args.kml};
  if (args.qgc_dir.empty()) return out;
  if (io::is_stdio(args.qgc_dir))
    throw InputError("--qgc-plan needs a folder (got \"-\": the files cannot go to stdout)");
  std::error_code error;
  if (fs::exists(fs::symlink_status(args.qgc_dir, error)) && !is_folder(args.qgc_dir))
    throw InputError("--qgc-plan " + args.qgc_dir + " exists and is not a folder");
  if (!is_folder(args.qgc_dir)) out.push_back(args.qgc_dir);  // made in a folder that must exist
  return out;
}

void check_map_outputs(const MapArgs& args, const io::GeoContext& geo, const Scenario& s) {
  if (!args.geojson.empty()) io::require_projection(geo, "--geojson");
  if (!args.kml.empty()) io::require_projection(geo, "--kml");
  if (args.qgc_dir.empty()) return;
  io::require_projection(geo, "--qgc-plan");
  if (is_folder(args.qgc_dir)) io::check_output_paths(qgc_paths(args.qgc_dir, s));
}

void add_map_files(std::vector<io::OutputFile>& files, const MapArgs& args, const MapContent& c) {
  if (!args.geojson.empty() || !args.kml.empty()) {
    const nlohmann::json plan = io::plan_to_geojson(c.scenario, c.geo, c.evaluation, c.info);
    if (!args.geojson.empty()) files.push_back({args.geojson, plan.dump(1) + "\n"});
    const io::KmlSchedule schedule{c.timeline_scenario, c.geo, c.timelines};
    if (!args.kml.empty()) files.push_back({args.kml, io::plan_geojson_to_kml(plan, &schedule)});
  }
  if (args.qgc_dir.empty()) return;
  for (const io::QgcMission& m :
       io::qgc_missions(c.timeline_scenario, *c.geo.projection, c.timelines, {args.qgc_altitude})) {
    const fs::path dir(args.qgc_dir);
    files.push_back({(dir / (m.stem + ".plan")).string(), m.plan});
    files.push_back({(dir / (m.stem + ".waypoints")).string(), m.wpl});
  }
}

void write_outputs_with_map(const std::vector<io::OutputFile>& files, const MapArgs& args) {
  const bool make_folder = !args.qgc_dir.empty() && !is_folder(args.qgc_dir);
  if (make_folder) {
    std::error_code error;
    if (!fs::create_directory(args.qgc_dir, error) && error)
      throw InputError("cannot make the --qgc-plan folder " + args.qgc_dir + ": " +
                       error.message());
  }
  try {
    io::write_outputs(files);  // all or none
  } catch (...) {
    std::error_code ignored;
    if (make_folder) fs::remove(args.qgc_dir, ignored);  // only if still empty
    throw;
  }
}

void report_map_outputs(const MapArgs& args) {
  for (const std::string& file : {args.geojson, args.kml})
    if (!file.empty())
      std::cerr << "plan written to " << (io::is_stdio(file) ? "stdout" : file) << "\n";
  if (!args.qgc_dir.empty())
    std::cerr << "QGroundControl missions written to " << args.qgc_dir << "\n";
}

}  // namespace garst::cli
