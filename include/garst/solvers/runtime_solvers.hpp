// Solvers added while the program runs: the Python module's solvers written in Python
// (docs/python.md#a-solver-written-in-python). make_solver finds them by name, so every study
// runs them beside the built-in ones, unchanged. They take no options and are not in the
// catalogue (the command line does not know them). Adding a name already taken (built in or
// added) throws InputError. Thread-safe.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "garst/solvers/solver.hpp"

namespace garst {

using SolverFactory = std::function<std::unique_ptr<Solver>()>;
void add_runtime_solver(const std::string& name, SolverFactory make);
void remove_runtime_solver(const std::string& name);

}  // namespace garst
