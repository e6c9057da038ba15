// Solvers from Python: every solver of the registry by name with its own options (the names and
// meanings of `--option NAME=VALUE`), run with the GIL released, scored by the one evaluator.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/schedule/certificate.hpp"
#include "garst/solvers/bound.hpp"
#include "garst/solvers/budget.hpp"
#include "garst/solvers/solver.hpp"
#include "garst/util/error.hpp"
#include "garst/util/json_text.hpp"
#include "interrupt.hpp"
#include "schedule.hpp"

namespace garst::python {

namespace {

// A solve as Python sees it: the solution file's content, typed.
struct Result {
  std::string solver;
  std::uint64_t seed = 0;
  double runtime_s = 0;
  Routes routes;
  Evaluation evaluation;
  std::vector<GenerationRecord> history;
  SolveReport report;
  PlanCertificate certificate;  // the plan's lower bound and gap (docs/bound.md)
  io::SolveTiming timing;       // setup_s: before the solver started (the bound)
  py::object scenario;          // the Scenario solved, kept for to_dict() and save()
};

// The file `garst solve -o` writes (src/cli/cmd_solve.cpp), its timing section included.
nlohmann::json solution_json(const Result& r) {
  const Scenario& s = r.scenario.cast<const Scenario&>();
  return io::solution_to_json({r.solver, r.seed, r.runtime_s, &s, &r.routes, &r.history, &r.report,
                               &r.evaluation, &r.certificate, &r.timing});
}

std::string result_repr(const Result& r) {
  const Metrics& m = r.evaluation.metrics;
  std::string out = "Result(solver=" + show_json(r.solver) + ", seed=" + std::to_string(r.seed) +
                    ", success=" + (m.success ? "True" : "False") +
                    ", infeasible=" + std::to_string(m.infeasible) +
                    ", total_quench_time_s=" + short_number(m.total_quench_time_s) +
                    ", J=" + short_number(m.J) + ", runtime_s=" + short_number(r.runtime_s);
  if (r.report.stopped_by_time_limit) out += ", stopped_by_time_limit=True";
  return out + ")";
}

// The ranges of `garst solve`'s options (src/cli/cmd_solve.cpp), as InputError.
SolveOptions solve_options(std::optional<double> time_limit, int threads,
                           std::int64_t evaluation_limit, const EvaluationOptions& evaluation) {
  SolveOptions o;
  if (time_limit) o.time_limit_s = checked_number("time_limit", *time_limit, options::kTimeLimit);
  o.threads = checked_integer("threads", threads, options::kThreads);
  o.evaluation_limit =
      checked_integer("evaluation_limit", evaluation_limit, options::kEvaluationLimit);
  o.evaluation = evaluation;
  return o;
}

// The routes' evaluation and certificate, scored as `garst solve` scores them: the route bound
// gets what is left of `time_limit_s` since `start` (docs/bound.md#budget).
void score(Result& r, const py::object& scenario_object, const PlanBound& bound,
           const EvaluationOptions& evaluation, double time_limit_s,
           std::chrono::steady_clock::time_point start, const std::atomic<bool>* interrupt) {
  const Scenario& scenario = scenario_object.cast<const Scenario&>();
  r.evaluation = evaluate(scenario, r.routes, evaluation);
  RouteBoundLimits limits;
  limits.time_limit_s = route_bound_time_s(
      scenario, time_limit_s,
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), r.runtime_s);
  limits.interrupt = interrupt;
  r.certificate =
      certify_plan(scenario, bound, r.routes, r.evaluation.objective(), r.evaluation.crews, limits);
  r.scenario = scenario_object;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A solver written in Python, f(scenario, seed) -> routes, as the studies take it: called on
// this thread, with the GIL, so that what it raises comes back as itself. It is given the seed a
// study's run would give it (the first child seed of Rng(seed)); its routes are checked like a
// solution file's and scored, bound and all, as a registry solver's are.
Result solve_in_python(const py::object& scenario_object, const py::object& function,
                       std::uint64_t seed, const py::object& options,
                       const py::object& initial_routes, const EvaluationOptions& evaluation,
                       std::chrono::steady_clock::time_point start) {
  if (!PyCallable_Check(function.ptr()))
    throw py::type_error("solver must be a registry name or a callable f(scenario, seed)");
  const std::string name = py::str(py::getattr(function, "__name__", py::str("python")));
  if (!options.is_none() || !initial_routes.is_none())
    throw InputError("solver " + name +
                     ": options and initial_routes are for the registry's solvers");
  const Scenario& scenario = scenario_object.cast<const Scenario&>();
  Result r;
  r.solver = name;
  r.seed = seed;
  const PlanBound bound = plan_lower_bound(scenario);
  r.timing.setup_s = seconds_since(start);
  const auto t0 = std::chrono::steady_clock::now();
  const py::object routes = function(scenario_object, Rng(seed).child_seed());
  r.runtime_s = seconds_since(t0);
  r.routes = routes_from_python(routes, scenario, "solver " + name);
  score(r, scenario_object, bound, evaluation, INFINITY, start, nullptr);
  return r;
}

Result solve(const py::object& scenario_given, const py::object& solver_given, std::uint64_t seed,
             std::optional<double> time_limit, int threads, const py::object& options,
             const py::object& initial_routes, std::int64_t evaluation_limit,
             const std::string& policy, double kappa, const py::object& progress) {
  const auto start = std::chrono::steady_clock::now();
  const py::object scenario_object = as_scenario(scenario_given);
  if (!py::isinstance<py::str>(solver_given)) {
    (void)solve_options(time_limit, threads, evaluation_limit, {});  // their ranges, checked
    return solve_in_python(scenario_object, solver_given, seed, options, initial_routes,
                           evaluation_options(policy, kappa), start);
  }
  const Scenario& scenario = scenario_object.cast<const Scenario&>();
  const std::unique_ptr<Solver> solver =
      make_solver(solver_given.cast<std::string>(), option_map(options));
  // None: `garst solve`'s default budget (docs/solvers.md#default-budget); math.inf: no limit.
  const bool unlimited = time_limit && std::isinf(*time_limit) && *time_limit > 0;
  SolveOptions o = solve_options(unlimited ? std::nullopt : time_limit, threads, evaluation_limit,
                                 evaluation_options(policy, kappa));
  Result r;
  if (!time_limit)
    if (const std::optional<double> budget = default_budget_s(*solver, scenario, o)) {
      o.time_limit_s = *budget;
      r.timing.time_limit_default = true;
    }
  if (!initial_routes.is_none())
    o.initial_routes = routes_from_python(initial_routes, scenario, "initial_routes");
  o.progress = progress_lines(progress);
  std::atomic<bool> stop{false};
  o.interrupt = &stop;
  // As `garst solve` does: the bound first, so that progress lines give the plan's gap, and the
  // time limit covers the whole call.
  const PlanBound bound = plan_lower_bound(scenario);
  o.bound = &bound;
  if (std::isfinite(o.time_limit_s)) r.timing.time_limit_s = o.time_limit_s;
  r.timing.setup_s = seconds_since(start);
  const double time_limit_s = o.time_limit_s;
  o.time_limit_s = solver_time_limit_s(time_limit_s, r.timing.setup_s);

  r.solver = solver->name();
  r.seed = seed;
  SolveResult solved;
  run_interruptible(
      [&] {
        Rng rng(seed);
        const auto t0 = std::chrono::steady_clock::now();
        solved = solver->solve(scenario, rng, o);
        r.runtime_s = seconds_since(t0);
      },
      stop);
  r.routes = std::move(solved.routes);
  r.history = std::move(solved.history);
  r.report = std::move(solved.report);
  score(r, scenario_object, bound, o.evaluation, time_limit_s, start, &stop);
  return r;
}

void bind_report(py::module_& m) {
  auto record =
      py::class_<GenerationRecord>(m, "GenerationRecord", "One generation of a population solver")
          .def_readonly("generation", &GenerationRecord::generation)
          .def_readonly("best_J", &GenerationRecord::best_J)
          .def_readonly("mean_J", &GenerationRecord::mean_J)
          .def_readonly("feasible", &GenerationRecord::feasible)
          .def_readonly("population", &GenerationRecord::population)
          .def("__repr__", [](const GenerationRecord& g) {
            return "GenerationRecord(generation=" + std::to_string(g.generation) +
                   ", best_J=" + short_number(g.best_J) + ", mean_J=" + short_number(g.mean_J) +
                   ")";
          });
  add_value_semantics<GenerationRecord>(
      record,
      [](const GenerationRecord& g) {
        return py::make_tuple(g.generation, g.best_J, g.mean_J, g.feasible, g.population);
      },
      [](const py::tuple& t) {
        return GenerationRecord{t[0].cast<int>(), t[1].cast<double>(), t[2].cast<double>(),
                                t[3].cast<int>(), t[4].cast<int>()};
      });
  auto report =
      py::class_<SolveReport>(m, "SolveReport", "What the solver reports beside the plan")
          .def_readonly("stopped_by_time_limit", &SolveReport::stopped_by_time_limit)
          .def_readonly("stopped_by_evaluation_limit", &SolveReport::stopped_by_evaluation_limit)
          .def_readonly("interrupted", &SolveReport::interrupted,
                        "Ctrl-C cut the run (best so far)")
          .def_readonly("proven_optimal", &SolveReport::proven_optimal)
          .def_readonly("iterations", &SolveReport::iterations)
          .def_readonly("evaluations", &SolveReport::evaluations)
          .def_readonly("initial_population", &SolveReport::initial_population)
          .def_readonly("final_population", &SolveReport::final_population)
          .def_property_readonly("extra", [](const SolveReport& r) { return from_json(r.extra); })
          .def("to_dict", [](const SolveReport& r) { return from_json(io::report_to_json(r)); })
          .def("__repr__", [](const SolveReport& r) {
            return "SolveReport(" + io::report_to_json(r).dump() + ")";
          });
  add_value_semantics<SolveReport>(
      report,
      [](const SolveReport& r) {
        return py::make_tuple(r.stopped_by_time_limit, r.proven_optimal, r.iterations,
                              r.evaluations, r.initial_population, r.final_population,
                              r.extra.dump(), r.stopped_by_evaluation_limit, r.interrupted);
      },
      [](const py::tuple& t) {
        SolveReport r;
        r.stopped_by_time_limit = t[0].cast<bool>();
        r.proven_optimal = t[1].cast<std::optional<bool>>();
        r.iterations = t[2].cast<std::optional<std::int64_t>>();
        r.evaluations = t[3].cast<std::optional<std::int64_t>>();
        r.initial_population = t[4].cast<std::optional<GenerationRecord>>();
        r.final_population = t[5].cast<std::optional<GenerationRecord>>();
        r.extra = nlohmann::json::parse(t[6].cast<std::string>());
        r.stopped_by_evaluation_limit = t[7].cast<bool>();
        r.interrupted = t[8].cast<bool>();
        return r;
      });
}

void bind_certificate(py::module_& m) {
  auto certificate =
      py::class_<PlanCertificate>(m, "PlanCertificate",
                                  "A plan's lower bounds and its gap to them (docs/bound.md)")
          .def_readonly("unserved_at_least", &PlanCertificate::unserved_at_least)
          .def_readonly("quench_time_s_at_least", &PlanCertificate::quench_time_s_at_least)
          .def_readonly("gap", &PlanCertificate::gap)
          .def_readonly("method", &PlanCertificate::method)
          .def("__repr__", [](const PlanCertificate& c) {
            return "PlanCertificate(unserved_at_least=" + std::to_string(c.unserved_at_least) +
                   ", quench_time_s_at_least=" + short_number(c.quench_time_s_at_least) +
                   ", gap=" + short_number(c.gap) + ", method=" + show_json(c.method) + ")";
          });
  add_value_semantics<PlanCertificate>(
      certificate,
      [](const PlanCertificate& c) {
        return py::make_tuple(c.unserved_at_least, c.quench_time_s_at_least, c.gap, c.method);
      },
      [](const py::tuple& t) {
        return PlanCertificate{t[0].cast<int>(), t[1].cast<double>(), t[2].cast<double>(),
                               t[3].cast<std::string>()};
      });
}

void bind_result(py::module_& m) {
  auto result =
      py::class_<Result>(m, "Result",
                         "A solve: the routes, their evaluation and the solver's report")
          .def_readonly("solver", &Result::solver)
          .def_readonly("seed", &Result::seed)
          .def_readonly("runtime_s", &Result::runtime_s, "the solver's wall-clock time, s")
          .def_property_readonly(
              "routes",
              [](const Result& r) {
                // Stops as {"stop": "ID"}, as in solution files (docs/formats.md#stops).
                return from_json(io::routes_to_json(r.scenario.cast<const Scenario&>(), r.routes));
              },
              "one list per UAV: fire indices, and stops {'stop': ID} where the scenario has "
              "refill points")
          .def_readonly("evaluation", &Result::evaluation)
          .def_property_readonly("metrics", [](const Result& r) { return r.evaluation.metrics; })
          .def_property_readonly("schedule",
                                 [](const Result& r) { return Schedule{r.evaluation.schedule}; })
          .def_readonly("history", &Result::history,
                        "population solvers: one record per generation")
          .def_readonly("report", &Result::report)
          .def_readonly("scenario", &Result::scenario)
          .def_readonly("certificate", &Result::certificate,
                        "lower bounds no plan beats, and this plan's gap to them (docs/bound.md)")
          .def_property_readonly(
              "bound", [](const Result& r) { return r.certificate.quench_time_s_at_least; },
              "no plan serving as many fires quenches in less, s "
              "(certificate.quench_time_s_at_least)")
          .def_property_readonly(
              "gap", [](const Result& r) { return r.certificate.gap; },
              "(plan quench − bound) / plan quench: 0 is proven optimal (certificate.gap)")
          .def_property_readonly(
              "timing",
              [](const Result& r) { return from_json(io::timing_to_json(r.timing, r.runtime_s)); },
              "setup_s, solve_s, time_limit_s as the solution file has them")
          .def(
              "to_dict", [](const Result& r) { return from_json(solution_json(r)); },
              "The solution file's document (docs/formats.md#solution)")
          .def(
              "save",
              [](const Result& r, const std::string& path) {
                io::write_file_atomic(path, solution_json(r).dump(2) + "\n");
              },
              py::arg("path"), "Write the solution file `garst solve -o` writes")
          .def("__repr__", &result_repr);
  add_value_semantics<Result>(
      result,
      [](const Result& r) {
        return py::make_tuple(r.solver, r.seed, r.runtime_s, r.routes, r.evaluation, r.history,
                              r.report, r.certificate, r.timing.setup_s, r.timing.time_limit_s,
                              r.timing.time_limit_default, r.scenario);
      },
      [](const py::tuple& t) {
        Result r;
        r.solver = t[0].cast<std::string>();
        r.seed = t[1].cast<std::uint64_t>();
        r.runtime_s = t[2].cast<double>();
        r.routes = t[3].cast<Routes>();
        r.evaluation = t[4].cast<Evaluation>();
        r.history = t[5].cast<std::vector<GenerationRecord>>();
        r.report = t[6].cast<SolveReport>();
        r.certificate = t[7].cast<PlanCertificate>();
        r.timing = {t[8].cast<double>(), t[9].cast<std::optional<double>>(), t[10].cast<bool>()};
        r.scenario = t[11];
        return r;
      });
}

void bind_catalogue(py::module_& m) {
  py::class_<OptionInfo>(m, "OptionInfo", "One solver option, as `garst solvers` lists it")
      .def_readonly("name", &OptionInfo::name)
      .def_readonly("type", &OptionInfo::type, "integer, number or boolean")
      .def_readonly("min", &OptionInfo::min)
      .def_readonly("max", &OptionInfo::max)
      .def_readonly("default", &OptionInfo::default_value, "as JSON text, or words")
      .def_readonly("help", &OptionInfo::help)
      .def("__repr__", [](const OptionInfo& o) {
        return "OptionInfo(name=" + show_json(o.name) + ", type=" + show_json(o.type) +
               ", default=" + show_json(o.default_value) + ")";
      });
  py::class_<SolverInfo>(m, "SolverInfo", "A solver of the registry and its options")
      .def_readonly("name", &SolverInfo::name)
      .def_readonly("summary", &SolverInfo::summary)
      .def_readonly("options", &SolverInfo::options)
      .def("__repr__", [](const SolverInfo& s) {
        return "SolverInfo(name=" + show_json(s.name) + ", " + std::to_string(s.options.size()) +
               " options)";
      });
  m.def("solvers", &solver_catalogue, "Every solver `garst solve --solver` knows, with options");
}

}  // namespace

OptionMap option_map(py::handle options) {
  OptionMap out;
  if (options.is_none()) return out;
  if (!py::isinstance<py::dict>(options))
    throw py::type_error("options must be a dict of option names to values");
  for (const auto& [name, value] : options.cast<py::dict>())
    out[py::str(name).cast<std::string>()] = to_json(value);
  return out;
}

void bind_solve(py::module_& m) {
  bind_report(m);
  bind_certificate(m);
  bind_result(m);
  bind_catalogue(m);
  m.def("solve", &solve, py::arg("scenario"), py::kw_only(), py::arg("solver") = "memetic",
        py::arg("seed") = 1, py::arg("time_limit") = py::none(), py::arg("threads") = 1,
        py::arg("options") = py::none(), py::arg("initial_routes") = py::none(),
        py::arg("evaluation_limit") = 0, py::arg("policy") = "skip",
        py::arg("kappa") = EvaluationOptions{}.kappa, py::arg("progress") = false,
        "Plan routes with a solver of the registry, as `garst solve` does: the same scenario, "
        "solver, seed and options give the same routes; or with a Python solver "
        "f(scenario, seed) -> routes, called once, whose exceptions come back as themselves. "
        "scenario: a Scenario, a dict in the file's format, or a path (str or os.PathLike). "
        "`options` are the solver's own "
        "(`garst solvers`), e.g. {\"generations\": 50}. time_limit: seconds; None = the "
        "default budget of `garst solve` (60 s, n/20 s past 1200 fires; none for exact or "
        "with an evaluation_limit); math.inf = no limit. The GIL is released while it runs; "
        "Ctrl-C raises KeyboardInterrupt within a fraction of a second.");
}

}  // namespace garst::python
