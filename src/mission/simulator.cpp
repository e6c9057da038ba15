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
  if (policy == ReplanPolicy::none) {
    if (p.scenario.has_supplies())  // greedy_extend hands out fires by the rule without tanks
      throw RefusedError(
          "--replan none is not modelled with tanks, batteries or refill points: use insert or "
          "reoptimise");
    return greedy_extend(p.scenario, std::move(routes));
  }
  std::vector<char> planned(p.scenario.num_fires(), 0);
  for (const Route& r : routes)
    for (const int f : r)
      if (!is_stop(f)) planned[f] = 1;
  for (int f = 0; f < p.scenario.num_fires(); ++f)
    if (!planned[f]) insert_cheapest(p.scenario, routes, f);
  return routes;
}

namespace {

// A mission plans crews when its solver does (docs/dynamic.md#crews); then its quenches under
// way are shared and re-planned with their crews.
bool plans_crews(const SimulateOptions& o) {
  const auto crews = o.solver_options.find("crews");
  return crews != o.solver_options.end() && crews->second == true;
}

// A plan with crews from a planner not asked for them (a Python solver) is refused rather than
// executed by the rules of a mission without crews.
const Routes& checked_plan(const Scenario& s, const Routes& routes, const SimulateOptions& o) {
  if (!plans_crews(o) && has_crews(s, routes))
    throw RefusedError(
        "the solver's plan has crews (a fire in several routes), but the mission does not plan "
        "crews: give the solver option crews=true (docs/dynamic.md#crews)");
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

// A plan by the mission's solver from `warm` (none: a cold start). Only memetic with crews starts
// from a plan with crews (docs/memetic.md#crews); any other planner of a mission with crews
// (greedy, exact) starts cold, and the warm start is kept when it is better, so a plan is never
// worse than the one it starts from.
SolveResult solve_from(const SimulateOptions& o, const Scenario& s, Rng& rng, SolveOptions so,
                       std::optional<Routes> warm) {
  const bool aside = warm && has_crews(s, *warm) && !(o.solver == "memetic" && plans_crews(o));
  if (!aside) so.initial_routes = warm;
  SolveResult r = make_solver(o.solver, o.solver_options)->solve(s, rng, so);
  const InfeasiblePolicy policy = so.evaluation.policy;
  if (aside && evaluate_objective(s, *warm, policy) < evaluate_objective(s, r.routes, policy))
    r.routes = *warm;
  return r;
}

}  // namespace

void refuse_supplies(const ScenarioSpec& mission) {
  if (has_supplies(mission))
    throw RefusedError(
        "garst serve does not run missions with tanks, batteries or refill points yet: run the "
        "mission with garst simulate, or re-plan from a state with its levels with garst replan");
}

ReplanResult replan(const ScenarioSpec& mission, const MissionState& state, Rng& rng,
                    const SimulateOptions& options, const Routes& warm) {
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
    std::optional<Routes> start;
    if (!warm.empty()) start = warm_start(p, warm, options.replan);
    const SolveResult r = solve_from(options, p.scenario, rng, plan_options(options, 1.0), start);
    routes = checked_plan(p.scenario, r.routes, options);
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
      : world_(world),
        online_(world.spec()),
        rng_(rng),
        options_(options),
        run_(world.spec(), plans_crews(options)) {
    for (UavSpec& u : online_.uavs) u.lost_s.reset();  // the planner does not know the losses
    for (int j = 0; j < world.num_fires(); ++j)
      if (!(world.appears(j) > 0)) fire_appears(j);
  }

  MissionResult run() {
    replan_now("start", true);
    const std::vector<Event> events = events_of(world_);
    for (std::size_t e = 0; e < events.size();) {
      const double t = events[e].t;
      replan_at_dry_ends(t);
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
      if (snapshot_pending() && *options_.snapshot_at_s == t) take_snapshot(run_);
      replan_now(trigger, false);
    }
    replan_at_dry_ends(INFINITY);
    advance_to(INFINITY);
    finish();
    return std::move(result_);
  }

 private:
  bool snapshot_pending() const { return options_.snapshot_at_s && !result_.snapshot; }

  void take_snapshot(Execution& at) {
    at.mark_escaped(world_);
    result_.snapshot = at.state();
    result_.snapshot_plan = at.plan();
  }

  // Executes to `t`. A snapshot time on the way is executed to on a copy, so that taking it
  // changes nothing: cutting the mission there would re-plan nothing, but the problem of the
  // state then leaves out a fire being sprayed dry, and with it the plan's return to that fire.
  void advance_to(double t) {
    if (snapshot_pending() && *options_.snapshot_at_s < t) {
      Execution at = run_;
      at.execute_until(world_, online_, *options_.snapshot_at_s);
      take_snapshot(at);
    }
    run_.execute_until(world_, online_, t);
  }

  // With supplies: a UAV whose tank runs dry leaves its fire burning when its spray ends. A plan
  // made during that spray could not send anyone back (the fire was being quenched), so the
  // mission re-plans then, before `t` (docs/dynamic.md#tank-and-battery-levels). Each such
  // re-plan ends a spray; kMaxDryReplans guards against a planner that would keep sending
  // UAVs to run dry on fires for ever.
  void replan_at_dry_ends(double t) {
    static constexpr int kMaxDryReplans = 10'000;
    for (double dry = run_.next_dry_end(); dry < t && dry_replans_ < kMaxDryReplans;
         dry = run_.next_dry_end(), ++dry_replans_) {
      std::string trigger;
      for (std::size_t u = 0; u < run_.state().uavs.size(); ++u) {
        const UavState& us = run_.state().uavs[u];
        if (us.activity == UavActivity::quenching && us.until_s == dry &&
            run_.sprays_dry(static_cast<int>(u)))
          trigger += std::string(trigger.empty() ? "" : ", ") + "uav " + world_.spec().uavs[u].id +
                     " runs dry at fire " + world_.spec().fires[us.fire].id;
      }
      advance_to(dry);
      run_.mark_escaped(world_);
      if (snapshot_pending() && *options_.snapshot_at_s == dry) take_snapshot(run_);
      replan_now(trigger, false);
    }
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
    result_.stops = run_.stops();
    Metrics& m = result_.metrics;
    for (int j = 0; j < world_.num_fires(); ++j) {
      const FireStatus s = run_.state().fires[j].status;
      result_.final_status.push_back(s == FireStatus::out ? s : FireStatus::escaped);
      if (s != FireStatus::out) ++m.infeasible, m.unserved_weight += world_.weight(j);
    }
    if (run_.state().crews) {
      crew_metrics(m);
    } else if (world_.has_supplies()) {
      supplied_metrics(m);
    } else {
      double fer_sum = 0;
      int completed = 0;
      for (const ExecutedTask& t : result_.tasks) {
        m.total_quench_time_s += t.quench_s;
        if (!t.completed) continue;
        m.completion_time_s = std::max(m.completion_time_s, t.end_s);
        fer_sum += (t.start_area_m2 - world_.initial_area(t.fire)) / world_.initial_area(t.fire);
        ++completed;
      }
      m.mean_fer = completed > 0 ? fer_sum / completed : 0.0;
    }
    m.success = m.infeasible == 0;
    m.J = Objective{m.unserved_weight, m.infeasible, m.total_quench_time_s}.J(
        options_.plan.evaluation.kappa);
    if (options_.clairvoyant) solve_clairvoyant();
  }

  // With crews a fire's quench time is the time some UAV sprayed it (from first spray to out for
  // a crew that stays together); its FER is its area at the first spray of the spell that put
  // it out. Without crews these are the single-UAV sums above.
  void crew_metrics(Metrics& m) const {
    std::vector<std::vector<const ExecutedTask*>> sprays(world_.num_fires());
    for (const ExecutedTask& t : result_.tasks) sprays[t.fire].push_back(&t);
    double fer_sum = 0;
    int out = 0;
    for (int j = 0; j < world_.num_fires(); ++j) {
      std::vector<const ExecutedTask*>& tasks = sprays[j];
      std::sort(tasks.begin(), tasks.end(),
                [](auto* a, auto* b) { return a->start_s < b->start_s; });
      double spell_start = 0, spell_end = -INFINITY, spell_area = 0;
      for (const ExecutedTask* t : tasks) {
        if (t->start_s > spell_end) {  // a new spell: nobody was spraying just before
          if (spell_end > -INFINITY) m.total_quench_time_s += spell_end - spell_start;
          spell_start = t->start_s, spell_end = t->end_s, spell_area = t->start_area_m2;
        }
        spell_end = std::max(spell_end, t->end_s);
      }
      if (spell_end > -INFINITY) m.total_quench_time_s += spell_end - spell_start;
      if (run_.state().fires[j].status != FireStatus::out || tasks.empty()) continue;
      m.completion_time_s = std::max(m.completion_time_s, spell_end);
      fer_sum += (spell_area - world_.initial_area(j)) / world_.initial_area(j);
      ++out;
    }
    m.mean_fer = out > 0 ? fer_sum / out : 0.0;
  }

  // With supplies a fire put out has its quench time from its first spray to its out time, time
  // away refilling included, and its FER from its area at the first spray, as the evaluator
  // counts them (docs/model.md#water-and-batteries); a fire never put out counts the time it
  // was sprayed.
  void supplied_metrics(Metrics& m) const {
    std::vector<double> first(world_.num_fires(), INFINITY), first_area(world_.num_fires(), 0),
        out_s(world_.num_fires(), -INFINITY), sprayed(world_.num_fires(), 0);
    for (const ExecutedTask& t : result_.tasks) {
      if (t.start_s < first[t.fire])
        first[t.fire] = t.start_s, first_area[t.fire] = t.start_area_m2;
      if (t.completed) out_s[t.fire] = std::max(out_s[t.fire], t.end_s);
      sprayed[t.fire] += t.quench_s;
    }
    double fer_sum = 0;
    int out = 0;
    for (int j = 0; j < world_.num_fires(); ++j) {
      if (!std::isfinite(first[j])) continue;
      if (run_.state().fires[j].status != FireStatus::out || !std::isfinite(out_s[j])) {
        m.total_quench_time_s += sprayed[j];
        continue;
      }
      m.total_quench_time_s += out_s[j] - first[j];
      m.completion_time_s = std::max(m.completion_time_s, out_s[j]);
      fer_sum += (first_area[j] - world_.initial_area(j)) / world_.initial_area(j);
      ++out;
    }
    m.mean_fer = out > 0 ? fer_sum / out : 0.0;
  }

  // The best static plan that knew every fire and loss in advance, with the budget of all the
  // mission's plans together. It starts from what the mission did (each UAV's completed quenches
  // as a static plan), so that it is never worse than that plan: a heuristic that misses a plan
  // the mission found would otherwise make not knowing look profitable.
  void solve_clairvoyant() {
    const SolveResult r = solve_from(
        options_, world_, rng_, plan_options(options_, static_cast<double>(result_.replans.size())),
        result_.executed_routes(world_.num_uavs()));
    result_.clairvoyant =
        evaluate(world_, checked_plan(world_, r.routes, options_), mission_evaluation(options_))
            .metrics;
  }

  const Scenario& world_;
  ScenarioSpec online_;  // what the planner may know: the mission without its losses
  Rng& rng_;
  const SimulateOptions& options_;
  Execution run_;
  MissionResult result_;
  int known_ = 0;
  int dry_replans_ = 0;
};

}  // namespace

Routes MissionResult::executed_routes(int uavs) const {
  // Per UAV its fires put out, or with supplies sprayed dry, and its stops, merged by time: each
  // list is in time order per UAV. A fire is in one route, the route of the UAV that put it out
  // (or first sprayed it): a plan with supplies has no crews. A landing at a base that ends in a
  // refill is a stop, so a route coming back to a fire has a stop between.
  std::vector<int> owner;
  for (const ExecutedTask& t : tasks) {
    if (t.fire >= static_cast<int>(owner.size())) owner.resize(t.fire + 1, -1);
    if (t.completed || (t.tank_empty && owner[t.fire] < 0)) owner[t.fire] = t.uav;
  }
  std::vector<std::vector<std::pair<double, int>>> timed(uavs);
  for (const ExecutedTask& t : tasks)
    if ((t.completed || t.tank_empty) && owner[t.fire] == t.uav)
      timed[t.uav].emplace_back(t.start_s, t.fire);
  for (const StopVisit& s : stops)
    if (!s.home || s.end_s > s.arrive_s) timed[s.uav].emplace_back(s.arrive_s, stop_item(s.point));
  Routes routes(uavs);
  for (int i = 0; i < uavs; ++i) {
    std::stable_sort(timed[i].begin(), timed[i].end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [t, item] : timed[i]) routes[i].push_back(item);
  }
  return routes;
}

MissionResult simulate(const Scenario& mission, Rng& rng, const SimulateOptions& options) {
  return Simulation(mission, rng, options).run();
}

}  // namespace garst::mission
