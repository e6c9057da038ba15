#include "garst/mission/simulator.hpp"

#include <algorithm>
#include <ctime>
#include <memory>
#include <optional>
#include <span>
#include <sstream>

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

// The warm start of a re-plan: the previous plan's remainder, with every burning fire it lacks
// (new, or left by a lost UAV) inserted at its cheapest place, or, for `none`, handed out by
// greedy's rule after the routes.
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

// A mission's plans are scored as its execution runs: a UAV skips a task it reaches too late.
EvaluationOptions mission_evaluation(const SimulateOptions& o) {
  return {InfeasiblePolicy::skip, o.plan.evaluation.kappa};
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

Point lerp(const Point& a, const Point& b, double f) {
  return {a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f};
}

class Simulation {
 public:
  Simulation(const Scenario& world, Rng& rng, const SimulateOptions& options)
      : world_(world), online_(world.spec()), rng_(rng), options_(options) {
    for (UavSpec& u : online_.uavs) u.lost_s.reset();  // the planner does not know the losses
    const int m = world.num_uavs(), n = world.num_fires();
    state_.uavs.resize(m);
    for (int i = 0; i < m; ++i)
      state_.uavs[i] = {UavActivity::idle, world.spec().uavs[i].x, world.spec().uavs[i].y, -1, 0};
    state_.fires.resize(n);
    for (int j = 0; j < n; ++j)
      if (!(world.appears(j) > 0)) fire_appears(j);
    open_flight_.resize(m);
    open_task_.assign(m, -1);
    plan_.assign(m, {});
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
          uav_lost(events[e].uav, t);
          trigger += std::string(trigger.empty() ? "" : ", ") + "uav " +
                     world_.spec().uavs[events[e].uav].id + " lost";
        }
      }
      mark_escaped();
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
    mark_escaped();
    result_.snapshot = state_;
    result_.snapshot_plan = plan_;
  }

  // Executes to `t`, stopping at the snapshot time on the way. Cutting the execution there
  // changes nothing: the state at any time is where the plan's schedule continues from.
  void advance_to(double t) {
    if (snapshot_pending() && *options_.snapshot_at_s < t) {
      execute_until(*options_.snapshot_at_s);
      take_snapshot();
    }
    execute_until(t);
  }

  void fire_appears(int j) {
    state_.fires[j] = {FireStatus::burning, world_.initial_area(j)};
    ++known_;
  }

  void uav_lost(int i, double t) {
    UavState& u = state_.uavs[i];
    if (u.activity == UavActivity::quenching) {
      // The fire grows back from what the quench has left (docs/model.md#area-under-mitigation).
      ExecutedTask& task = result_.tasks[open_task_[i]];
      task.quench_s = t - task.start_s;
      task.end_s = t;
      task.completed = false;
      const double area = world_.fire_model(task.fire).area_under_mitigation(
          task.start_area_m2, world_.quench_rate(i), task.quench_s);
      state_.fires[task.fire] = {FireStatus::burning, area};
    } else if (open_flight_[i]) {
      close_flight(i, {u.x, u.y}, t, false, true);
    }
    u = {UavActivity::lost, u.x, u.y, -1, 0};
    open_task_[i] = -1;
    plan_[i].clear();
  }

  // A burning fire past the critical area of every UAV still flying can no longer be put out.
  void mark_escaped() {
    for (int j = 0; j < world_.num_fires(); ++j) {
      FireState& f = state_.fires[j];
      if (f.status == FireStatus::burning &&
          !(f.area_m2 < largest_critical_area(world_, state_, j)))
        f.status = FireStatus::escaped;
    }
  }

  void replan_now(const std::string& trigger, bool first) {
    const double cpu0 = cpu_now();
    ReplanResult r = replan(online_, state_, rng_, options_, first ? Routes{} : plan_);
    plan_ = std::move(r.routes);
    result_.replans.push_back({state_.t_s, trigger, known_, r.problem.scenario.num_fires(),
                               cpu_now() - cpu0, r.budget_cut});
    if (options_.progress)
      options_.progress("t = " + seconds(state_.t_s) + ": " + trigger + "; " +
                        std::to_string(r.problem.scenario.num_fires()) + " fires planned");
    planned_.emplace(std::move(r.problem));
  }

  void close_flight(int uav, const Point& to, double t, bool diverted, bool lost) {
    Flight f = *open_flight_[uav];
    f.to = to;
    f.arrive_s = t;
    f.diverted = diverted;
    f.lost = lost;
    result_.flights.push_back(f);
    open_flight_[uav].reset();
  }

  // Runs the plan from the state's time to `te`: the evaluator's schedule of the re-plan
  // problem, which is the mission's future while nothing happens, cut at `te`.
  void execute_until(double te) {
    // Right after a re-plan the state is the one it planned from, so its problem (n² distances)
    // is the one to execute rather than built again; any later state gets its own.
    const ReplanProblem p = planned_ ? std::move(*planned_) : make_replan_problem(online_, state_);
    planned_.reset();
    const Evaluation e = evaluate(p.scenario, p.from_mission(plan_), mission_evaluation(options_));
    Routes remaining(world_.num_uavs());
    std::size_t next = 0;
    for (int k = 0; k < p.scenario.num_uavs(); ++k) {
      const std::size_t begin = next;
      while (next < e.schedule.size() && e.schedule[next].uav == k) ++next;
      execute_uav(p, k, e, begin, next, te, remaining[p.mission_uav[k]]);
    }
    plan_ = std::move(remaining);
    if (std::isfinite(te)) {
      for (int j = 0; j < world_.num_fires(); ++j) {
        FireState& f = state_.fires[j];
        if (f.status == FireStatus::burning)
          f.area_m2 = world_.fire_model(j).area_after(f.area_m2, te - state_.t_s);
      }
      state_.t_s = te;
    }
  }

  // Executes problem UAV k's part of `e` (its tasks e.schedule[begin, end)) up to `te`, flight by
  // flight along the evaluator's legs; the tasks it has not started on go to `remaining`.
  void execute_uav(const ReplanProblem& p, int k, const Evaluation& e, std::size_t begin,
                   std::size_t end, double te, Route& remaining) {
    const int u = p.mission_uav[k];
    UavState& us = state_.uavs[u];
    if (us.activity == UavActivity::quenching) {
      if (!(us.until_s <= te)) {  // still at it: nothing of its route starts before te
        for (std::size_t i = begin; i < end; ++i)
          remaining.push_back(p.mission_fire[e.schedule[i].fire]);
        return;
      }
      state_.fires[us.fire].status = FireStatus::out;
      open_task_[u] = -1;
    }
    const Point start = place_position(p.scenario, k, Place::start());
    us = {UavActivity::idle, start[0], start[1], -1, 0};
    // Under `skip` the legs are the feasible tasks: one the UAV reaches too late is not flown
    // to, and its fire stays in the pool for the next re-plan.
    const std::span<const Leg> legs = e.legs_of(k);
    std::size_t rest = end;  // the first task not started on
    for (const Leg& leg : legs) {
      const Task& t = e.schedule[leg.task];
      const int fire = p.mission_fire[t.fire];
      const Point from = place_position(p.scenario, k, leg.from),
                  at = place_position(p.scenario, k, leg.to);
      if (open_flight_[u] && open_flight_[u]->fire != fire)
        close_flight(u, from, leg.depart_s, true, false);  // turned away where the re-plan found it
      if (!(leg.depart_s < te)) {                          // not left yet
        rest = leg.task;
        break;
      }
      if (!open_flight_[u])
        open_flight_[u] = Flight{u, fire, leg.depart_s, 0, from, {}, false, false};
      if (!(leg.arrive_s < te)) {  // under way at te
        const Point now = lerp(from, at, (te - leg.depart_s) / (leg.arrive_s - leg.depart_s));
        us = {UavActivity::flying, now[0], now[1], fire, 0};
        rest = leg.task;
        break;
      }
      close_flight(u, at, leg.arrive_s, false, false);
      result_.tasks.push_back({u, fire, t.start_s, t.start_area_m2, t.quench_s, t.end_s, true});
      if (!(t.end_s <= te)) {
        us = {UavActivity::quenching, at[0], at[1], fire, t.end_s};
        state_.fires[fire].status = FireStatus::quenching;
        open_task_[u] = static_cast<int>(result_.tasks.size()) - 1;
        rest = leg.task + 1;
        break;
      }
      state_.fires[fire].status = FireStatus::out;
      us = {UavActivity::idle, at[0], at[1], -1, 0};
    }
    // A flight under way to a fire the re-plan gave this UAV no leg for ends where it was found.
    if (legs.empty() && open_flight_[u])
      close_flight(u, start, p.scenario.available(k), true, false);
    for (std::size_t i = rest; i < end; ++i)
      remaining.push_back(p.mission_fire[e.schedule[i].fire]);
  }

  void finish() {
    Metrics& m = result_.metrics;
    for (int j = 0; j < world_.num_fires(); ++j) {
      const FireStatus s = state_.fires[j].status;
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
  MissionState state_;
  Routes plan_;  // mission indices: per UAV, the fires it has not started on, in order
  std::optional<ReplanProblem> planned_;  // the last re-plan's problem, while state_ is its state
  std::vector<std::optional<Flight>> open_flight_;  // per UAV: the leg under way
  std::vector<int> open_task_;  // per UAV: its quench under way (index in result_.tasks), or -1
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
