// Scenarios from Python: built from lists, dicts or numpy arrays (checked by the scenario file's
// own reader, io::parse_scenario, so a bad value gets the file's message), generated, loaded from
// every format garst reads, and saved.
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "garst/io/geojson.hpp"
#include "garst/io/scenario_io.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/model/generator.hpp"
#include "garst/util/error.hpp"
#include "garst/util/json_text.hpp"

namespace garst::python {

namespace {

using nlohmann::json;

// What messages call a scenario that came from Python rather than from a file.
constexpr const char* kLabel = "scenario";

// A fire or UAV given as a row, (x, y, radius) or (x, y), as the object the file format holds.
json row_to_object(const json& row, const char* list, std::size_t k) {
  if (!row.is_array()) return row;  // an object (or a wrong value parse_scenario then names)
  const bool fire = std::string(list) == "fires";
  const std::size_t width = fire ? 3 : 2;
  if (row.size() != width)
    throw InputError(std::string(kLabel) + ": " + list + "[" + std::to_string(k) + "] must be " +
                     (fire ? "(x, y, radius)" : "(x, y)") + " or an object (got " + show_json(row) +
                     ")");
  json out = {{"x", row[0]}, {"y", row[1]}};
  if (fire) out["radius"] = row[2];
  return out;
}

json rows_to_list(py::handle rows, const char* list) {
  json out = to_json(rows);
  if (!out.is_array()) return out;  // parse_scenario names the wrong type
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = row_to_object(out[k], list, k);
  return out;
}

Scenario from_python(const py::object& doc, const py::object& fires, const py::object& uavs,
                     double speed, double quench_rate, double spread_rate, const py::object& area,
                     const std::string& name) {
  json j;
  if (!doc.is_none()) {
    if (!fires.is_none() || !uavs.is_none())
      throw py::type_error("Scenario: give either a document or fires= and uavs=, not both");
    j = to_json(doc);
  } else {
    if (fires.is_none() || uavs.is_none())
      throw py::type_error("Scenario: fires= and uavs= are required");
    j = {{"speed", speed},
         {"quench_rate", quench_rate},
         {"spread_rate", spread_rate},
         {"fires", rows_to_list(fires, "fires")},
         {"uavs", rows_to_list(uavs, "uavs")}};
    if (!name.empty()) j["name"] = name;
    if (!area.is_none()) {
      json a = to_json(area);
      if (a.is_array() && a.size() == 2) a = {{"width", a[0]}, {"height", a[1]}};
      j["area"] = a;
    }
  }
  return Scenario(io::parse_scenario(j, kLabel));
}

// The ranges of `garst generate`'s options (src/cli/cmd_generate.cpp), as InputError.
void check_generator(const GeneratorOptions& g) {
  auto count = [](int v, int hi, const char* what) {
    if (v < 1 || v > hi)
      throw InputError(std::string(what) + " must be a count in [1, " + std::to_string(hi) +
                       "] (got " + std::to_string(v) + ")");
  };
  count(g.fires, options::kFires.hi, "fires");
  count(g.uavs, options::kUavs.hi, "uavs");
  auto within = [](double v, const options::Range<double>& r, const char* what) {
    if (!(std::isfinite(v) && v >= r.lo && v <= r.hi))
      throw InputError(std::string(what) + " must be a finite number in [" + show_json(r.lo) +
                       ", " + show_json(r.hi) + "] (got " + show_json(v) + ")");
  };
  within(g.width, options::kAreaSide, "width");
  within(g.height, options::kAreaSide, "height");
  within(g.spread_rate, options::kSpreadRate, "spread_rate");
  within(g.speed, options::kSpeed, "speed");
  within(g.quench_rate, options::kQuenchRate, "quench_rate");
  within(g.radius_min, options::kRadius, "radius_min");
  within(g.radius_max, {g.radius_min, options::kRadius.hi}, "radius_max");
}

void check_index(int k, int count, const char* what) {
  if (k < 0 || k >= count)
    throw py::index_error(std::string(what) + " index " + std::to_string(k) + " not in [0, " +
                          std::to_string(count) + ")");
}

// A physical quantity of an accessor (an area, a duration): finite and not negative.
double check_non_negative(double value, const char* what) {
  if (!(std::isfinite(value) && value >= 0))
    throw InputError(std::string(what) + " must be a finite number >= 0 (got " + show_json(value) +
                     ")");
  return value;
}

std::string scenario_repr(const Scenario& s) {
  std::string out = "Scenario(";
  if (!s.spec().name.empty()) out += "name=" + show_json(s.spec().name) + ", ";
  return out + "fires=" + std::to_string(s.num_fires()) + ", uavs=" + std::to_string(s.num_uavs()) +
         ")";
}

void bind_specs(py::module_& m) {
  py::class_<UavSpec>(m, "Uav", "A UAV as the scenario gives it (docs/formats.md)")
      .def_readonly("x", &UavSpec::x)
      .def_readonly("y", &UavSpec::y)
      .def_readonly("speed", &UavSpec::speed, "m/s; None = the mission's")
      .def_readonly("quench_rate", &UavSpec::quench_rate, "m²/s; None = the mission's")
      .def_readonly("id", &UavSpec::id)
      .def_readonly("available_s", &UavSpec::available_s)
      .def_readonly("lost_s", &UavSpec::lost_s)
      .def("__repr__", [](const UavSpec& u) {
        return "Uav(id=" + show_json(u.id) + ", x=" + show_json(u.x) + ", y=" + show_json(u.y) +
               ")";
      });
  py::class_<FireSpec>(m, "Fire", "A fire as the scenario gives it (docs/formats.md)")
      .def_readonly("x", &FireSpec::x)
      .def_readonly("y", &FireSpec::y)
      .def_readonly("initial_area", &FireSpec::initial_area, "m², A_j0")
      .def_readonly("radius", &FireSpec::radius, "m, as given (None when an area was)")
      .def_readonly("spread_rate", &FireSpec::spread_rate,
                    "m/s (with wind: the head's); None = the mission's")
      .def_readonly("wind_speed", &FireSpec::wind_speed, "mid-flame wind, m/s; None = 0")
      .def_readonly("wind_from_deg", &FireSpec::wind_from_deg,
                    "where the wind blows from, degrees clockwise from north; None = 0")
      .def_readonly("id", &FireSpec::id)
      .def_readonly("appears_s", &FireSpec::appears_s)
      .def_readonly("priority", &FireSpec::priority,
                    "how much the fire matters, a positive weight; None = 1")
      .def("__repr__", [](const FireSpec& f) {
        return "Fire(id=" + show_json(f.id) + ", x=" + show_json(f.x) + ", y=" + show_json(f.y) +
               ", initial_area=" + show_json(f.initial_area) + ")";
      });
}

// The x, y of fires or UAVs as an (n, 2) numpy array: a copy, so that the scenario stays
// immutable.
template <class Spec>
py::array_t<double> positions(const std::vector<Spec>& items) {
  py::array_t<double> out({static_cast<py::ssize_t>(items.size()), py::ssize_t{2}});
  auto v = out.mutable_unchecked<2>();
  for (std::size_t k = 0; k < items.size(); ++k) {
    const auto row = static_cast<py::ssize_t>(k);
    v(row, 0) = items[k].x;
    v(row, 1) = items[k].y;
  }
  return out;
}

void bind_scenario_class(py::module_& m) {
  py::class_<Scenario>(m, "Scenario", "An immutable problem: UAVs, fires and the mission's rates")
      .def(py::init(&from_python), py::arg("doc") = py::none(), py::kw_only(),
           py::arg("fires") = py::none(), py::arg("uavs") = py::none(),
           py::arg("speed") = kDefaultSpeed, py::arg("quench_rate") = kDefaultQuenchRate,
           py::arg("spread_rate") = kDefaultSpreadRate, py::arg("area") = py::none(),
           py::arg("name") = "",
           "Scenario(doc) from a dict in the scenario file format, or Scenario(fires=, uavs=, "
           "...) with fires as (x, y, radius) rows or dicts and UAVs as (x, y) rows or dicts "
           "(lists or numpy arrays). Checked like a scenario file; InputError otherwise.")
      .def_property_readonly("name", [](const Scenario& s) { return s.spec().name; })
      .def_property_readonly("num_fires", &Scenario::num_fires)
      .def_property_readonly("num_uavs", &Scenario::num_uavs)
      .def_property_readonly("fires", [](const Scenario& s) { return s.spec().fires; })
      .def_property_readonly("uavs", [](const Scenario& s) { return s.spec().uavs; })
      .def_property_readonly("mission_speed", [](const Scenario& s) { return s.spec().speed; })
      .def_property_readonly("mission_quench_rate",
                             [](const Scenario& s) { return s.spec().quench_rate; })
      .def_property_readonly("mission_spread_rate",
                             [](const Scenario& s) { return s.spec().spread_rate; })
      .def_property_readonly("area",
                             [](const Scenario& s) -> std::optional<std::pair<double, double>> {
                               if (!s.spec().area) return std::nullopt;
                               return std::pair{s.spec().area->width, s.spec().area->height};
                             })
      .def(
          "to_dict", [](const Scenario& s) { return from_json(io::scenario_to_json(s.spec())); },
          "The scenario file's document")
      .def("to_json", [](const Scenario& s) { return io::scenario_to_json(s.spec()).dump(2); })
      .def(
          "save",
          [](const Scenario& s, const std::string& path) {
            if (io::is_geojson_path(path))
              throw InputError(path + ": garst writes scenarios as JSON only (not GeoJSON)");
            io::write_file_atomic(path, io::scenario_to_json(s.spec()).dump(2) + "\n");
          },
          py::arg("path"), "Write the scenario file (JSON), whole or not at all")
      // numpy views for a notebook.
      .def_property_readonly(
          "fire_positions", [](const Scenario& s) { return positions(s.spec().fires); },
          "(n, 2) array of the fires' x, y, m")
      .def_property_readonly(
          "uav_positions", [](const Scenario& s) { return positions(s.spec().uavs); },
          "(m, 2) array of the UAVs' start x, y, m")
      .def_property_readonly(
          "distance_matrix",
          [](const Scenario& s) {
            const auto n = static_cast<py::ssize_t>(s.num_fires());
            py::array_t<double> out({n, n});
            auto v = out.mutable_unchecked<2>();
            for (int a = 0; a < s.num_fires(); ++a)
              for (int b = 0; b < s.num_fires(); ++b) v(a, b) = s.distance(a, b);
            return out;
          },
          "(n, n) array of the distances between fires, m (the scenario's own table)")
      // The physics of each (UAV, fire) pair (docs/model.md), indices checked.
      .def(
          "deadline",
          [](const Scenario& s, int uav, int fire) {
            check_index(uav, s.num_uavs(), "uav");
            check_index(fire, s.num_fires(), "fire");
            return s.deadline(uav, fire);
          },
          py::arg("uav"), py::arg("fire"), "T_d, s from t = 0")
      .def(
          "critical_area",
          [](const Scenario& s, int uav, int fire) {
            check_index(uav, s.num_uavs(), "uav");
            check_index(fire, s.num_fires(), "fire");
            return s.critical_area(uav, fire);
          },
          py::arg("uav"), py::arg("fire"), "A_c, m²")
      .def(
          "flight_time_from_start",
          [](const Scenario& s, int uav, int fire) {
            check_index(uav, s.num_uavs(), "uav");
            check_index(fire, s.num_fires(), "fire");
            return s.flight_time_from_start(uav, fire);
          },
          py::arg("uav"), py::arg("fire"))
      .def(
          "distance",
          [](const Scenario& s, int a, int b) {
            check_index(a, s.num_fires(), "fire");
            check_index(b, s.num_fires(), "fire");
            return s.distance(a, b);
          },
          py::arg("from_fire"), py::arg("to_fire"))
      .def(
          "area_at",
          [](const Scenario& s, int fire, double t) {
            check_index(fire, s.num_fires(), "fire");
            if (!std::isfinite(t))
              throw InputError("t must be a finite number (got " + show_json(t) + ")");
            return s.area_at(fire, t);
          },
          py::arg("fire"), py::arg("t"), "A free fire's area at time t, m²")
      .def(
          "area_under_mitigation",
          [](const Scenario& s, int uav, int fire, double area, double elapsed) {
            check_index(uav, s.num_uavs(), "uav");
            check_index(fire, s.num_fires(), "fire");
            check_non_negative(area, "area");
            check_non_negative(elapsed, "elapsed");
            return s.fire_model(fire).area_under_mitigation(area, s.quench_rate(uav), elapsed);
          },
          py::arg("uav"), py::arg("fire"), py::arg("area"), py::arg("elapsed"),
          "The fire's area `elapsed` s after UAV `uav` began to quench it at `area` m² (0 once "
          "it is out; docs/model.md)")
      .def(
          "fire_outline",
          [](const Scenario& s, int fire, double area) {
            check_index(fire, s.num_fires(), "fire");
            check_non_negative(area, "area");
            const FireEllipse e = s.fire_model(fire).ellipse(area);
            const FireSpec& f = s.spec().fires[fire];
            return py::dict(
                py::arg("centre") = py::make_tuple(f.x + e.centre_dx, f.y + e.centre_dy),
                py::arg("semi_major") = e.semi_major, py::arg("semi_minor") = e.semi_minor,
                py::arg("heading") = py::make_tuple(e.heading_x, e.heading_y));
          },
          py::arg("fire"), py::arg("area"),
          "The fire's ellipse when its area is `area` m² (docs/model.md#wind-driven-fires): "
          "centre (x, y) m, semi_major and semi_minor m, heading: the unit vector the head runs "
          "along. Without wind a circle centred on the fire.")
      .def(
          "equivalent_spread_rate",
          [](const Scenario& s, int fire) {
            check_index(fire, s.num_fires(), "fire");
            return s.fire_model(fire).equivalent_spread_rate();
          },
          py::arg("fire"),
          "φe, m/s: the spread rate of the circle whose area grows as this fire's does")
      // Pickling (and so copy.deepcopy, multiprocessing, joblib) through the scenario file's
      // document, which reads back to the same scenario, bit for bit; == compares documents.
      .def(py::pickle([](const Scenario& s) { return io::scenario_to_json(s.spec()).dump(); },
                      [](const std::string& text) {
                        return Scenario(io::parse_scenario(json::parse(text), "pickle"));
                      }))
      .def("__eq__",
           [](const Scenario& a, const py::object& b) -> py::object {
             if (!py::isinstance<Scenario>(b))
               return py::reinterpret_borrow<py::object>(Py_NotImplemented);
             return py::bool_(io::scenario_to_json(a.spec()) ==
                              io::scenario_to_json(b.cast<const Scenario&>().spec()));
           })
      .def("__hash__",
           [](const Scenario& s) {
             return py::hash(py::str(io::scenario_to_json(s.spec()).dump()));
           })
      .def("__repr__", &scenario_repr);
}

Scenario generate(int fires, int uavs, std::uint64_t seed, double width, double height,
                  double radius_min, double radius_max, double speed, double quench_rate,
                  double spread_rate, int late_fires, double appear_window, double spot_distance,
                  int uav_losses, double loss_window) {
  const GeneratorOptions g{fires,      uavs,  width,       height,     radius_min,
                           radius_max, speed, quench_rate, spread_rate};
  check_generator(g);
  Rng rng(seed);
  if (late_fires == 0 && uav_losses == 0) return Scenario(generate_scenario(g, rng));
  const DynamicOptions d{late_fires, appear_window, spot_distance, uav_losses, loss_window};
  check_dynamic_options(d, g, static_cast<int>(io::kMaxFires),
                        [](const std::string& field) { return field; });
  return Scenario(generate_dynamic_scenario(g, d, rng));
}

}  // namespace

py::object as_scenario(const py::handle& value) {
  if (py::isinstance<Scenario>(value)) return py::reinterpret_borrow<py::object>(value);
  if (py::isinstance<py::dict>(value)) return py::type::of<Scenario>()(value);
  // os.fspath raises TypeError for anything that is not a path, naming its type.
  const py::object path = py::module_::import("os").attr("fspath")(value);
  return py::cast(Scenario(io::read_any_scenario(path.cast<std::string>())));
}

void bind_scenario(py::module_& m) {
  bind_specs(m);
  bind_scenario_class(m);
  const GeneratorOptions g;
  const DynamicOptions d;
  m.def("generate", &generate, py::kw_only(), py::arg("fires"), py::arg("uavs"),
        py::arg("seed") = 1, py::arg("width") = g.width, py::arg("height") = g.height,
        py::arg("radius_min") = g.radius_min, py::arg("radius_max") = g.radius_max,
        py::arg("speed") = g.speed, py::arg("quench_rate") = g.quench_rate,
        py::arg("spread_rate") = g.spread_rate, py::arg("late_fires") = 0,
        py::arg("appear_window") = d.appear_window, py::arg("spot_distance") = d.spot_distance,
        py::arg("uav_losses") = 0, py::arg("loss_window") = d.loss_window,
        "The generator of `garst generate` (docs/model.md): the same seed gives the same "
        "scenario. late_fires or uav_losses > 0 make it dynamic (`--dynamic`).");
  m.def(
      "load", [](const std::string& path) { return Scenario(io::read_any_scenario(path)); },
      py::arg("path"),
      "A scenario file: JSON, or GeoJSON by its .geojson extension (as `garst solve` reads it)");
  m.def(
      "load_routes",
      [](const std::string& path, const Scenario& s) { return io::read_routes_file(path, s); },
      py::arg("path"), py::arg("scenario"),
      "The routes of a solution file, checked against the scenario");
}

}  // namespace garst::python
