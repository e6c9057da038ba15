// Missions that change while they run, from Python (docs/dynamic.md): `simulate` and `replan`
// with the options of `garst simulate` and `garst replan`, their results typed, and the files
// those commands write written by the same writers (io::mission_to_json, state_to_json,
// replan_to_json).
#include <atomic>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "garst/io/mission_io.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/mission/simulator.hpp"
#include "garst/solvers/solver.hpp"
#include "garst/util/error.hpp"
#include "garst/util/json_text.hpp"
#include "interrupt.hpp"
#include "schedule.hpp"

namespace garst::python {

namespace {

using nlohmann::json;

// A mission run by `simulate`: what `garst simulate -o` writes, typed.
struct Mission {
  std::string solver, replan;
  std::uint64_t seed = 0;
  mission::MissionResult result;
  py::object scenario;  // the Scenario run, kept for to_dict() and save()

  json to_json() const {
    return io::mission_to_json({solver, replan, seed, &scenario.cast<const Scenario&>(), &result});
  }
};

// A mission state: the file `garst simulate --state` writes and `garst replan` reads.
struct State {
  io::StateFile file;
  json to_json() const { return io::state_to_json(file.scenario, file.state); }
};

// The plan `replan` makes from a state: what `garst replan -o` writes, typed.
struct Plan {
  std::string solver;
  std::uint64_t seed = 0;
  ScenarioSpec mission;  // the state's scenario (ids of the mission's UAVs and fires)
  mission::ReplanResult result;
  json to_json() const { return io::replan_to_json(mission, result, solver, seed); }
};

// The options simulate and replan share, with the ranges of `garst simulate`'s flags
// (src/cli/cmd_simulate.cpp); the solver and its options refused now, as the CLI does.
mission::SimulateOptions plan_options(const std::string& solver, const py::object& options,
                                      std::optional<double> replan_time_limit,
                                      std::optional<std::int64_t> replan_evaluations, int threads,
                                      double kappa, const py::object& progress) {
  mission::SimulateOptions o;
  o.solver = solver;
  o.solver_options = option_map(options);
  make_solver(o.solver, o.solver_options);
  if (replan_time_limit)
    o.plan.time_limit_s =
        checked_number("replan_time_limit", *replan_time_limit, options::kTimeLimit);
  if (replan_evaluations)
    o.plan.evaluation_limit =
        checked_integer("replan_evaluations", *replan_evaluations, options::kReplanEvaluations);
  o.plan.threads = checked_integer("threads", threads, options::kThreads);
  o.plan.evaluation.kappa = checked_number("kappa", kappa, options::kKappa);
  o.progress = progress_lines(progress);
  return o;
}

Mission simulate(const py::object& scenario_object, const std::string& replan,
                 const std::string& solver, std::uint64_t seed,
                 std::optional<double> replan_time_limit,
                 std::optional<std::int64_t> replan_evaluations, int threads, double kappa,
                 const py::object& options, bool clairvoyant, std::optional<double> state_at,
                 const py::object& progress) {
  const Scenario& scenario = scenario_object.cast<const Scenario&>();
  mission::SimulateOptions o = plan_options(solver, options, replan_time_limit, replan_evaluations,
                                            threads, kappa, progress);
  o.replan = named_choice(mission::kReplanPolicies, replan, "replan");
  o.clairvoyant = clairvoyant;
  if (state_at) o.snapshot_at_s = checked_number("state_at", *state_at, options::kStateAt);
  std::atomic<bool> stop{false};
  o.plan.interrupt = &stop;
  Mission m{o.solver, mission::policy_name(o.replan), seed, {}, scenario_object};
  run_interruptible(
      [&] {
        Rng rng(seed);
        m.result = mission::simulate(scenario, rng, o);
      },
      stop);
  return m;
}

// A state from a State, a path, or a dict in the state file's format.
State state_from_python(const py::handle& state) {
  if (py::isinstance<State>(state)) return state.cast<State>();
  if (py::isinstance<py::dict>(state)) return {io::parse_state(to_json(state), "state")};
  const py::object path = py::module_::import("os").attr("fspath")(state);
  return {io::read_state_file(path.cast<std::string>())};
}

Plan replan(const py::handle& state_or_path, const std::string& solver, std::uint64_t seed,
            std::optional<double> replan_time_limit, std::optional<std::int64_t> replan_evaluations,
            int threads, double kappa, const py::object& options, const py::object& progress) {
  const State state = state_from_python(state_or_path);
  mission::SimulateOptions o = plan_options(solver, options, replan_time_limit, replan_evaluations,
                                            threads, kappa, progress);
  std::atomic<bool> stop{false};
  o.plan.interrupt = &stop;
  std::optional<mission::ReplanResult> planned;  // no plan before the solver's
  run_interruptible(
      [&] {
        Rng rng(seed);
        planned = mission::replan(state.file.scenario, state.file.state, rng, o);
      },
      stop);
  return {o.solver, seed, state.file.scenario, std::move(*planned)};
}

// The plan's schedule in the mission's indices (the problem's are those of the state's burning
// fires and remaining UAVs), as replan_to_json writes it.
Schedule mission_schedule(const Plan& p) {
  Schedule out{p.result.evaluation.schedule};
  for (Task& t : out.tasks) {
    t.uav = p.result.problem.mission_uav[t.uav];
    t.fire = p.result.problem.mission_fire[t.fire];
  }
  return out;
}

std::string flag(bool b) { return b ? "True" : "False"; }

void bind_records(py::module_& m) {
  py::class_<mission::ExecutedTask>(m, "ExecutedTask",
                                    "A quench that started during the mission; a UAV lost "
                                    "during it leaves it unfinished (completed False)")
      .def_readonly("uav", &mission::ExecutedTask::uav)
      .def_readonly("fire", &mission::ExecutedTask::fire)
      .def_readonly("start_s", &mission::ExecutedTask::start_s)
      .def_readonly("start_area_m2", &mission::ExecutedTask::start_area_m2)
      .def_readonly("quench_s", &mission::ExecutedTask::quench_s)
      .def_readonly("end_s", &mission::ExecutedTask::end_s)
      .def_readonly("completed", &mission::ExecutedTask::completed)
      .def_readonly("tank_empty", &mission::ExecutedTask::tank_empty,
                    "the UAV's tank ran dry: it left the fire burning")
      .def("__repr__", [](const mission::ExecutedTask& t) {
        return "ExecutedTask(uav=" + std::to_string(t.uav) + ", fire=" + std::to_string(t.fire) +
               ", start_s=" + short_number(t.start_s) + ", end_s=" + short_number(t.end_s) +
               ", completed=" + flag(t.completed) + ")";
      });
  py::class_<mission::Flight>(m, "Flight",
                              "A flight leg: to its fire, or to where the UAV turned away "
                              "(diverted) or was lost")
      .def_readonly("uav", &mission::Flight::uav)
      .def_readonly("fire", &mission::Flight::fire)
      .def_readonly("depart_s", &mission::Flight::depart_s)
      .def_readonly("arrive_s", &mission::Flight::arrive_s)
      .def_readonly("origin", &mission::Flight::from, "(x, y) where the leg began, m")
      .def_readonly("to", &mission::Flight::to, "(x, y) where it ended, m")
      .def_readonly("diverted", &mission::Flight::diverted)
      .def_readonly("lost", &mission::Flight::lost)
      .def_readonly("point", &mission::Flight::point,
                    "the refill point flown to (fire is then -1), or -1")
      .def("__repr__", [](const mission::Flight& f) {
        return "Flight(uav=" + std::to_string(f.uav) + ", fire=" + std::to_string(f.fire) +
               ", depart_s=" + short_number(f.depart_s) + ", arrive_s=" + short_number(f.arrive_s) +
               ", diverted=" + flag(f.diverted) + ", lost=" + flag(f.lost) + ")";
      });
  py::class_<mission::Replan>(m, "ReplanRecord", "One plan of the mission, at an event")
      .def_readonly("t_s", &mission::Replan::t_s)
      .def_readonly("trigger", &mission::Replan::trigger, "start, fire <id> appears, uav <id> lost")
      .def_readonly("known_fires", &mission::Replan::known_fires, "fires reported so far")
      .def_readonly("planned_fires", &mission::Replan::planned_fires, "burning fires planned")
      .def_readonly("cpu_s", &mission::Replan::cpu_s, "processor time of the plan, s")
      .def_readonly("budget_cut", &mission::Replan::budget_cut)
      .def("__repr__", [](const mission::Replan& r) {
        return "ReplanRecord(t_s=" + short_number(r.t_s) + ", trigger=" + show_json(r.trigger) +
               ", planned_fires=" + std::to_string(r.planned_fires) + ")";
      });
}

void bind_state(py::module_& m) {
  py::class_<State>(m, "MissionState",
                    "A mission state (docs/dynamic.md#state-files): what `garst simulate "
                    "--state` writes and `garst replan` reads")
      .def(py::init(
               [](const py::dict& doc) { return State{io::parse_state(to_json(doc), "state")}; }),
           py::arg("doc"), "From a dict in the state file's format, checked like the file")
      .def_property_readonly("t_s", [](const State& s) { return s.file.state.t_s; })
      .def_property_readonly(
          "crews", [](const State& s) { return s.file.state.crews; },
          "Whether the mission plans crews: its quenches under way are shared and re-planned "
          "(docs/dynamic.md#crews)")
      .def_property_readonly(
          "scenario", [](const State& s) { return Scenario(s.file.scenario); },
          "What the planner knows: the mission without the losses to come")
      .def_property_readonly(
          "uavs", [](const State& s) { return from_json(s.to_json()["uavs"]); },
          "Per UAV: status (idle, flying, quenching, refilling, lost), x, y, fire, stop, until_s, "
          "tank_s, battery_s")
      .def_property_readonly(
          "fires", [](const State& s) { return from_json(s.to_json()["fires"]); },
          "Per fire: status (unknown, burning, quenching, out, escaped), area_m2")
      .def(
          "to_dict", [](const State& s) { return from_json(s.to_json()); }, "The state file")
      .def(
          "save",
          [](const State& s, const std::string& path) {
            io::write_file_atomic(path, s.to_json().dump(2) + "\n");
          },
          py::arg("path"), "Write the state file `garst simulate --state` writes")
      .def("__repr__", [](const State& s) {
        return "MissionState(t_s=" + short_number(s.file.state.t_s) +
               ", uavs=" + std::to_string(s.file.state.uavs.size()) +
               ", fires=" + std::to_string(s.file.state.fires.size()) + ")";
      });
}

void bind_mission_class(py::module_& m) {
  py::class_<Mission>(m, "Mission", "A mission run through time by `simulate`")
      .def_readonly("solver", &Mission::solver)
      .def_readonly("replan", &Mission::replan, "the re-plan policy")
      .def_readonly("seed", &Mission::seed)
      .def_readonly("scenario", &Mission::scenario)
      .def_property_readonly("tasks", [](const Mission& x) { return x.result.tasks; })
      .def_property_readonly("flights", [](const Mission& x) { return x.result.flights; })
      .def_property_readonly("replans", [](const Mission& x) { return x.result.replans; })
      .def_property_readonly("stops", [](const Mission& x) { return x.result.stops; })
      .def_property_readonly(
          "routes",
          [](const Mission& x) {
            const Scenario& s = x.scenario.cast<const Scenario&>();
            return from_json(io::routes_to_json(s, x.result.executed_routes(s.num_uavs())));
          },
          "Per UAV, the fires it put out, in order (with supplies, its stops as {\"stop\": ID})")
      .def_property_readonly(
          "fire_status",
          [](const Mission& x) {
            std::vector<std::string> out;
            for (const mission::FireStatus s : x.result.final_status)
              out.emplace_back(mission::status_name(s));
            return out;
          },
          "Per fire: out or escaped")
      .def_property_readonly(
          "metrics", [](const Mission& x) { return x.result.metrics; },
          "Of the executed mission (docs/dynamic.md#metrics)")
      .def_property_readonly(
          "clairvoyant", [](const Mission& x) { return x.result.clairvoyant; },
          "The metrics of the plan that knew every event in advance (None with "
          "clairvoyant=False)")
      .def_property_readonly(
          "state",
          [](const Mission& x) -> std::optional<State> {
            auto file = io::snapshot_state(x.scenario.cast<const Scenario&>(), x.result);
            if (!file) return std::nullopt;
            return State{std::move(*file)};
          },
          "The state at state_at (None without): what `--state` writes, for replan()")
      .def(
          "to_dict", [](const Mission& x) { return from_json(x.to_json()); },
          "The mission file's document (docs/dynamic.md#files)")
      .def(
          "save",
          [](const Mission& x, const std::string& path) {
            io::write_file_atomic(path, x.to_json().dump(2) + "\n");
          },
          py::arg("path"), "Write the mission file `garst simulate -o` writes")
      .def("__repr__", [](const Mission& x) {
        const Metrics& mm = x.result.metrics;
        return "Mission(solver=" + show_json(x.solver) + ", replan=" + show_json(x.replan) +
               ", seed=" + std::to_string(x.seed) + ", success=" + flag(mm.success) +
               ", infeasible=" + std::to_string(mm.infeasible) +
               ", total_quench_time_s=" + short_number(mm.total_quench_time_s) +
               ", replans=" + std::to_string(x.result.replans.size()) + ")";
      });
}

void bind_plan_class(py::module_& m) {
  py::class_<Plan>(m, "Plan", "The plan `replan` makes from a mission state")
      .def_readonly("solver", &Plan::solver)
      .def_readonly("seed", &Plan::seed)
      .def_property_readonly(
          "routes",
          [](const Plan& p) {
            // Stops as {"stop": "ID"}, as in plan files (docs/dynamic.md#tank-and-battery-levels).
            return from_json(io::routes_to_json(p.result.problem.scenario, p.result.routes));
          },
          "Per mission UAV, the mission fires it is to serve, in order, and its stops")
      .def_property_readonly(
          "metrics", [](const Plan& p) { return p.result.evaluation.metrics; },
          "Of the re-plan problem's plan (absolute times)")
      .def_property_readonly("schedule", &mission_schedule, "In the mission's indices")
      .def_property_readonly("budget_cut", [](const Plan& p) { return p.result.budget_cut; })
      .def_property_readonly("evaluations", [](const Plan& p) { return p.result.evaluations; })
      .def(
          "to_dict", [](const Plan& p) { return from_json(p.to_json()); },
          "The plan file's document")
      .def(
          "save",
          [](const Plan& p, const std::string& path) {
            io::write_file_atomic(path, p.to_json().dump(2) + "\n");
          },
          py::arg("path"), "Write the plan file `garst replan -o` writes")
      .def("__repr__", [](const Plan& p) {
        return "Plan(solver=" + show_json(p.solver) + ", seed=" + std::to_string(p.seed) +
               ", infeasible=" + std::to_string(p.result.evaluation.metrics.infeasible) +
               ", total_quench_time_s=" +
               short_number(p.result.evaluation.metrics.total_quench_time_s) + ")";
      });
}

}  // namespace

void bind_mission(py::module_& m) {
  bind_records(m);
  bind_state(m);
  bind_mission_class(m);
  bind_plan_class(m);
  m.def("simulate", &simulate, py::arg("scenario"), py::kw_only(), py::arg("replan") = "reoptimise",
        py::arg("solver") = "memetic", py::arg("seed") = 1,
        py::arg("replan_time_limit") = py::none(), py::arg("replan_evaluations") = py::none(),
        py::arg("threads") = 1, py::arg("kappa") = EvaluationOptions{}.kappa,
        py::arg("options") = py::none(), py::arg("clairvoyant") = true,
        py::arg("state_at") = py::none(), py::arg("progress") = false,
        "Run a mission through time, re-planning as fires appear and UAVs are lost, as `garst "
        "simulate` does: the same scenario, seed and options give the same mission. replan: "
        "reoptimise, insert or none (--replan); replan_time_limit / replan_evaluations: each "
        "plan's budget (--replan-time-limit / --replan-evaluations); options: the solver's "
        "own (--option); clairvoyant=False is --no-clairvoyant; state_at keeps the state at "
        "that time (Mission.state, --state-at). The GIL is released; Ctrl-C raises "
        "KeyboardInterrupt.");
  m.def("replan", &replan, py::arg("state"), py::kw_only(), py::arg("solver") = "memetic",
        py::arg("seed") = 1, py::arg("replan_time_limit") = py::none(),
        py::arg("replan_evaluations") = py::none(), py::arg("threads") = 1,
        py::arg("kappa") = EvaluationOptions{}.kappa, py::arg("options") = py::none(),
        py::arg("progress") = false,
        "Plan from a mission state (a MissionState, a state file's path or its dict), as "
        "`garst replan` does, with the same options as simulate().");
}

}  // namespace garst::python
