// Types shared by the bindings of the evaluator and of the solvers.
#pragma once

#include <string>
#include <vector>

#include "bindings.hpp"
#include "garst/schedule/evaluator.hpp"

namespace garst::python {

// A schedule as Python sees it: a sequence of Task with to_numpy().
struct Schedule {
  std::vector<Task> tasks;
};

// Routes from Python checked like a solution file's "routes" (io::parse_routes); `label` takes
// the file's place in messages.
Routes routes_from_python(py::handle routes, const Scenario& scenario, const std::string& label);

}  // namespace garst::python
