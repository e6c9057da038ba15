// Solution files: the routes are read against a fixed scenario of 3 UAVs and 5 fires, then
// evaluated (the evaluator must accept whatever the reader accepted).
#include "harness.hpp"

#include "garst/io/json_fields.hpp"
#include "garst/io/solution_io.hpp"

namespace {
garst::Scenario fixed_scenario() {
  garst::ScenarioSpec spec;
  spec.speed = 20;
  spec.quench_rate = 20;
  spec.spread_rate = 0.1;
  spec.uavs = {{0, 0, {}, {}}, {500, 500, {}, {}}, {1000, 0, 30.0, 25.0}};
  for (int j = 0; j < 5; ++j) spec.fires.push_back({100.0 * j, 300.0, 50.0 + j, {}, {}});
  return garst::Scenario(spec);
}
}  // namespace

GARST_FUZZ_READER(text) {
  static const garst::Scenario scenario = fixed_scenario();
  const garst::Routes routes =
      garst::io::parse_routes(garst::io::parse_json_text(text, "fuzz.json"), "fuzz.json", scenario);
  (void)garst::evaluate(scenario, routes);
}
