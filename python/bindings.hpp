// The pieces of the Python module `_garst` (docs/python.md), one per area, and the conversions
// they share. Every rule stays in the library: these files only translate between Python
// objects and garst's own types and readers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include "garst/mission/simulator.hpp"
#include "garst/options/table.hpp"
#include "garst/schedule/evaluator.hpp"
#include "garst/solvers/options.hpp"
#include "garst/util/choices.hpp"
#include "garst/util/error.hpp"
#include "garst/util/json_text.hpp"

namespace garst::python {

namespace py = pybind11;

// A Python value (dict, list, tuple, str, int, float, bool, None, numpy arrays and scalars) as
// JSON, so that garst's JSON readers check it with the messages they give for files.
nlohmann::json to_json(py::handle value);
py::object from_json(const nlohmann::json& value);

// A number in a __repr__: 6 significant digits.
std::string short_number(double v);

// The ranges of the options table (garst/options/table.hpp), which the command line checks too,
// for the Python argument `name`: InputError "NAME must be a finite number in [LO, HI] (got V)"
// / "NAME must be in [LO, HI] (got V)".
double checked_number(const char* name, double value, double lo, double hi);
std::int64_t checked_integer(const char* name, std::int64_t value, std::int64_t lo,
                             std::int64_t hi);
inline double checked_number(const char* name, double value, const options::Range<double>& r) {
  return checked_number(name, value, r.lo, r.hi);
}
template <class T>
T checked_integer(const char* name, std::int64_t value, const options::Range<T>& r) {
  return static_cast<T>(checked_integer(name, value, r.lo, r.hi));
}

// The value named `text` among `choices` (the names --policy, --replan and --online take), for
// the Python argument `name`: InputError "NAME must be skip or visit (got \"x\")".
template <class E, std::size_t N>
E named_choice(const Choices<E, N>& choices, const std::string& text, const char* name) {
  if (const auto value = value_named(choices, text)) return *value;
  throw InputError(std::string(name) + " must be " + names_text(choices) + " (got " +
                   show_json(text) + ")");
}

EvaluationOptions evaluation_options(const std::string& policy, double kappa);

// The scenario a function is given: a Scenario, a dict in the scenario file's format, or a path
// (str or os.PathLike) to a scenario file (JSON or GeoJSON, as garst.load reads it).
py::object as_scenario(const py::handle& value);

// pickle (so copy.deepcopy, multiprocessing, joblib) and == for the bound value type T of `cls`,
// through its state: a tuple of Python values (other such types among them) from which
// `from_state` builds an equal T. Two values are equal when their states are; like a list, such
// a value is not hashable.
template <class T, class Class, class State, class FromState>
void add_value_semantics(Class& cls, State state, FromState from_state) {
  cls.def(py::pickle([state](const T& v) { return state(v); },
                     [from_state](const py::tuple& t) { return from_state(t); }));
  cls.def("__eq__", [state](const T& a, const py::object& b) -> py::object {
    if (!py::isinstance<T>(b)) return py::reinterpret_borrow<py::object>(Py_NotImplemented);
    return py::bool_(state(a).equal(state(b.template cast<const T&>())));
  });
  cls.attr("__hash__") = py::none();
}

// A Python object that C++ threads share, released with the GIL held whichever thread drops the
// last reference (a Python solver, a progress callable).
using SharedCallable = std::shared_ptr<py::object>;
inline SharedCallable share(py::object f) {
  return {new py::object(std::move(f)), [](py::object* p) {
            const py::gil_scoped_acquire gil;
            delete p;
          }};
}

// The progress lines of a solve, a mission or a study (docs/python.md#progress), as the argument
// `progress` asks: False or None, none; True, each line written to Python's own sys.stderr (so it
// shows in Jupyter, which does not show the process's stderr); a callable, called with each line.
// Called from the worker thread: it takes the GIL for each line. An exception of the callable
// is reported as unraisable and the work goes on.
std::function<void(const std::string&)> progress_lines(const py::object& progress);

// A solver's own options from a dict (None: none), as `--option NAME=VALUE` gives them.
OptionMap option_map(py::handle options);

void bind_scenario(py::module_& m);
void bind_evaluation(py::module_& m);
void bind_solve(py::module_& m);
void bind_plot(py::module_& m);
void bind_mission(py::module_& m);
void bind_firms(py::module_& m);
void bind_study(py::module_& m);
void bind_compare(py::module_& m);

}  // namespace garst::python
