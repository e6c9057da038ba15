// FIRMS CSV: text -> detections -> the GeoJSON scenario `garst import-firms` writes (one UAV
// base, 500 m clustering) -> read back as a scenario.
#include "harness.hpp"

#include "garst/io/firms.hpp"
#include "garst/io/geojson.hpp"

GARST_FUZZ_READER(text) {
  const garst::io::FirmsTable table = garst::io::parse_firms_csv(text, "fuzz.csv");
  if (table.detections.empty()) return;
  garst::io::FirmsImport options;
  options.cluster_distance = 500;
  options.uavs = {table.detections.front().at};
  const nlohmann::json doc = garst::io::firms_to_geojson(table, options);
  (void)garst::io::parse_geojson_scenario(doc, "fuzz.geojson");
}
