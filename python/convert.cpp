#include <cmath>
#include <cstdio>
#include <string>

#include "bindings.hpp"
#include "garst/util/error.hpp"
#include "garst/util/json_text.hpp"

namespace garst::python {

using nlohmann::json;

json to_json(py::handle value) {
  if (value.is_none()) return nullptr;
  // bool before int: Python's True is an int too.
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) {
    // Beyond int64 the value is kept as a double, which the readers then range-check.
    try {
      return value.cast<std::int64_t>();
    } catch (const py::cast_error&) {
      return value.cast<double>();
    }
  }
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    json out = json::object();
    for (const auto& [key, item] : value.cast<py::dict>())
      out[py::str(key).cast<std::string>()] = to_json(item);
    return out;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    json out = json::array();
    for (const auto& item : value) out.push_back(to_json(item));
    return out;
  }
  // numpy arrays and scalars (numpy.int64 is no Python int): their Python equivalent.
  if (py::hasattr(value, "tolist")) return to_json(value.attr("tolist")());
  throw py::type_error("cannot use a " + py::type::of(value).attr("__name__").cast<std::string>() +
                       " as a garst value (give numbers, strings, lists and dicts)");
}

py::object from_json(const json& value) {
  switch (value.type()) {
    case json::value_t::null: return py::none();
    case json::value_t::boolean: return py::bool_(value.get<bool>());
    case json::value_t::number_integer: return py::int_(value.get<std::int64_t>());
    case json::value_t::number_unsigned: return py::int_(value.get<std::uint64_t>());
    case json::value_t::number_float: return py::float_(value.get<double>());
    case json::value_t::string: return py::str(value.get<std::string>());
    case json::value_t::array: {
      py::list out;
      for (const json& item : value) out.append(from_json(item));
      return out;
    }
    case json::value_t::object: {
      py::dict out;
      for (const auto& [key, item] : value.items()) out[py::str(key)] = from_json(item);
      return out;
    }
    default: return py::none();
  }
}

std::string short_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

double checked_number(const char* name, double value, double lo, double hi) {
  if (!(std::isfinite(value) && value >= lo && value <= hi))
    throw InputError(std::string(name) + " must be a finite number in [" + short_number(lo) + ", " +
                     short_number(hi) + "] (got " + show_json(value) + ")");
  return value;
}

std::int64_t checked_integer(const char* name, std::int64_t value, std::int64_t lo,
                             std::int64_t hi) {
  if (value < lo || value > hi)
    throw InputError(std::string(name) + " must be in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "] (got " + std::to_string(value) + ")");
  return value;
}

std::function<void(const std::string&)> progress_lines(const py::object& progress) {
  if (progress.is_none() || (py::isinstance<py::bool_>(progress) && !progress.cast<bool>()))
    return nullptr;
  if (!py::isinstance<py::bool_>(progress) && !PyCallable_Check(progress.ptr()))
    throw py::type_error("progress must be True, False or a callable taking one line");
  const bool to_stderr = py::isinstance<py::bool_>(progress);
  return [to_stderr, target = share(progress)](const std::string& line) {
    const py::gil_scoped_acquire gil;
    try {
      if (to_stderr)
        py::module_::import("sys").attr("stderr").attr("write")(line + "\n");
      else
        (*target)(line);
    } catch (py::error_already_set& e) {
      e.discard_as_unraisable("garst progress");
    }
  };
}

EvaluationOptions evaluation_options(const std::string& policy, double kappa) {
  return {named_choice(kInfeasiblePolicies, policy, "policy"),
          checked_number("kappa", kappa, options::kKappa)};
}

}  // namespace garst::python
