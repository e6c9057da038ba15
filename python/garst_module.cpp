// The compiled half of the Python package `garst` (docs/python.md); python/garst/__init__.py
// re-exports it with a few pure-Python helpers.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "garst/util/error.hpp"

PYBIND11_MODULE(_garst, m) {
  namespace py = pybind11;
  m.doc() = "garst: routes and schedules for firefighting UAVs (the C++ library, compiled)";
  m.attr("__version__") = GARST_VERSION;
  // Bad input, with the one-line message the command line prints after "error: ". A ValueError,
  // so that code catching ValueError for bad arguments catches it too.
  py::register_exception<garst::InputError>(m, "InputError", PyExc_ValueError);
  garst::python::bind_scenario(m);
  garst::python::bind_evaluation(m);
  garst::python::bind_solve(m);
  garst::python::bind_plot(m);
  garst::python::bind_mission(m);
  garst::python::bind_firms(m);
  garst::python::bind_study(m);
  garst::python::bind_compare(m);
}
