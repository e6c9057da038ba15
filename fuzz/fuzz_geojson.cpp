// GeoJSON scenarios: text -> projected ScenarioSpec -> Scenario, then one route with every fire
// evaluated, as `garst solve s.geojson` would.
#include "harness.hpp"

#include <numeric>

#include "garst/io/geojson.hpp"
#include "garst/io/json_fields.hpp"
#include "garst/schedule/evaluator.hpp"

GARST_FUZZ_READER(text) {
  garst::io::GeoContext geo;
  const garst::Scenario scenario(garst::io::parse_geojson_scenario(
      garst::io::parse_json_text(text, "fuzz.geojson"), "fuzz.geojson", &geo));
  garst::Routes routes(scenario.num_uavs());
  routes[0].resize(scenario.num_fires());
  std::iota(routes[0].begin(), routes[0].end(), 0);
  (void)garst::evaluate(scenario, routes);
}
