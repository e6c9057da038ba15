// The studies from Python: `montecarlo` is the study code of `garst montecarlo` (src/study), with
// its seeds, its parallel loop and its JSON and CSV; a solver written in Python runs inside it
// beside the built-in ones through a runtime solver of the registry
// (solvers/runtime_solvers.hpp), scored by the same evaluator (docs/python.md). The pieces every
// bound study shares (study.hpp: Python solvers, argument checks, the interruptible run) are
// defined here too; compare and calibrate are bound in bind_compare.cpp.
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "garst/io/scenario_io.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/io/study_io.hpp"
#include "garst/solvers/runtime_solvers.hpp"
#include "garst/study/montecarlo.hpp"
#include "garst/util/error.hpp"
#include "garst/util/json_text.hpp"
#include "schedule.hpp"
#include "study.hpp"

namespace garst::python {

namespace {

// What the Python solvers of the study now running raised, by the text it became in the study's
// failure ("solver NAME raised KeyError: 'x'"), so that raise_failure can chain the study's
// error to it (__cause__). Read and written with the GIL held; never destroyed, as a Python
// object may not be released at exit without the GIL.
std::vector<std::pair<std::string, py::object>>& raised_in_python() {
  static auto* raised = new std::vector<std::pair<std::string, py::object>>;
  return *raised;
}

// A solver written in Python, f(scenario, seed) -> routes, as a Solver. Its routes are checked
// like a solution file's (io::parse_routes) and scored by the study's evaluator. Each call takes
// the GIL, so Python solvers run one at a time even when a study spreads runs over threads.
// `seed` is the first child seed of the run's generator: the same on every machine and thread
// count.
class PythonSolver final : public Solver {
 public:
  PythonSolver(std::string name, SharedCallable function)
      : name_(std::move(name)), function_(std::move(function)) {}
  std::string name() const override { return name_; }

  SolveResult solve(const Scenario& scenario, Rng& rng, const SolveOptions&) const override {
    const std::uint64_t seed = rng.child_seed();
    const py::gil_scoped_acquire gil;
    SolveResult out;
    try {
      const py::object routes = (*function_)(scenario, seed);
      out.routes = routes_from_python(routes, scenario, "solver " + name_);
    } catch (py::error_already_set& e) {
      // Python's error as text, so that it crosses the study's threads without the GIL; the
      // exception itself is kept for raise_failure, which chains to it (its traceback there).
      const std::string what = e.what();
      const std::string text = "solver " + name_ + " raised " + what.substr(0, what.find('\n'));
      if (raised_in_python().size() < 64) {
        const py::object& error = e.value();
        if (e.trace()) PyException_SetTraceback(error.ptr(), e.trace().ptr());
        raised_in_python().emplace_back(text, error);
      }
      throw std::runtime_error(text);
    }
    return out;
  }

 private:
  std::string name_;
  SharedCallable function_;
};

}  // namespace

RuntimeSolver::RuntimeSolver(const std::string& name, const py::object& function) : name_(name) {
  SharedCallable shared = share(function);
  add_runtime_solver(name, [name, shared] { return std::make_unique<PythonSolver>(name, shared); });
}

RuntimeSolver::~RuntimeSolver() { remove_runtime_solver(name_); }

void choose_solver(SolverChoice& choice, const py::object& solver, const py::object& name) {
  if (py::isinstance<py::str>(solver)) {
    choice.name = solver.cast<std::string>();
    return;
  }
  if (!PyCallable_Check(solver.ptr()))
    throw py::type_error("solver must be a registry name or a callable f(scenario, seed)");
  choice.name =
      !name.is_none()
          ? name.cast<std::string>()
          : py::str(py::getattr(solver, "__name__", py::str("python"))).cast<std::string>();
  choice.python.emplace(choice.name, solver);
}

void forget_python_errors() { raised_in_python().clear(); }

void raise_failure(const StudyFailure& f) {
  py::object cause;
  for (const auto& [text, error] : raised_in_python())
    if (f.message.find(text) != std::string::npos) cause = error;
  forget_python_errors();
  if (!cause || f.kind != ErrorKind::internal) throw_error(f.kind, f.message);
  // RuntimeError(message) from the Python solver's own exception, as `raise ... from e` does.
  const py::object error = py::module_::import("builtins").attr("RuntimeError")(f.message);
  PyException_SetCause(error.ptr(), cause.release().ptr());  // steals the reference
  PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(error.ptr())), error.ptr());
  throw py::error_already_set();
}

void check_generator(const GeneratorOptions& g) {
  checked_integer("uavs", g.uavs, options::kUavs);
  checked_number("spread_rate", g.spread_rate, options::kSpreadRate);
  checked_number("width", g.width, options::kAreaSide);
  checked_number("height", g.height, options::kAreaSide);
}

SolveOptions study_solve_options(std::optional<double> time_limit, std::int64_t evaluation_limit,
                                 const std::string& policy, double kappa) {
  SolveOptions o;
  o.evaluation = evaluation_options(policy, kappa);
  o.evaluation_limit =
      checked_integer("evaluation_limit", evaluation_limit, options::kEvaluationLimit);
  if (time_limit) o.time_limit_s = checked_number("time_limit", *time_limit, options::kTimeLimit);
  return o;
}

std::optional<DynamicOptions> Dynamic::chosen(const GeneratorOptions& g) const {
  if (!(flag || late_fires || uav_losses || appear_window || spot_distance || loss_window))
    return std::nullopt;
  DynamicOptions d;
  d.late_fires = late_fires.value_or(d.late_fires);
  d.uav_losses = uav_losses.value_or(d.uav_losses);
  d.appear_window = appear_window.value_or(d.appear_window);
  d.spot_distance = spot_distance.value_or(d.spot_distance);
  d.loss_window = loss_window.value_or(d.loss_window);
  check_dynamic_options(d, g, static_cast<int>(io::kMaxFires),
                        [](const std::string& field) { return field; });
  return d;
}

namespace {

struct MonteCarlo {
  std::string solver;
  std::uint64_t seed = 0;
  MonteCarloResult result;
};

// The ranges of `garst montecarlo`'s flags (src/cli/cmd_montecarlo.cpp).
void check_montecarlo(const MonteCarloOptions& o) {
  for (const int n : o.fires) checked_integer("fires", n, options::kFires);
  if (o.fires.empty()) throw InputError("fires must name at least one number of fires");
  check_generator(o.generator);
  checked_integer("runs", o.runs, options::kRuns);
  checked_integer("threads", o.threads, options::kThreads);
}

MonteCarlo montecarlo(const std::vector<int>& fires, int uavs, int runs, const py::object& solver,
                      const py::object& name, std::uint64_t seed, int threads, double spread_rate,
                      std::optional<double> time_limit, std::int64_t evaluation_limit, double width,
                      double height, const std::string& policy, double kappa,
                      const py::object& options, const Dynamic& dynamic,
                      const std::optional<std::string>& online, const py::object& progress) {
  MonteCarloOptions o;
  o.fires = fires;
  o.generator.uavs = uavs;
  o.generator.spread_rate = spread_rate;
  o.generator.width = width;
  o.generator.height = height;
  o.runs = runs;
  o.seed = seed;
  o.threads = threads;
  o.solve = study_solve_options(time_limit, evaluation_limit, policy, kappa);
  check_montecarlo(o);
  GeneratorOptions g = o.generator;
  for (const int n : o.fires) {  // the dynamic options' limits hold for every n
    g.fires = n;
    o.dynamic = dynamic.chosen(g);
  }
  if (online) o.online = named_choice(mission::kReplanPolicies, *online, "online");
  SolverChoice choice;
  choose_solver(choice, solver, name);
  o.solver = choice.name;
  o.solver_options = option_map(options);
  if (auto line = progress_lines(progress))
    o.progress = [line](int done, int total) {
      line("montecarlo: " + std::to_string(done) + "/" + std::to_string(total) + " runs done");
    };
  return {o.solver, seed, run_study(o.solve.interrupt, [&] { return run_montecarlo(o); })};
}

void bind_montecarlo_records(py::module_& m) {
  py::class_<TableOneRow>(m, "TableOneRow", "The paper's Table I for one n (J in minutes)")
      .def_readonly("J0_best_min", &TableOneRow::J0_best_min)
      .def_readonly("J0_mean_min", &TableOneRow::J0_mean_min)
      .def_readonly("JN_best_min", &TableOneRow::JN_best_min)
      .def_readonly("JN_mean_min", &TableOneRow::JN_mean_min)
      .def_readonly("initial_feasible", &TableOneRow::initial_feasible)
      .def_readonly("final_feasible", &TableOneRow::final_feasible);
  py::class_<MonteCarloRow::Clairvoyant>(m, "ClairvoyantRow",
                                         "An online study's means for the clairvoyant plans")
      .def_readonly("success_rate", &MonteCarloRow::Clairvoyant::success_rate)
      .def_readonly("mean_quench_min", &MonteCarloRow::Clairvoyant::mean_quench_min)
      .def_readonly("mean_infeasible", &MonteCarloRow::Clairvoyant::mean_infeasible);
  py::class_<MonteCarloRow>(m, "MonteCarloRow", "One n of the paper's Table II: means over runs")
      .def_readonly("fires", &MonteCarloRow::fires)
      .def_readonly("uavs", &MonteCarloRow::uavs)
      .def_readonly("runs", &MonteCarloRow::runs)
      .def_readonly("success_rate", &MonteCarloRow::success_rate, "%")
      .def_readonly("mean_completion_min", &MonteCarloRow::mean_completion_min)
      .def_readonly("mean_quench_min", &MonteCarloRow::mean_quench_min)
      .def_readonly("mean_fer", &MonteCarloRow::mean_fer)
      .def_readonly("mean_infeasible", &MonteCarloRow::mean_infeasible)
      .def_readonly("table1", &MonteCarloRow::table1, "run 0's populations, when reported")
      .def_readonly("clairvoyant", &MonteCarloRow::clairvoyant, "online studies")
      .def("__repr__", [](const MonteCarloRow& r) {
        return "MonteCarloRow(fires=" + std::to_string(r.fires) +
               ", runs=" + std::to_string(r.runs) +
               ", success_rate=" + short_number(r.success_rate) +
               ", mean_quench_min=" + short_number(r.mean_quench_min) + ")";
      });
  py::class_<MonteCarloRun>(m, "MonteCarloRun", "One run of the study, with its seeds")
      .def_readonly("fires", &MonteCarloRun::fires)
      .def_readonly("run", &MonteCarloRun::run)
      .def_readonly("layout_seed", &MonteCarloRun::layout_seed)
      .def_readonly("scenario_seed", &MonteCarloRun::scenario_seed)
      .def_readonly("solver_seed", &MonteCarloRun::solver_seed)
      .def_readonly("metrics", &MonteCarloRun::metrics)
      .def_readonly("report", &MonteCarloRun::report)
      .def_readonly("clairvoyant", &MonteCarloRun::clairvoyant)
      .def("__repr__", [](const MonteCarloRun& r) {
        return "MonteCarloRun(fires=" + std::to_string(r.fires) + ", run=" + std::to_string(r.run) +
               ", J=" + short_number(r.metrics.J) + ")";
      });
}

void bind_montecarlo_class(py::module_& m) {
  py::class_<MonteCarlo>(m, "MonteCarlo", "A Monte-Carlo study: Table II rows and every run")
      .def_readonly("solver", &MonteCarlo::solver)
      .def_readonly("seed", &MonteCarlo::seed)
      .def_property_readonly("rows", [](const MonteCarlo& x) { return x.result.rows; })
      .def_property_readonly("runs", [](const MonteCarlo& x) { return x.result.runs; })
      .def_property_readonly(
          "layouts",
          [](const MonteCarlo& x) {
            std::vector<Scenario> out;
            for (const ScenarioSpec& s : x.result.layouts) out.emplace_back(s);
            return out;
          },
          "The fixed fire locations per n")
      .def(
          "to_dict",
          [](const MonteCarlo& x) {
            return from_json(io::montecarlo_to_json(x.result, x.solver, x.seed));
          },
          "What `garst montecarlo --json` writes")
      .def(
          "to_csv", [](const MonteCarlo& x) { return io::montecarlo_to_csv(x.result); },
          "What `garst montecarlo --csv` writes")
      .def("__repr__", [](const MonteCarlo& x) {
        return "MonteCarlo(solver=" + show_json(x.solver) + ", seed=" + std::to_string(x.seed) +
               ", runs=" + std::to_string(x.result.runs.size()) + ")";
      });
}

}  // namespace

void bind_study(py::module_& m) {
  bind_montecarlo_records(m);
  bind_montecarlo_class(m);
  py::class_<Dynamic>(m, "_Dynamic")
      .def(py::init<>())
      .def_readwrite("flag", &Dynamic::flag)
      .def_readwrite("late_fires", &Dynamic::late_fires)
      .def_readwrite("uav_losses", &Dynamic::uav_losses)
      .def_readwrite("appear_window", &Dynamic::appear_window)
      .def_readwrite("spot_distance", &Dynamic::spot_distance)
      .def_readwrite("loss_window", &Dynamic::loss_window);
  m.def("_montecarlo", &montecarlo, py::kw_only(), py::arg("fires"), py::arg("uavs"),
        py::arg("runs"), py::arg("solver"), py::arg("name"), py::arg("seed"), py::arg("threads"),
        py::arg("spread_rate"), py::arg("time_limit"), py::arg("evaluation_limit"),
        py::arg("width"), py::arg("height"), py::arg("policy"), py::arg("kappa"),
        py::arg("options"), py::arg("dynamic"), py::arg("online"), py::arg("progress"),
        "run_montecarlo (see garst.montecarlo)");
}

}  // namespace garst::python
