// The pieces of the Python module `_garst` (docs/python.md), one per area, and the conversions
// they share. Every rule stays in the library: these files only translate between Python
// objects and garst's own types and readers.
#pragma once

#include <string>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include "garst/schedule/evaluator.hpp"

namespace garst::python {

namespace py = pybind11;

// A Python value (dict, list, tuple, str, int, float, bool, None, numpy arrays and scalars) as
// JSON, so that garst's JSON readers check it with the messages they give for files.
nlohmann::json to_json(py::handle value);
py::object from_json(const nlohmann::json& value);

// A number in a __repr__: 6 significant digits.
std::string short_number(double v);

// "skip" or "visit", as --policy takes them.
InfeasiblePolicy policy_from_name(const std::string& name);
EvaluationOptions evaluation_options(const std::string& policy, double kappa);

void bind_scenario(py::module_& m);
void bind_evaluation(py::module_& m);
void bind_solve(py::module_& m);
void bind_plot(py::module_& m);

}  // namespace garst::python
