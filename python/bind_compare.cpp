// `compare_study` and `calibrate` from Python: the study code of `garst compare` and
// `garst calibrate` (src/study), with their seeds, their loops and their JSON and CSV
// (io/study_io.hpp); Python solvers run in them beside the built-in ones as in montecarlo
// (study.hpp, docs/python.md#comparisons-and-calibration).
#include <algorithm>
#include <list>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "garst/io/study_io.hpp"
#include "garst/study/calibration.hpp"
#include "garst/study/compare.hpp"
#include "garst/util/error.hpp"
#include "garst/util/json_text.hpp"
#include "study.hpp"

namespace garst::python {

namespace {

// (solver, name) pairs from Python: a registry name (name None) or a callable reported under
// `name` (None: its __name__), in the order the study runs them.
using SolverList = std::vector<std::pair<py::object, py::object>>;

// The study's solvers; the Python ones stay registered while `choices` lives.
std::vector<std::string> choose_solvers(std::list<SolverChoice>& choices,
                                        const SolverList& solvers) {
  std::vector<std::string> names;
  for (const auto& [solver, name] : solvers) {
    choose_solver(choices.emplace_back(), solver, name);
    names.push_back(choices.back().name);
  }
  if (names.empty()) throw InputError("solvers must name at least one solver");
  return names;
}

// {solver: {option: value}}, as --option SOLVER.NAME=VALUE; like the command line, options
// for a solver that does not run are refused rather than ignored.
std::map<std::string, OptionMap> options_by_solver(const py::object& options,
                                                   const std::vector<std::string>& solvers) {
  std::map<std::string, OptionMap> out;
  if (options.is_none()) return out;
  for (const auto& [key, values] : options.cast<py::dict>()) {
    const auto solver = py::str(key).cast<std::string>();
    if (std::find(solvers.begin(), solvers.end(), solver) == solvers.end())
      throw InputError("options are given for solver " + show_json(solver) +
                       ", which does not run here");
    out[solver] = option_map(values);
  }
  return out;
}

// (name, Scenario) pairs as the given instances, reported under their names.
std::vector<NamedScenario> named_scenarios(
    const std::vector<std::pair<std::string, py::object>>& given) {
  std::vector<NamedScenario> out;
  for (const auto& [name, scenario] : given) {
    if (!py::isinstance<Scenario>(scenario))
      throw py::type_error("scenarios must be garst.Scenario objects (" + name + " is not)");
    out.push_back({name, scenario.cast<const Scenario&>().spec()});
  }
  return out;
}

struct CompareStudy {
  CompareResult result;
};

// The ranges of `garst compare`'s flags (src/cli/cmd_compare.cpp).
void check_compare(const CompareOptions& o) {
  checked_integer("fires", o.generator.fires, options::kFires);
  check_generator(o.generator);
  checked_integer("instances", o.instances, options::kInstances);
  checked_integer("threads", o.solve.threads, options::kThreads);
}

CompareStudy compare_study(const SolverList& solvers,
                           const std::vector<std::pair<std::string, py::object>>& scenarios,
                           int instances, int fires, int uavs, std::uint64_t seed,
                           double spread_rate, double width, double height,
                           std::optional<double> time_limit, std::int64_t evaluation_limit,
                           int threads, const std::string& policy, double kappa,
                           const py::object& options, const Dynamic& dynamic,
                           const std::optional<std::string>& online, const py::object& progress) {
  CompareOptions o;
  o.generator.fires = fires;
  o.generator.uavs = uavs;
  o.generator.spread_rate = spread_rate;
  o.generator.width = width;
  o.generator.height = height;
  o.instances = instances;
  o.seed = seed;
  o.solve = study_solve_options(time_limit, evaluation_limit, policy, kappa);
  o.solve.threads = threads;
  check_compare(o);
  o.dynamic = dynamic.chosen(o.generator);
  if (online) o.online = named_choice(mission::kReplanPolicies, *online, "online");
  o.scenarios = named_scenarios(scenarios);
  std::list<SolverChoice> choices;
  o.solvers = choose_solvers(choices, solvers);
  o.solver_options = options_by_solver(options, o.solvers);
  o.progress = progress_lines(progress);
  return {run_study(o.solve.interrupt, [&] { return run_comparison(o); })};
}

struct Calibration {
  CalibrationResult result;
};

// The ranges of `garst calibrate`'s flags (src/cli/cmd_calibrate.cpp).
void check_calibration(const CalibrationOptions& o) {
  for (const int n : o.study.fires) checked_integer("fires", n, options::kFires);
  check_paper_rows(o.study.fires, "fires");
  checked_integer("uavs", o.study.generator.uavs, options::kUavs);
  checked_integer("runs", o.study.runs, options::kRuns);
  checked_integer("threads", o.study.threads, options::kThreads);
}

Calibration calibrate(double from, double to, double step, const std::vector<std::uint64_t>& seeds,
                      const std::vector<int>& fires, int uavs, int runs, const py::object& solver,
                      const py::object& name, int threads, const std::string& policy, double kappa,
                      const py::object& progress) {
  CalibrationOptions o;
  o.seeds = seeds;
  o.study.fires = fires;
  o.study.generator.uavs = uavs;
  o.study.runs = runs;
  o.study.threads = threads;
  o.study.solve.evaluation = evaluation_options(policy, kappa);
  check_calibration(o);
  o.spread_rates = spread_rate_grid(checked_number("from_", from, options::kSpreadRate),
                                    checked_number("to", to, options::kSpreadRate),
                                    checked_number("step", step, options::kSpreadRate));
  SolverChoice choice;
  choose_solver(choice, solver, name);
  o.study.solver = choice.name;
  if (auto line = progress_lines(progress))
    o.progress = [line](int done, int total) {
      line("calibrate: " + std::to_string(done) + "/" + std::to_string(total) + " runs done");
    };
  return {run_study(o.study.solve.interrupt, [&] { return calibrate_spread_rate(o); })};
}

void bind_compare_records(py::module_& m) {
  py::class_<CompareRow::Clairvoyant>(m, "CompareClairvoyantRow",
                                      "An online study's figures for the clairvoyant plans")
      .def_readonly("successes", &CompareRow::Clairvoyant::successes)
      .def_readonly("mean_infeasible", &CompareRow::Clairvoyant::mean_infeasible)
      .def_readonly("mean_quench_s", &CompareRow::Clairvoyant::mean_quench_s);
  py::class_<CompareRow>(m, "CompareRow", "One solver over every instance (gaps in %)")
      .def_readonly("solver", &CompareRow::solver)
      .def_readonly("ran", &CompareRow::ran)
      .def_readonly("successes", &CompareRow::successes)
      .def_readonly("mean_infeasible", &CompareRow::mean_infeasible)
      .def_readonly("mean_quench_s", &CompareRow::mean_quench_s)
      .def_readonly("gap_defined", &CompareRow::gap_defined,
                    "instances where the run matched the best infeasible count")
      .def_readonly("mean_gap_pct", &CompareRow::mean_gap_pct, "over those")
      .def_readonly("best_hits", &CompareRow::best_hits)
      .def_readonly("median_runtime_s", &CompareRow::median_runtime_s)
      .def_readonly("median_cpu_s", &CompareRow::median_cpu_s)
      .def_readonly("clairvoyant", &CompareRow::clairvoyant, "online studies")
      .def("__repr__", [](const CompareRow& r) {
        return "CompareRow(solver=" + show_json(r.solver) +
               ", successes=" + std::to_string(r.successes) + "/" + std::to_string(r.ran) +
               ", mean_gap_pct=" + short_number(r.mean_gap_pct) + ")";
      });
  py::class_<CompareRun>(m, "CompareRun", "One solver on one instance")
      .def_readonly("instance", &CompareRun::instance)
      .def_readonly("solver", &CompareRun::solver)
      .def_readonly("seed", &CompareRun::seed)
      .def_readonly("ran", &CompareRun::ran, "false when the solver refused the instance")
      .def_readonly("refusal", &CompareRun::refusal)
      .def_readonly("metrics", &CompareRun::metrics)
      .def_readonly("clairvoyant", &CompareRun::clairvoyant, "online runs")
      .def_readonly("runtime_s", &CompareRun::runtime_s)
      .def_readonly("cpu_s", &CompareRun::cpu_s)
      .def_readonly("routes", &CompareRun::routes)
      .def_readonly("report", &CompareRun::report)
      .def("__repr__", [](const CompareRun& r) {
        return "CompareRun(instance=" + std::to_string(r.instance) +
               ", solver=" + show_json(r.solver) + ", J=" + short_number(r.metrics.J) + ")";
      });
}

void bind_compare_class(py::module_& m) {
  py::class_<CompareStudy>(m, "CompareStudy", "A comparison: a row per solver and every run")
      .def_property_readonly("instance_names",
                             [](const CompareStudy& x) { return x.result.instance_names; })
      .def_property_readonly(
          "best_known",
          [](const CompareStudy& x) {
            std::vector<std::pair<int, double>> out;
            for (const Objective& b : x.result.best_known)
              out.emplace_back(b.infeasible, b.total_quench);
            return out;
          },
          "Per instance: (infeasible, total quench time in s) of the best run")
      .def_property_readonly("best_proven",
                             [](const CompareStudy& x) { return x.result.best_proven; })
      .def_property_readonly("rows", [](const CompareStudy& x) { return x.result.rows; })
      .def_property_readonly("runs", [](const CompareStudy& x) { return x.result.runs; })
      .def(
          "to_dict", [](const CompareStudy& x) { return from_json(io::compare_to_json(x.result)); },
          "What `garst compare --json` writes")
      .def(
          "to_csv", [](const CompareStudy& x) { return io::compare_to_csv(x.result); },
          "What `garst compare --csv` writes")
      .def("__repr__", [](const CompareStudy& x) {
        return "CompareStudy(instances=" + std::to_string(x.result.instance_names.size()) +
               ", runs=" + std::to_string(x.result.runs.size()) + ")";
      });
}

void bind_calibration(py::module_& m) {
  py::class_<CalibrationPoint>(m, "CalibrationPoint", "One spread rate: pooled rows and score")
      .def_readonly("spread_rate", &CalibrationPoint::spread_rate, "m/s")
      .def_readonly("rows", &CalibrationPoint::rows, "Table II pooled over the seeds")
      .def_readonly("score", &CalibrationPoint::score, "sum of squared log-ratios to the paper")
      .def("__repr__", [](const CalibrationPoint& p) {
        return "CalibrationPoint(spread_rate=" + short_number(p.spread_rate) +
               ", score=" + short_number(p.score) + ")";
      });
  py::class_<Calibration>(m, "Calibration", "A sweep of the spread rate against Table II")
      .def_property_readonly("points", [](const Calibration& x) { return x.result.points; })
      .def_property_readonly(
          "best", [](const Calibration& x) { return x.result.points[x.result.best]; },
          "The point of the lowest score (the first one on ties)")
      .def(
          "to_dict",
          [](const Calibration& x) { return from_json(io::calibration_to_json(x.result)); },
          "What `garst calibrate --json` writes")
      .def("__repr__", [](const Calibration& x) {
        return "Calibration(points=" + std::to_string(x.result.points.size()) +
               ", best_spread_rate=" + short_number(x.result.points[x.result.best].spread_rate) +
               ")";
      });
}

}  // namespace

void bind_compare(py::module_& m) {
  bind_compare_records(m);
  bind_compare_class(m);
  bind_calibration(m);
  m.def("_compare_study", &compare_study, py::kw_only(), py::arg("solvers"), py::arg("scenarios"),
        py::arg("instances"), py::arg("fires"), py::arg("uavs"), py::arg("seed"),
        py::arg("spread_rate"), py::arg("width"), py::arg("height"), py::arg("time_limit"),
        py::arg("evaluation_limit"), py::arg("threads"), py::arg("policy"), py::arg("kappa"),
        py::arg("options"), py::arg("dynamic"), py::arg("online"), py::arg("progress"),
        "run_comparison (see garst.compare_study)");
  m.def("_calibrate", &calibrate, py::kw_only(), py::arg("from_"), py::arg("to"), py::arg("step"),
        py::arg("seeds"), py::arg("fires"), py::arg("uavs"), py::arg("runs"), py::arg("solver"),
        py::arg("name"), py::arg("threads"), py::arg("policy"), py::arg("kappa"),
        py::arg("progress"), "calibrate_spread_rate (see garst.calibrate)");
}

}  // namespace garst::python
