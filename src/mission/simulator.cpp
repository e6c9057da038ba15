#include "garst/mission/simulator.hpp"

#include <algorithm>
#include <ctime>
#include <memory>
#include <optional>
#include <span>
#include <sstream>

#include "garst/mission/execution.hpp"
#include "garst/mission/insertion.hpp"
#include "garst/schedule/crews.hpp"
#include "garst/solvers/greedy.hpp"
#include "garst/solvers/solver.hpp"
#include "garst/util/error.hpp"

namespace garst::mission {

namespace {

double cpu_now() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

std::string seconds(double t) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(1);
  out << t << " s";
  return out.str();
}

}  // namespace

Routes warm_start(const ReplanProblem& p, const Routes& previous, ReplanPolicy policy) {
  Routes routes = p.from_mission(previous);
  if (policy == ReplanPolicy::none) return greedy_extend(p.scenario, std::move(routes));
  std::vector<char> planned(p.scenario.num_fires(), 0);
  for (const Route& r : routes)
    for (const int f : r) planned[f] = 1;
  for (int f = 0; f < p.scenario.num_fires(); ++f)
    if (!planned[f]) insert_cheapest(p.scenario, routes, f);
  return routes;
}

namespace {

// Missions carry one UAV per fire so far (docs/dynamic.md#crews): a planner asked for crews, or
// a plan that has them, is refused rather than executed by rules made for single-UAV tasks.
void refuse_crews(const SimulateOptions& o) {
  const auto crews = o.solver_options.find("crews");
  if (crews != o.solver_options.end() && crews->second == true)
    throw RefusedError(
        "missions do not plan crews yet: drop the solver option crews=true "
        "(docs/dynamic.md#crews)");
}

const Routes& single_uav_plan(const Scenario& s, const Routes& routes) {
  if (has_crews(s, routes))
    throw RefusedError(
        "the solver's plan has crews (a fire in several routes); missions carry "
        "one UAV per fire so far (docs/dynamic.md#crews)");
  return routes;
}

EvaluationOptions mission_evaluation(const SimulateOptions& o) {
  return garst::mission::mission_evaluation(o.plan.evaluation.kappa);
}

// The options of one plan: the mission's, with its budgets times `budget_factor`.
SolveOptions plan_options(const SimulateOptions& o, double budget_factor) {
  SolveOptions so = o.plan;
  so.time_limit_s *= budget_factor;
  so.evaluation_limit =
      static_cast<std::int64_t>(static_cast<double>(so.evaluation_limit) * budget_factor);
  so.evaluation = mission_evaluation(o);
  so.progress = nullptr;
  so.initial_routes.reset();
  so.bound = nullptr;
  return so;
}

}  // namespace

ReplanResult replan(const ScenarioSpec& mission, const MissionState& state, Rng& rng,
                    const SimulateOptions& options, const Routes& warm) {
  refuse_crews(options);
  ReplanResult out{{}, {}, make_replan_problem(mission, state), false, 0};
  const ReplanProblem& p = out.problem;
  Routes routes;
  if (p.scenario.num_uavs() == 0 || p.scenario.num_fires() == 0) {
    // Nothing to plan (every UAV lost, or no fire burning): solvers are for real problems, and a
    // scenario file can never be empty, so none is asked.
    routes.assign(p.scenario.num_uavs(), {});
  } else if (!warm.empty() && options.replan != ReplanPolicy::reoptimise) {
    routes = warm_start(p, warm, options.replan);
  } else {
    SolveOptions so = plan_options(options, 1.0);
    if (!warm.empty()) so.initial_routes = warm_start(p, warm, options.replan);
    const SolveResult r =
        make_solver(options.solver, options.solver_options)->solve(p.scenario, rng, so);
    routes = single_uav_plan(p.scenario, r.routes);
    out.budget_cut = r.report.stopped_by_time_limit;
    out.evaluations = r.report.evaluations.value_or(0);
  }
  out.evaluation = evaluate(p.scenario, routes, mission_evaluation(options));
  out.routes = p.to_mission(routes, static_cast<int>(mission.uavs.size()));
  return out;
}

namespace {

struct Event {
  double t = 0;
  int fire = -1, uav = -1;  // a fire appears, or a UAV is lost
};

std::vector<Event> events_of(const Scenario& world) {
  std::vector<Event> events;
  for (int j = 0; j < world.num_fires(); ++j)
    if (world.appears(j) > 0) events.push_back({world.appears(j), j, -1});
  for (int i = 0; i < world.num_uavs(); ++i)
    if (std::isfinite(world.lost(i))) events.push_back({world.lost(i), -1, i});
  // At one time: fires before losses, each kind in index order (a total order: reproducible).
  std::sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
    if (a.t != b.t) return a.t < b.t;
    if ((a.fire >= 0) != (b.fire >= 0)) return a.fire >= 0;
    return a.fire + a.uav < b.fire + b.uav;
  });
  return events;
}

class Simulation {
 public:
  Simulation(const Scenario& world, Rng& rng, const SimulateOptions& options)
      : world_(world), online_(world.spec()), rng_(rng), options_(options), run_(world.spec()) {
    for (UavSpec& u : online_.uavs) u.lost_s.reset();  // the planner does not know the losses
    for (int j = 0; j < world.num_fires(); ++j)
      if (!(world.appears(j) > 0)) fire_appears(j);
  }

  MissionResult run() {
    replan_now("start", true);
    const std::vector<Event> events = events_of(world_);
    for (std::size_t e = 0; e < events.size();) {
      const double t = events[e].t;
      advance_to(t);
      std::string trigger;
      for (; e < events.size() && events[e].t == t; ++e) {
        if (events[e].fire >= 0) {
          fire_appears(events[e].fire);
          trigger += std::string(trigger.empty() ? "" : ", ") + "fire " +
                     world_.spec().fires[events[e].fire].id + " appears";
        } else {
          run_.uav_lost(world_, events[e].uav);
          trigger += std::string(trigger.empty() ? "" : ", ") + "uav " +
                     world_.spec().uavs[events[e].uav].id + " lost";
        }
      }
      run_.mark_escaped(world_);
      if (snapshot_pending() && *options_.snapshot_at_s == t) take_snapshot();
      replan_now(trigger, false);
    }
    advance_to(INFINITY);
    finish();
    return std::move(result_);
  }

 private:
  bool snapshot_pending() const { return options_.snapshot_at_s && !result_.snapshot; }

  void take_snapshot() {
    run_.mark_escaped(world_);
    result_.snapshot = run_.state();
    result_.snapshot_plan = run_.plan();
  }

  // Executes to `t`, stopping at the snapshot time on the way. Cutting the execution there
  // changes nothing: the state at any time is where the plan's schedule continues from.
  void advance_to(double t) {
    if (snapshot_pending() && *options_.snapshot_at_s < t) {
      run_.execute_until(world_, online_, *options_.snapshot_at_s);
      take_snapshot();
    }
    run_.execute_until(world_, online_, t);
  }

  void fire_appears(int j) {
    run_.fire_appears(j, world_.initial_area(j));
    ++known_;
  }

  void replan_now(const std::string& trigger, bool first) {
    const double cpu0 = cpu_now();
    ReplanResult r = replan(online_, run_.state(), rng_, options_, first ? Routes{} : run_.plan());
    result_.replans.push_back({run_.state().t_s, trigger, known_, r.problem.scenario.num_fires(),
                               cpu_now() - cpu0, r.budget_cut});
    if (options_.progress)
      options_.progress("t = " + seconds(run_.state().t_s) + ": " + trigger + "; " +
                        std::to_string(r.problem.scenario.num_fires()) + " fires planned");
    run_.set_plan(std::move(r.routes), std::move(r.problem));
  }

  void finish() {
    result_.tasks = run_.tasks();
    result_.flights = run_.flights();
    Metrics& m = result_.metrics;
    for (int j = 0; j < world_.num_fires(); ++j) {
      const FireStatus s = run_.state().fires[j].status;
      result_.final_status.push_back(s == FireStatus::out ? s : FireStatus::escaped);
      if (s != FireStatus::out) ++m.infeasible, m.unserved_weight += world_.weight(j);
    }
    double fer_sum = 0;
    int completed = 0;
    for (const ExecutedTask& t : result_.tasks) {
      m.total_quench_time_s += t.quench_s;
      if (!t.completed) continue;
      m.completion_time_s = std::max(m.completion_time_s, t.end_s);
      fer_sum += (t.start_area_m2 - world_.initial_area(t.fire)) / world_.initial_area(t.fire);
      ++completed;
    }
    m.success = m.infeasible == 0;
    m.mean_fer = completed > 0 ? fer_sum / completed : 0.0;
    m.J = Objective{m.unserved_weight, m.infeasible, m.total_quench_time_s}.J(
        options_.plan.evaluation.kappa);
    if (options_.clairvoyant) solve_clairvoyant();
  }

  // The best static plan that knew every fire and loss in advance, with the budget of all the
  // mission's plans together. It starts from what the mission did (each UAV's completed quenches
  // as a static plan), so that it is never worse than that plan: a heuristic that misses a plan
  // the mission found would otherwise make not knowing look profitable.
  void solve_clairvoyant() {
    SolveOptions so = plan_options(options_, static_cast<double>(result_.replans.size()));
    so.initial_routes = result_.executed_routes(world_.num_uavs());
    const SolveResult r =
        make_solver(options_.solver, options_.solver_options)->solve(world_, rng_, so);
    result_.clairvoyant =
        evaluate(world_, single_uav_plan(world_, r.routes), mission_evaluation(options_)).metrics;
  }

  const Scenario& world_;
  ScenarioSpec online_;  // what the planner may know: the mission without its losses
  Rng& rng_;
  const SimulateOptions& options_;
  Execution run_;
  MissionResult result_;
  int known_ = 0;
};

}  // namespace

Routes MissionResult::executed_routes(int uavs) const {
  Routes routes(uavs);
  for (const ExecutedTask& t : tasks)
    if (t.completed) routes[t.uav].push_back(t.fire);
  return routes;
}

MissionResult simulate(const Scenario& mission, Rng& rng, const SimulateOptions& options) {
  refuse_crews(options);
  return Simulation(mission, rng, options).run();
}

}  // namespace garst::mission
