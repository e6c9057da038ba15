// The map and flight-stack outputs solve, simulate and replan share: --geojson, --kml and
// --qgc-plan DIR (docs/geo.md, docs/qgc.md).
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "garst/io/geojson.hpp"
#include "garst/io/output.hpp"
#include "garst/io/qgc.hpp"
#include "garst/io/timeline.hpp"

namespace garst::cli {

struct MapArgs {
  std::string geojson, kml, qgc_dir;
  double qgc_altitude = io::kDefaultQgcAltitude;
  bool any() const { return !geojson.empty() || !kml.empty() || !qgc_dir.empty(); }
};

// The options, `what` saying what the files hold ("the plan", "the executed mission").
void add_map_options(CLI::App& cmd, MapArgs& args, const std::string& what);

// The paths check_output_paths checks before anything is read: the GeoJSON and KML files, and
// the --qgc-plan folder when it does not exist yet (it is made in a folder that must). InputError
// for a --qgc-plan path that exists and is not a folder.
std::vector<std::string> map_output_paths(const MapArgs& args);

// Once the scenario is read, still before any work: InputError (exit 2) when a map output is
// asked for and the scenario has no projection, and the check of the files --qgc-plan writes in
// an existing folder (one .plan and one .waypoints per UAV of `s`).
void check_map_outputs(const MapArgs& args, const io::GeoContext& geo, const Scenario& s);

// What the files show: `evaluation` of `scenario` (the GeoJSON and KML routes and fires) and
// `timelines` of `timeline_scenario` (the KML's timed flights and quenches, the QGC missions):
// the same scenario but for replan, whose plan is of its problem and whose timelines are in the
// mission's indices.
struct MapContent {
  const Scenario& scenario;
  const io::GeoContext& geo;
  const Evaluation& evaluation;
  const Scenario& timeline_scenario;
  const std::vector<io::UavTimeline>& timelines;
  io::PlanInfo info;
};
void add_map_files(std::vector<io::OutputFile>& files, const MapArgs& args,
                   const MapContent& content);

// io::write_outputs(files), all or none, making the --qgc-plan folder first when it does not
// exist (and removing it again if the writing fails).
void write_outputs_with_map(const std::vector<io::OutputFile>& files, const MapArgs& args);

// "plan written to ..." lines on stderr for the map outputs.
void report_map_outputs(const MapArgs& args);

}  // namespace garst::cli
