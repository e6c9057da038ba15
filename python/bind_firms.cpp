// NASA FIRMS detections from Python (docs/geo.md): `garst import-firms` with the same reader
// (io::read_firms_csv), the same option parsers (io/firms_options.hpp) and the same scenario
// builder (io::firms_to_geojson). garst/__init__.py's import_firms turns Python values (tuples,
// datetimes) into the option texts these parse.
#include <optional>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "garst/io/firms.hpp"
#include "garst/io/firms_options.hpp"
#include "garst/io/geojson.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/model/scenario.hpp"
#include "garst/util/error.hpp"

namespace garst::python {

namespace {

// The options as `garst import-firms` reads them from its flags; messages name the arguments.
io::FirmsImport firms_options(const std::optional<std::string>& bbox,
                              const std::optional<std::string>& since,
                              const std::vector<std::string>& uavs, const std::string& radius_from,
                              double cluster_distance, bool static_fires,
                              const std::optional<std::string>& t0,
                              std::optional<double> wind_speed, std::optional<double> wind_from,
                              const std::optional<std::string>& assets) {
  io::FirmsImport o;
  if (assets) o.assets = io::read_assets_file(*assets);
  if (bbox) o.bbox = io::parse_bbox(*bbox, "bbox");
  if (since) o.since = io::parse_firms_time(*since, "since");
  o.radius = io::parse_radius_rule(radius_from, "radius_from");
  o.cluster_distance =
      checked_number("cluster_distance", cluster_distance, options::kClusterDistance);
  o.keep_times = !static_fires;
  if (wind_speed) o.wind_speed = checked_number("wind_speed", *wind_speed, options::kWindSpeed);
  if (wind_from) o.wind_from_deg = checked_number("wind_from", *wind_from, options::kWindFrom);
  if (t0) {
    if (static_fires) throw InputError("t0 cannot be given with static=True (no appears_s)");
    o.time_origin = io::parse_firms_time(*t0, "t0");
  }
  for (std::size_t k = 0; k < uavs.size(); ++k)
    o.uavs.push_back(io::parse_lonlat(uavs[k], "uavs[" + std::to_string(k) + "]"));
  if (o.uavs.empty())
    throw InputError("import_firms needs at least one UAV base: give uavs=[(lon, lat), ...]");
  return o;
}

Scenario import_firms(const std::string& path, const std::optional<std::string>& bbox,
                      const std::optional<std::string>& since, const std::vector<std::string>& uavs,
                      const std::string& radius_from, double cluster_distance, bool static_fires,
                      const std::optional<std::string>& t0, std::optional<double> wind_speed,
                      std::optional<double> wind_from, const std::optional<std::string>& assets,
                      const std::optional<std::string>& output) {
  const io::FirmsImport o = firms_options(bbox, since, uavs, radius_from, cluster_distance,
                                          static_fires, t0, wind_speed, wind_from, assets);
  const nlohmann::json doc = io::firms_to_geojson(io::read_firms_csv(path), o);
  Scenario scenario(io::parse_geojson_scenario(doc, output.value_or("import_firms")));
  if (output) io::write_file_atomic(*output, doc.dump(1) + "\n");  // as import-firms -o writes it
  return scenario;
}

}  // namespace

void bind_firms(py::module_& m) {
  m.def("_import_firms", &import_firms, py::arg("path"), py::kw_only(), py::arg("bbox"),
        py::arg("since"), py::arg("uavs"), py::arg("radius_from"), py::arg("cluster_distance"),
        py::arg("static"), py::arg("t0"), py::arg("wind_speed"), py::arg("wind_from"),
        py::arg("assets"), py::arg("output"),
        "import-firms with its options as the flags' texts (see garst.import_firms)");
}

}  // namespace garst::python
