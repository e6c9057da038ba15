// The compiled half of the Python package `garst` (docs/python.md); python/garst/__init__.py
// re-exports it with a few pure-Python helpers.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "garst/util/error.hpp"

PYBIND11_MODULE(_garst, m) {
  namespace py = pybind11;
  m.doc() = "garst: routes and schedules for firefighting UAVs (the C++ library, compiled)";
  m.attr("__version__") = GARST_VERSION;
  // The kinds of error (garst/util/error.hpp), with the one-line message the command line prints
  // after "error: ". Bad input is a ValueError, so that code catching ValueError for bad
  // arguments catches it too; a refused instance is an InputError (registered after it, so that
  // pybind11 tries it first); an interrupt is Python's own KeyboardInterrupt; anything else stays
  // pybind11's RuntimeError.
  const auto input_error =
      py::register_exception<garst::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<garst::RefusedError>(m, "RefusedError", input_error.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const garst::Interrupted&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    }
  });
  garst::python::bind_scenario(m);
  garst::python::bind_evaluation(m);
  garst::python::bind_solve(m);
  garst::python::bind_plot(m);
  garst::python::bind_mission(m);
  garst::python::bind_firms(m);
  garst::python::bind_study(m);
  garst::python::bind_compare(m);
}
