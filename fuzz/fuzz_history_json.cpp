// The "history" of a solution file, as `garst plot --view convergence` reads it.
#include "harness.hpp"

#include "garst/io/history_io.hpp"
#include "garst/io/json_fields.hpp"

GARST_FUZZ_READER(text) {
  (void)garst::io::parse_history(garst::io::parse_json_text(text, "fuzz.json"), "fuzz.json");
}
