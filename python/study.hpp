// What the bound studies (montecarlo, compare, calibrate) share: Python solvers registered for the
// time of a study, the checks of the generator's and the budget's arguments, and the run itself
// with the GIL released, Ctrl-C honoured and a failure raised (docs/python.md).
#pragma once

#include <atomic>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "garst/model/generator.hpp"
#include "garst/solvers/solver.hpp"
#include "garst/study/distribute.hpp"
#include "interrupt.hpp"

namespace garst::python {

// A Python solver, f(scenario, seed) -> routes, registered under its name for the time of one
// study (solvers/runtime_solvers.hpp), so that make_solver finds it as it finds a built-in one.
class RuntimeSolver {
 public:
  RuntimeSolver(const std::string& name, const py::object& function);
  RuntimeSolver(const RuntimeSolver&) = delete;
  RuntimeSolver& operator=(const RuntimeSolver&) = delete;
  ~RuntimeSolver();

 private:
  std::string name_;
};

// A registry name, or a Python callable registered under `name` (default: its __name__).
struct SolverChoice {
  std::string name;
  std::optional<RuntimeSolver> python;
};
void choose_solver(SolverChoice& choice, const py::object& solver, const py::object& name);

// The ranges of the generator's flags of `garst montecarlo` and `garst compare` (uavs,
// spread rate, area), for the Python arguments of the same names.
void check_generator(const GeneratorOptions& g);

// The budget and the scoring of every solve of a study: --time-limit (None: none),
// --evaluation-limit, --policy and --kappa.
SolveOptions study_solve_options(std::optional<double> time_limit, std::int64_t evaluation_limit,
                                 const std::string& policy, double kappa);

// A failed study as Python's exception, of the failure's kind (garst/util/error.hpp); a Python
// solver's exception is the RuntimeError's __cause__. forget_python_errors() drops those kept.
[[noreturn]] void raise_failure(const StudyFailure& f);
void forget_python_errors();

// The study `run()` with the GIL released, stopped by Ctrl-C through `interrupt` (the study's
// SolveOptions::interrupt), which raises KeyboardInterrupt; a failed run raises (raise_failure).
template <class Study>
auto run_study(const std::atomic<bool>*& interrupt, const Study& run) {
  std::atomic<bool> stop{false};
  interrupt = &stop;
  forget_python_errors();
  decltype(run()) result;
  run_interruptible([&] { result = run(); }, stop);
  interrupt = nullptr;
  if (result.failure) raise_failure(*result.failure);
  forget_python_errors();
  return result;
}

// The dynamic flags of montecarlo and compare (--dynamic, --late-fires, ...), bound as _Dynamic.
struct Dynamic {
  bool flag = false;
  std::optional<int> late_fires, uav_losses;
  std::optional<double> appear_window, spot_distance, loss_window;
  // As --dynamic and the dynamic flags: any of them given makes the scenarios dynamic.
  std::optional<DynamicOptions> chosen(const GeneratorOptions& g) const;
};

}  // namespace garst::python
