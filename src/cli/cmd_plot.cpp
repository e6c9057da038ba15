#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "garst/io/geojson.hpp"
#include "garst/io/history_io.hpp"
#include "garst/io/json_fields.hpp"
#include "garst/io/mission_io.hpp"
#include "garst/io/scenario_io.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/plot/basemap.hpp"
#include "garst/plot/html.hpp"
#include "garst/plot/views.hpp"
#include "garst/util/error.hpp"
#include "options.hpp"

namespace garst::cli {

namespace {

enum class View { map, gantt, convergence, areas, html };

// A mission file (garst simulate) records what was executed; a solution file only the routes.
bool is_mission(const nlohmann::json& doc) {
  return doc.is_object() && (doc.contains("tasks") || doc.contains("flights"));
}

std::string draw_mission(View view, const Scenario& scenario, const nlohmann::json& doc,
                         const std::string& path) {
  const mission::MissionResult m = io::parse_mission(doc, path, scenario);
  switch (view) {
    case View::map: return plot::mission_map_svg(scenario, m);
    case View::gantt: return plot::mission_gantt_svg(scenario, m);
    case View::areas: return plot::mission_areas_svg(scenario, m);
    default:
      throw InputError(path + ": is a mission file (it has \"tasks\" or \"flights\"); " +
                       "draw it with --view map, gantt or areas");
  }
}

std::string draw(View view, const std::string& scenario_path, const std::string& solution_path,
                 const EvaluationOptions& evaluation) {
  const Scenario scenario(io::read_any_scenario(scenario_path));
  const nlohmann::json doc = io::read_json_file(solution_path);
  if (is_mission(doc)) return draw_mission(view, scenario, doc, solution_path);
  // The routes are always read and checked, so that a solution for another scenario is refused
  // in every view.
  const Routes routes = io::parse_routes(doc, solution_path, scenario);
  if (view == View::convergence) {
    const auto history = io::parse_history(doc, solution_path);
    const std::string& name = scenario.spec().name;
    return plot::convergence_svg(history.value_or(std::vector<GenerationRecord>{}), name);
  }
  const Evaluation e = evaluate(scenario, routes, evaluation);
  const plot::PlotOptions options{evaluation.policy, evaluation.kappa};
  switch (view) {
    case View::gantt: return plot::gantt_svg(scenario, e, options);
    case View::areas: return plot::areas_svg(scenario, e, options);
    default: return plot::route_map_svg(scenario, e, options);
  }
}

// The HTML viewer (docs/plots.md#the-html-viewer). Leaflet is read first, so that a machine without
// it learns so before any work.
std::string draw_viewer(const std::string& scenario_path, const std::string& solution_path,
                        const EvaluationOptions& evaluation, const std::string& tiles) {
  const plot::LeafletAssets leaflet = plot::read_leaflet(plot::leaflet_dir());
  io::GeoContext geo;
  const Scenario scenario(io::read_any_scenario(scenario_path, &geo));
  const plot::ViewerOptions options{{evaluation.policy, evaluation.kappa},
                                    geo.projection ? &*geo.projection : nullptr,
                                    geo.t0_utc,
                                    tiles};
  if (!tiles.empty() && !options.projection)
    throw InputError("plot: --tiles needs a geographic scenario (GeoJSON); " +
                     one_line(scenario_path) + " is in plain metres");
  const nlohmann::json doc = io::read_json_file(solution_path);
  nlohmann::json data;
  if (is_mission(doc)) {
    const mission::MissionResult m = io::parse_mission(doc, solution_path, scenario);
    data = plot::mission_view_data(scenario, m, options);
  } else {
    const Routes routes = io::parse_routes(doc, solution_path, scenario);
    data = plot::plan_view_data(scenario, evaluate(scenario, routes, evaluation), options);
  }
  // A geographic scenario's page gets the offline basemap around it; without the data folder it
  // is written without one and says so, here in one line and on the page.
  nlohmann::json basemap = nullptr;
  if (options.projection) {
    basemap = plot::read_basemap(plot::basemap_dir(), plot::viewer_box(data));
    if (basemap["status"] != "ok")
      std::cerr << "warning: " << basemap["note"].get<std::string>() << "\n";
  }
  return plot::viewer_html(data, leaflet, basemap);
}

// A tile URL as Leaflet takes it: http(s) with {z}, {x} and {y}.
void check_tiles(const std::string& url) {
  const bool web = url.rfind("https://", 0) == 0 || url.rfind("http://", 0) == 0;
  for (const char* part : {"{z}", "{x}", "{y}"})
    if (!web || url.find(part) == std::string::npos)
      throw InputError("plot: --tiles must be an http(s) URL with {z}, {x} and {y} (got \"" +
                       one_line(url) + "\")");
}

}  // namespace

void add_plot(CLI::App& app) {
  struct Args {
    std::string scenario, solution, output, tiles;
    View view = View::map;
    EvaluationOptions evaluation;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "plot",
      "Draw a solution as SVG: route map, schedule, convergence or fire areas; or a "
      "simulated mission: map or schedule");
  cmd->add_option("SCENARIO", args->scenario, "Scenario JSON or .geojson")->required();
  cmd->add_option(
         "SOLUTION", args->solution,
         "Solution JSON (its routes are re-evaluated), or a mission JSON from `garst simulate` "
         "(it has \"tasks\" or \"flights\"; --view map, gantt or areas)")
      ->required();
  cmd->add_option("-o,--output", args->output, "SVG (or, with --view html, HTML) file to write")
      ->required();
  static constexpr Choices<View, 5> views{{{"map", View::map},
                                           {"gantt", View::gantt},
                                           {"convergence", View::convergence},
                                           {"areas", View::areas},
                                           {"html", View::html}}};
  cmd->add_option("--view", args->view,
                  "map (default), gantt, convergence, areas (SVG) or html (an interactive "
                  "viewer: one offline HTML file with map, time slider, schedule and table)")
      ->transform(one_of(views));
  cmd->add_option("--tiles", args->tiles,
                  "html: a tile basemap URL with {z}/{x}/{y} (fetched when the page is viewed); "
                  "none by default, so the page works offline");
  add_evaluation_options(*cmd, args->evaluation);
  cmd->callback([args] {
    io::check_output_paths({args->output}, {args->scenario, args->solution});
    if (!args->tiles.empty() && args->view != View::html)
      throw InputError("plot: --tiles is only for --view html");
    if (!args->tiles.empty()) check_tiles(args->tiles);
    const std::string picture =
        args->view == View::html
            ? draw_viewer(args->scenario, args->solution, args->evaluation, args->tiles)
            : draw(args->view, args->scenario, args->solution, args->evaluation);
    io::write_file_atomic(args->output, picture);
    std::cerr << "picture written to " << args->output << "\n";
  });
}

}  // namespace garst::cli
