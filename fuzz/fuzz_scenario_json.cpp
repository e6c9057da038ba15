// Scenario files: JSON text -> ScenarioSpec -> Scenario, then the schedule of a route that
// gives every fire to the first UAV is evaluated, as `garst solve` would: whatever the reader
// accepts (e.g. a speed of 1e-300, a coordinate of 1e8 m) must be computable without undefined
// behaviour.
#include "harness.hpp"

#include <numeric>

#include "garst/io/json_fields.hpp"
#include "garst/io/scenario_io.hpp"
#include "garst/schedule/evaluator.hpp"

GARST_FUZZ_READER(text) {
  const garst::Scenario scenario(
      garst::io::parse_scenario(garst::io::parse_json_text(text, "fuzz.json"), "fuzz.json"));
  garst::Routes routes(scenario.num_uavs());
  routes[0].resize(scenario.num_fires());
  std::iota(routes[0].begin(), routes[0].end(), 0);
  (void)garst::evaluate(scenario, routes);
}
