// Mission state files (`garst replan`): JSON text -> scenario and state, checked against each
// other, then the re-plan problem built and planned by greedy, as `garst replan --solver greedy`
// would: whatever the reader accepts must give a problem that plans without undefined behaviour.
#include "harness.hpp"

#include "garst/io/json_fields.hpp"
#include "garst/io/mission_io.hpp"
#include "garst/mission/simulator.hpp"

GARST_FUZZ_READER(text) {
  const garst::io::StateFile file =
      garst::io::parse_state(garst::io::parse_json_text(text, "fuzz.json"), "fuzz.json");
  garst::mission::SimulateOptions options;
  options.solver = "greedy";
  garst::Rng rng(1);
  (void)garst::mission::replan(file.scenario, file.state, rng, options);
}
