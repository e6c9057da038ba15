// The mission viewer: one self-contained HTML page (docs/plots.md#the-html-viewer) with a Leaflet
// map, a time slider, a Gantt chart and a table of fires. The page draws what garst computed: the
// data it embeds (plan_view_data, mission_view_data) holds the evaluator's schedule, every UAV's
// flight legs and every fire's radius sampled from the physics functions, so that its script
// only interpolates linearly between the embedded values and holds no copy of the model.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "garst/io/projection.hpp"
#include "garst/mission/simulator.hpp"
#include "garst/plot/views.hpp"

namespace garst::plot {

struct ViewerOptions {
  PlotOptions plot;
  // Set for a geographic scenario (GeoJSON): positions go on the map as latitude/longitude.
  // Without it they are the scenario's metres, on a plain metric map.
  const io::LocalProjection* projection = nullptr;
  std::string t0_utc{};     // the wall-clock time of t = 0 ("2020-09-30T05:45Z"), "" if unknown
  std::string tiles_url{};  // a tile basemap ({z}/{x}/{y} URL); "" = none, the page stays offline
};

// The page's data ("garst-viewer/1", described in docs/plots.md#the-html-viewer).
nlohmann::json plan_view_data(const Scenario& scenario, const Evaluation& evaluation,
                              const ViewerOptions& options);
nlohmann::json mission_view_data(const Scenario& scenario, const mission::MissionResult& mission,
                                 const ViewerOptions& options);

// Where Debian's libjs-leaflet puts Leaflet; GARST_LEAFLET_DIR, when set, overrides it.
inline constexpr const char* kLeafletDir = "/usr/share/javascript/leaflet";

struct LeafletAssets {
  std::string js, css;
};
// leaflet.js and leaflet.css from `dir`; InputError naming the missing file and the package.
LeafletAssets read_leaflet(const std::string& dir);
std::string leaflet_dir();  // GARST_LEAFLET_DIR or kLeafletDir

// The page: the template built into garst (src/plot/html/) with Leaflet, `data` and the basemap
// (plot/basemap.hpp: read_basemap's JSON, or null for none) inlined. The basemap is an element of
// its own (garst-basemap), so that `data` keeps its shape (garst-viewer/1).
std::string viewer_html(const nlohmann::json& data, const LeafletAssets& leaflet,
                        const nlohmann::json& basemap = nullptr);

}  // namespace garst::plot
