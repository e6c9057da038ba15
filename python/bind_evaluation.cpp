// The evaluator from Python: routes made anywhere scored exactly as `garst evaluate` scores a
// solution file (the same route checks, io::parse_routes, and the one evaluator).
#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/schedule/report.hpp"
#include "garst/util/json_text.hpp"
#include "schedule.hpp"

namespace garst::python {

namespace {

std::string metrics_repr(const Metrics& m) {
  return std::string("Metrics(success=") + (m.success ? "True" : "False") +
         ", infeasible=" + std::to_string(m.infeasible) +
         ", total_quench_time_s=" + short_number(m.total_quench_time_s) +
         ", completion_time_s=" + short_number(m.completion_time_s) +
         ", mean_fer=" + short_number(m.mean_fer) + ", J=" + short_number(m.J) + ")";
}

std::string task_repr(const Task& t) {
  return "Task(uav=" + std::to_string(t.uav) + ", fire=" + std::to_string(t.fire) +
         ", start_s=" + short_number(t.start_s) + ", quench_s=" + short_number(t.quench_s) +
         ", end_s=" + short_number(t.end_s) + ", feasible=" + (t.feasible ? "True" : "False") + ")";
}

// A fire's record of its crew as Python tuples (t_s, area_m2, rate).
py::list spray_changes_list(const FireOutcome& f) {
  py::list out;
  for (const SprayChange& c : f.spray_changes) out.append(py::make_tuple(c.t_s, c.area_m2, c.rate));
  return out;
}

void bind_records(py::module_& m) {
  auto metrics =
      py::class_<Metrics>(m, "Metrics", "A plan's metrics, as `garst evaluate` prints them")
          .def_readonly("success", &Metrics::success, "every fire served before its deadline")
          .def_readonly("infeasible", &Metrics::infeasible, "fires not served in time")
          .def_property_readonly(
              "unserved_priority",
              [](const Metrics& x) { return weight_as_priority(x.unserved_weight); },
              "the priorities of the fires not served, summed (= infeasible when every priority "
              "is 1)")
          .def_readonly("total_quench_time_s", &Metrics::total_quench_time_s,
                        "sum of the feasible quench times, s")
          .def_readonly("completion_time_s", &Metrics::completion_time_s,
                        "end of the last served task, s")
          .def_readonly("mean_fer", &Metrics::mean_fer, "mean fire extinguish ratio")
          .def_readonly("J", &Metrics::J, "total quench time + kappa · unserved priority, s")
          .def_readonly("battery_excess_s", &Metrics::battery_excess_s,
                        "s flown past the UAVs' endurance (0: can be flown); None without "
                        "tanks, batteries or refill points")
          .def("to_dict", [](const Metrics& x) { return from_json(io::metrics_to_json(x)); })
          .def("__repr__", &metrics_repr);
  add_value_semantics<Metrics>(
      metrics,
      [](const Metrics& x) {
        return py::make_tuple(x.success, x.infeasible, x.unserved_weight, x.total_quench_time_s,
                              x.completion_time_s, x.mean_fer, x.J, x.battery_excess_s);
      },
      [](const py::tuple& t) {
        return Metrics{t[0].cast<bool>(),         t[1].cast<int>(),
                       t[2].cast<std::int64_t>(), t[3].cast<double>(),
                       t[4].cast<double>(),       t[5].cast<double>(),
                       t[6].cast<double>(),       t[7].cast<std::optional<double>>()};
      });

  auto task =
      py::class_<Task>(m, "Task", "One task of the schedule: a UAV quenching a fire")
          .def_readonly("uav", &Task::uav)
          .def_readonly("fire", &Task::fire)
          .def_readonly("start_s", &Task::start_s, "T_s: arrival, or the fire's report if later")
          .def_readonly("start_area_m2", &Task::start_area_m2, "A(T_s)")
          .def_readonly("quench_s", &Task::quench_s, "Q (0 when infeasible)")
          .def_readonly("end_s", &Task::end_s, "T_s + Q")
          .def_readonly("feasible", &Task::feasible)
          .def_readonly("tank_empty", &Task::tank_empty,
                        "the tank ran dry before the fire was out (docs/model.md)")
          .def_readonly("arrive_s", &Task::arrive_s, "when the UAV reaches the fire")
          .def("__repr__", &task_repr);
  add_value_semantics<Task>(
      task,
      [](const Task& x) {
        return py::make_tuple(x.uav, x.fire, x.start_s, x.start_area_m2, x.quench_s, x.end_s,
                              x.feasible, x.arrive_s, x.tank_empty);
      },
      [](const py::tuple& t) {
        return Task{t[0].cast<int>(),    t[1].cast<int>(),    t[2].cast<double>(),
                    t[3].cast<double>(), t[4].cast<double>(), t[5].cast<double>(),
                    t[6].cast<bool>(),   t[7].cast<double>(), t[8].cast<bool>()};
      });

  auto fire =
      py::class_<FireOutcome>(m, "FireOutcome",
                              "One fire under a plan: its crew and out time, or why it is unserved "
                              "(docs/model.md#crews)")
          .def_readonly("crew", &FireOutcome::crew,
                        "the UAVs that sprayed it, in the order they began")
          .def_readonly("served", &FireOutcome::served)
          .def_readonly("first_spray_s", &FireOutcome::first_spray_s, "when served")
          .def_readonly("out_s", &FireOutcome::out_s, "when served")
          .def_property_readonly(
              "reason",
              [](const FireOutcome& f) -> std::optional<std::string> {
                if (f.served) return std::nullopt;
                return std::string(name_of(kUnservedReasons, f.reason));
              },
              "None when served, else out_of_reach, too_large or not_sent")
          .def_readonly("smallest_team", &FireOutcome::smallest_team,
                        "the fewest UAVs that could take it at their earliest arrivals (0: none)")
          .def_property_readonly(
              "spray_changes", &spray_changes_list,
              "plans with crews: (t_s, area_m2, rate) at each change of the crew spraying it")
          .def("__repr__", [](const FireOutcome& f) {
            std::string crew;
            for (const int u : f.crew) crew += (crew.empty() ? "" : ", ") + std::to_string(u);
            return "FireOutcome(crew=[" + crew + "], served=" + (f.served ? "True" : "False") +
                   (f.served ? ", out_s=" + short_number(f.out_s)
                             : ", reason=" + std::string(name_of(kUnservedReasons, f.reason))) +
                   ")";
          });
  add_value_semantics<FireOutcome>(
      fire,
      [](const FireOutcome& f) {
        return py::make_tuple(f.crew, f.served, f.first_spray_s, f.out_s,
                              static_cast<int>(f.reason), f.smallest_team, spray_changes_list(f));
      },
      [](const py::tuple& t) {
        std::vector<SprayChange> changes;
        for (const auto& c : t[6].cast<py::list>()) {
          const auto change = c.cast<py::tuple>();
          changes.push_back(
              {change[0].cast<double>(), change[1].cast<double>(), change[2].cast<double>()});
        }
        return FireOutcome{t[0].cast<std::vector<int>>(),
                           t[1].cast<bool>(),
                           t[2].cast<double>(),
                           t[3].cast<double>(),
                           static_cast<UnservedReason>(t[4].cast<int>()),
                           t[5].cast<int>(),
                           std::move(changes)};
      });

  PYBIND11_NUMPY_DTYPE(Task, uav, fire, start_s, start_area_m2, quench_s, end_s, feasible);
  py::class_<Schedule>(m, "Schedule", "The schedule: a sequence of Task, in the evaluator's order")
      .def("__len__", [](const Schedule& s) { return s.tasks.size(); })
      .def("__getitem__",
           [](const Schedule& s, long k) {
             const long n = static_cast<long>(s.tasks.size());
             if (k < 0) k += n;
             if (k < 0 || k >= n) throw py::index_error("schedule index out of range");
             return s.tasks[static_cast<std::size_t>(k)];
           })
      .def(
          "__iter__",
          [](const Schedule& s) { return py::make_iterator(s.tasks.begin(), s.tasks.end()); },
          py::keep_alive<0, 1>())
      .def(
          "to_numpy",
          [](const Schedule& s) {
            py::array_t<Task> out(static_cast<py::ssize_t>(s.tasks.size()));
            std::copy(s.tasks.begin(), s.tasks.end(), out.mutable_data());
            return out;
          },
          "A numpy structured array, one row per task: uav, fire, start_s, start_area_m2, "
          "quench_s, end_s, feasible")
      .def("__repr__", [](const Schedule& s) {
        return "Schedule(" + std::to_string(s.tasks.size()) + " tasks)";
      });

  auto leg =
      py::class_<Leg>(m, "Leg",
                      "One flight of a UAV, as the evaluator schedules it (docs/model.md)")
          .def_readonly("uav", &Leg::uav)
          .def_property_readonly(
              "from_fire",
              [](const Leg& l) -> std::optional<int> {
                if (l.from.kind != Place::Kind::fire) return std::nullopt;
                return l.from.index;
              },
              "the fire it leaves, None for the UAV's start or a refill point")
          .def_property_readonly(
              "to_fire",
              [](const Leg& l) -> std::optional<int> {
                if (l.to.kind != Place::Kind::fire) return std::nullopt;
                return l.to.index;
              },
              "the fire it flies to, None for a stop")
          .def_property_readonly(
              "to_point",
              [](const Leg& l) -> std::optional<int> {
                if (!l.to.is_point()) return std::nullopt;
                return l.to.index;
              },
              "the refill point it flies to (docs/model.md#water-and-batteries), None for a fire")
          .def_readonly("stop", &Leg::stop, "the index in Evaluation.stops of its stop, or -1")
          .def_readonly("depart_s", &Leg::depart_s)
          .def_readonly("arrive_s", &Leg::arrive_s)
          .def_readonly("task", &Leg::task, "the index in the schedule of the task at to_fire")
          .def("__repr__", [](const Leg& l) {
            return "Leg(uav=" + std::to_string(l.uav) + ", from_fire=" +
                   (l.from.is_start() ? std::string("None") : std::to_string(l.from.index)) +
                   ", to_fire=" + std::to_string(l.to.index) +
                   ", depart_s=" + short_number(l.depart_s) +
                   ", arrive_s=" + short_number(l.arrive_s) + ")";
          });

  // A place in a pickled leg: -1 for the UAV's start, -2 - k for refill point k, else the fire.
  auto place_state = [](const Place& p) {
    return p.is_start() ? -1 : p.is_point() ? -2 - p.index : p.index;
  };
  auto place_from_state = [](int k) {
    return k == -1 ? Place::start() : k < -1 ? Place::at_point(-2 - k) : Place::at_fire(k);
  };
  add_value_semantics<Leg>(
      leg,
      [place_state](const Leg& x) {
        return py::make_tuple(x.uav, place_state(x.from), place_state(x.to), x.depart_s, x.arrive_s,
                              x.task, x.stop);
      },
      [place_from_state](const py::tuple& t) {
        return Leg{t[0].cast<int>(),
                   place_from_state(t[1].cast<int>()),
                   place_from_state(t[2].cast<int>()),
                   t[3].cast<double>(),
                   t[4].cast<double>(),
                   t[5].cast<int>(),
                   t[6].cast<int>()};
      });

  auto stop =
      py::class_<StopVisit>(m, "StopVisit",
                            "A UAV's stop at a refill point (docs/model.md#water-and-batteries)")
          .def_readonly("uav", &StopVisit::uav)
          .def_readonly("point", &StopVisit::point, "the refill point's index")
          .def_readonly("arrive_s", &StopVisit::arrive_s)
          .def_readonly("end_s", &StopVisit::end_s, "the end of the refill")
          .def_readonly("home", &StopVisit::home,
                        "the flight home after the last fire (no refill)");
  add_value_semantics<StopVisit>(
      stop,
      [](const StopVisit& x) {
        return py::make_tuple(x.uav, x.point, x.arrive_s, x.end_s, x.home);
      },
      [](const py::tuple& t) {
        return StopVisit{t[0].cast<int>(), t[1].cast<int>(), t[2].cast<double>(),
                         t[3].cast<double>(), t[4].cast<bool>()};
      });

  auto level = py::class_<LevelPoint>(
                   m, "LevelPoint",
                   "A UAV's tank and battery at one moment (docs/model.md#tank-and-battery-levels)")
                   .def_readonly("uav", &LevelPoint::uav)
                   .def_readonly("t_s", &LevelPoint::t_s)
                   .def_readonly("tank_s", &LevelPoint::tank_s,
                                 "seconds of spraying left; inf without a tank")
                   .def_readonly("battery_s", &LevelPoint::battery_s,
                                 "seconds of flight left (below 0: past the endurance); inf "
                                 "without a battery limit");
  add_value_semantics<LevelPoint>(
      level, [](const LevelPoint& x) { return py::make_tuple(x.uav, x.t_s, x.tank_s, x.battery_s); },
      [](const py::tuple& t) {
        return LevelPoint{t[0].cast<int>(), t[1].cast<double>(), t[2].cast<double>(),
                          t[3].cast<double>()};
      });

  auto evaluation =
      py::class_<Evaluation>(m, "Evaluation",
                             "Routes scored by the evaluator: schedule and metrics")
          .def_readonly("metrics", &Evaluation::metrics)
          .def_readonly("legs", &Evaluation::legs,
                        "every flight, per UAV in visit order: what the pictures draw")
          .def_property_readonly("schedule",
                                 [](const Evaluation& e) { return Schedule{e.schedule}; })
          .def_readonly("fires", &Evaluation::fires,
                        "one FireOutcome per fire: crew, out time, or why it is unserved")
          .def_readonly("crews", &Evaluation::crews, "whether some fire is in two or more routes")
          .def_readonly("stops", &Evaluation::stops,
                        "the stops at refill points, per UAV in visit order")
          .def_readonly("levels", &Evaluation::levels,
                        "the tank and battery levels, per UAV in time order (linear between)")
          .def_property_readonly(
              "objective",
              [](const Evaluation& e) {
                const Objective o = e.objective();
                return std::pair{o.infeasible, o.total_quench};
              },
              "(infeasible, total quench time): compared lexicographically")
          .def("__repr__",
               [](const Evaluation& e) { return "Evaluation(" + metrics_repr(e.metrics) + ")"; });
  add_value_semantics<Evaluation>(
      evaluation,
      [](const Evaluation& e) {
        return py::make_tuple(e.schedule, e.legs, e.metrics, e.fires, e.crews, e.stops,
                              e.levels);
      },
      [](const py::tuple& t) {
        return Evaluation{t[0].cast<std::vector<Task>>(),
                          t[1].cast<std::vector<Leg>>(),
                          t[2].cast<Metrics>(),
                          t[3].cast<std::vector<FireOutcome>>(),
                          t[4].cast<bool>(),
                          t[5].cast<std::vector<StopVisit>>(),
                          t[6].cast<std::vector<LevelPoint>>()};
      });
}

}  // namespace

Routes routes_from_python(py::handle routes, const Scenario& scenario, const std::string& label) {
  return io::parse_routes({{"routes", to_json(routes)}}, label, scenario);
}

void bind_evaluation(py::module_& m) {
  bind_records(m);
  m.def(
      "evaluate",
      [](const Scenario& s, py::handle routes, const std::string& policy, double kappa) {
        const Routes checked = routes_from_python(routes, s, "evaluate");
        return evaluate(s, checked, evaluation_options(policy, kappa));
      },
      py::arg("scenario"), py::arg("routes"), py::kw_only(), py::arg("policy") = "skip",
      py::arg("kappa") = EvaluationOptions{}.kappa,
      "Score routes (one list of fire indices per UAV) as `garst evaluate` does; a fire in several "
      "routes is a crew (docs/model.md#crews). InputError for routes that are not a plan (a fire "
      "twice in one route, an unknown fire, a missing route, crews waiting on each other).");
}

}  // namespace garst::python
