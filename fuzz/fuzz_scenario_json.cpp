// Scenario files: JSON text -> ScenarioSpec -> Scenario (the precomputation must accept whatever
// the reader accepted).
#include "harness.hpp"

#include "garst/io/json_fields.hpp"
#include "garst/io/scenario_io.hpp"

GARST_FUZZ_READER(text) {
  const garst::ScenarioSpec spec = garst::io::parse_scenario(garst::io::parse_json_text(text, "fuzz.json"), "fuzz.json");
  const garst::Scenario scenario(spec);
  (void)scenario;
}
