// What `garst plot` reads from a solution file, then draws: the bytes as a solution of a fixed
// three-fire scenario, through the routes reader and the history reader, and a history that
// reads is drawn by the convergence view (thinning, log and linear axes, odd generations).
#include "harness.hpp"

#include "garst/io/history_io.hpp"
#include "garst/io/json_fields.hpp"
#include "garst/io/scenario_io.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/plot/views.hpp"

namespace {

const garst::Scenario& three_fires() {
  static const garst::Scenario scenario(garst::io::parse_scenario(
      nlohmann::json::parse(R"({"speed": 20, "quench_rate": 20, "spread_rate": 0.1,
        "uavs": [{"x": 0, "y": 0}, {"x": 500, "y": 500}],
        "fires": [{"x": 100, "y": 300, "radius": 10}, {"x": 400, "y": 300, "radius": 8},
                  {"x": 900, "y": 100, "radius": 5}]})"),
      "scenario.json"));
  return scenario;
}

}  // namespace

GARST_FUZZ_READER(text) {
  const nlohmann::json doc = garst::io::parse_json_text(text, "fuzz.json");
  const auto history = garst::io::parse_history(doc, "fuzz.json");
  if (history) (void)garst::plot::convergence_svg(*history, "fuzz");
  (void)garst::io::parse_routes(doc, "fuzz.json", three_fires());
}
