#include "garst/schedule/crews.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "garst/util/error.hpp"

namespace garst {
namespace {

constexpr double kNever = INFINITY;

// A UAV's progress through its route.
struct Member {
  std::size_t next = 0;  // the route entry it decides next
  RouteState state;      // where and when it is free, as advance() keeps it
  int at = -1;           // the fire it is spraying, or -1
  int task = -1;         // its open task (in its own list) while it sprays
  double arrive = 0;     // when it reaches routes[uav][next] ...
  double start = 0;      // ... and may begin there (the fire's report, if later)
};

// One fire during the simulation.
struct FireRun {
  int listed = 0;             // route entries naming it
  int to_come = 0;            // those not decided yet
  std::vector<int> present;   // the UAVs spraying it now, in the order they began
  double rate = 0;            // their summed quench rate
  double area = 0, time = 0;  // its area at `time`, once sprayed
  double out_at = kNever;     // when the crew present puts it out, if it can
  bool sprayed = false, closed = false;
  FireOutcome outcome;
  double first_area = 0;  // its area at the first spray
};

// Whether `crew`, spraying `fire` (of area `area` at t) with nobody else to come, puts it out:
// each member leaves at its known loss, and the rest must still finish. Empties `crew` as the
// members leave.
bool crew_finishes(const Scenario& s, int fire, double area, double t, std::vector<int>& crew) {
  const FireModel& model = s.fire_model(fire);
  double time = t;
  while (!crew.empty()) {
    double rate = 0, loss = kNever;
    for (const int u : crew) rate += s.quench_rate(u), loss = std::min(loss, s.lost(u));
    if (!(area < model.critical_area(rate))) return false;
    if (time + model.quench_time(area, rate) <= loss) return true;
    area = model.area_under_mitigation(area, rate, loss - time);
    time = loss;
    std::erase_if(crew, [&](int u) { return s.lost(u) <= loss; });
  }
  return false;
}

// The one pass over a plan with crews (docs/model.md#crews): decisions in time order, each
// either a UAV reaching the next fire of its route or a fire changing (out, or a member lost).
class CrewSimulation {
 public:
  CrewSimulation(const Scenario& s, const Routes& routes, InfeasiblePolicy policy, bool record)
      : s_(s),
        routes_(routes),
        policy_(policy),
        record_(record),
        members_(routes.size()),
        fires_(s.num_fires()),
        tasks_(routes.size()),
        legs_(routes.size()) {
    for (const Route& route : routes)
      for (const int fire : route) ++fires_[fire].listed;
    for (FireRun& f : fires_) f.to_come = f.listed;
    for (std::size_t u = 0; u < routes.size(); ++u) {
      members_[u].state = route_start(s, static_cast<int>(u));
      aim(static_cast<int>(u));
    }
  }

  // False when members wait on each other for ever (a deadlock).
  bool run() {
    while (true) {
      const auto [fire, fire_time] = next_fire_change();
      const auto [uav, uav_time] = next_decision();
      if (fire < 0 && uav < 0) break;
      // A fire that goes out at the moment a UAV arrives is out when it arrives.
      if (fire >= 0 && fire_time <= uav_time)
        change(fire, fire_time);
      else
        decide(uav, uav_time);
    }
    for (const FireRun& f : fires_)
      if (!f.present.empty()) return false;
    return true;
  }

  Objective objective() const {
    Objective o;
    for (int j = 0; j < s_.num_fires(); ++j) {
      const FireOutcome& f = fires_[j].outcome;
      if (f.served) {
        o.total_quench += f.out_s - f.first_spray_s;
      } else {
        ++o.infeasible;
        o.unserved_weight += s_.weight(j);
      }
    }
    return o;
  }

  // The schedule, legs, metrics and crews of the run.
  Evaluation evaluation(double kappa) const {
    Evaluation e;
    e.crews = true;
    for (std::size_t u = 0; u < tasks_.size(); ++u) {
      const int offset = static_cast<int>(e.schedule.size());
      e.schedule.insert(e.schedule.end(), tasks_[u].begin(), tasks_[u].end());
      for (Leg leg : legs_[u]) {
        leg.task += offset;
        e.legs.push_back(leg);
      }
    }
    const Objective o = objective();
    Metrics& m = e.metrics;
    m.infeasible = o.infeasible;
    m.unserved_weight = o.unserved_weight;
    m.total_quench_time_s = o.total_quench;
    m.success = o.infeasible == 0;
    double fer_sum = 0;
    int served = 0;
    for (int j = 0; j < s_.num_fires(); ++j) {
      const FireRun& f = fires_[j];
      e.fires.push_back(f.outcome);
      if (!f.outcome.served) continue;
      m.completion_time_s = std::max(m.completion_time_s, f.outcome.out_s);
      fer_sum += (f.first_area - s_.initial_area(j)) / s_.initial_area(j);
      ++served;
    }
    m.mean_fer = served > 0 ? fer_sum / served : 0.0;
    m.J = o.J(kappa);
    return e;
  }

  // The loop the run stopped in: each waiting UAV, its fire, and a UAV it waits for.
  std::string deadlock_text() const {
    // Every UAV still spraying waits for a member still to come, which is itself spraying
    // somewhere (a travelling UAV would still have a decision to make): follow one such link
    // from any of them until a UAV repeats.
    int uav = -1;
    for (std::size_t u = 0; u < members_.size(); ++u)
      if (members_[u].at >= 0) uav = static_cast<int>(u);
    std::vector<int> path;
    std::vector<char> seen(members_.size(), 0);
    while (uav >= 0 && !seen[uav]) {
      seen[uav] = 1;
      path.push_back(uav);
      uav = awaited(members_[uav].at, uav);
    }
    const auto start = std::find(path.begin(), path.end(), uav);
    std::string text;
    for (auto it = start; it != path.end(); ++it) {
      const int next = it + 1 == path.end() ? uav : *(it + 1);
      text += (it == start ? uav_name(*it) : ", which") + " waits at " +
              fire_name(members_[*it].at) + " for " + uav_name(next);
    }
    return "the crews wait on each other: " + text +
           " (each fire too large for the part of its crew there)";
  }

 private:
  // The next route entry of `uav`: when it would get there, from where it is free.
  void aim(int uav) {
    Member& m = members_[uav];
    if (m.next >= routes_[uav].size()) return;
    const int fire = routes_[uav][m.next];
    m.arrive = arrival(s_, uav, m.state, fire);
    m.start = std::max(m.arrive, s_.appears(fire));
  }

  // When a decision is taken: at the UAV's start there, except that a fire other routes share is
  // never decided before a decision already taken (the pass goes forward). A UAV that does not
  // go to a fire continues from where it was, at the same time, so its next start can lie
  // before the last decision; for a fire of its own that changes nothing anybody has seen.
  double decision_time(int uav) const {
    const Member& m = members_[uav];
    const int fire = routes_[uav][m.next];
    return fires_[fire].listed > 1 ? std::max(m.start, now_) : m.start;
  }

  std::pair<int, double> next_decision() const {
    int best = -1;
    double when = kNever;
    for (std::size_t u = 0; u < members_.size(); ++u) {
      const Member& m = members_[u];
      if (m.at >= 0 || m.next >= routes_[u].size()) continue;
      const double t = decision_time(static_cast<int>(u));
      if (t < when) best = static_cast<int>(u), when = t;
    }
    return {best, when};
  }

  double next_change_of(const FireRun& f) const {
    double t = f.out_at;
    for (const int u : f.present) t = std::min(t, s_.lost(u));
    return t;
  }

  std::pair<int, double> next_fire_change() const {
    int best = -1;
    double when = kNever;
    for (const int fire : active_) {
      const double t = next_change_of(fires_[fire]);
      if (t < when) best = fire, when = t;
    }
    return {best, when};
  }

  // The fire's area at t ≥ its last change: free growth until it is first sprayed, then under
  // the crew present.
  double area_at(int fire, double t) const {
    const FireRun& f = fires_[fire];
    if (!f.sprayed) return s_.area_at(fire, t);
    return s_.fire_model(fire).area_under_spray(f.area, f.rate, t - f.time);
  }

  void settle(int fire, double t) {
    FireRun& f = fires_[fire];
    if (!f.sprayed) return;
    f.area = area_at(fire, t);
    f.time = t;
  }

  // Recomputes the crew's rate and when it puts the fire out (after a member joined or left).
  void crew_changed(int fire) {
    FireRun& f = fires_[fire];
    f.rate = 0;
    for (const int u : f.present) f.rate += s_.quench_rate(u);
    const FireModel& model = s_.fire_model(fire);
    f.out_at = !f.present.empty() && f.area < model.critical_area(f.rate)
                   ? f.time + model.quench_time(f.area, f.rate)
                   : kNever;
    note_change(fire, f.time, f.area, f.rate);
  }

  // Records a change of the crew present; changes at one moment are one change.
  void note_change(int fire, double t, double area, double rate) {
    if (!record_) return;
    std::vector<SprayChange>& changes = fires_[fire].outcome.spray_changes;
    if (!changes.empty() && changes.back().t_s == t) changes.pop_back();
    changes.push_back({t, area, rate});
  }

  // Whether the crew present (and `joining`, if ≥ 0) puts the fire out from t, when nobody else
  // is to come: each member leaves at its known loss, and the rest must still finish.
  bool finishes(int fire, double t, int joining) const {
    std::vector<int>& crew = crew_scratch_;  // a copy, reused across calls
    crew.assign(fires_[fire].present.begin(), fires_[fire].present.end());
    if (joining >= 0) crew.push_back(joining);
    return crew_finishes(s_, fire, area_at(fire, t), t, crew);
  }

  void decide(int uav, double t) {
    now_ = std::max(now_, t);
    Member& m = members_[uav];
    const int fire = routes_[uav][m.next];
    FireRun& f = fires_[fire];
    settle(fire, t);
    --f.to_come;
    const bool can_join = !f.closed && s_.lost(uav) > t;
    bool goes = false;
    if (can_join && !f.sprayed && f.to_come == 0 && t == m.start) {
      // Alone on a fresh fire: the single-UAV task, to the bit (evaluator.hpp).
      const TaskStep step = task_on_arrival(s_, uav, fire, m.arrive);
      if (step.feasible) {
        join(uav, fire, t);
        f.out_at = t + step.quench;
        goes = true;
      }
    } else if (can_join) {
      goes = f.to_come > 0 || finishes(fire, t, uav);
      if (goes) join(uav, fire, t);
    }
    if (goes) return;
    stay_away(uav, fire, t);
    if (!f.closed && f.to_come == 0 && (f.present.empty() || !finishes(fire, t, -1)))
      abandon(fire, t);
  }

  void join(int uav, int fire, double t) {
    Member& m = members_[uav];
    FireRun& f = fires_[fire];
    if (!f.sprayed) {
      f.sprayed = true;
      f.area = f.first_area = s_.area_at(fire, t);
      f.time = t;
      f.outcome.first_spray_s = t;
    }
    if (f.present.empty()) active_.push_back(fire);
    f.present.push_back(uav);
    // The crew is for the record; the objective reads only when the fire is out.
    if (record_ &&
        std::find(f.outcome.crew.begin(), f.outcome.crew.end(), uav) == f.outcome.crew.end())
      f.outcome.crew.push_back(uav);
    crew_changed(fire);
    m.at = fire;
    if (record_) {
      legs_[uav].push_back({uav, m.state.at, Place::at_fire(fire), m.state.free, m.arrive,
                            static_cast<int>(tasks_[uav].size())});
      m.task = static_cast<int>(tasks_[uav].size());
      tasks_[uav].push_back({uav, fire, t, f.area, 0, t, false, m.arrive});
    }
  }

  // The UAV does not go (docs/model.md#crews): under skip its route goes on from where it was,
  // at the same time; under visit it flies there and goes on from the fire.
  void stay_away(int uav, int fire, double t) {
    Member& m = members_[uav];
    if (record_) {
      if (flies_to({}, policy_))
        legs_[uav].push_back({uav, m.state.at, Place::at_fire(fire), m.state.free, m.arrive,
                              static_cast<int>(tasks_[uav].size())});
      tasks_[uav].push_back({uav, fire, t, area_at(fire, t), 0, t, false, m.arrive});
    }
    if (flies_to({}, policy_)) m.state = {Place::at_fire(fire), t};
    ++m.next;
    aim(uav);
  }

  // `uav` stops spraying `fire` at t: the fire is out (served), it is lost, or its crew gives up.
  void leave(int uav, int fire, double t, bool served) {
    Member& m = members_[uav];
    if (record_) {
      Task& task = tasks_[uav][m.task];
      task.end_s = t;
      task.quench_s = t - task.start_s;
      task.feasible = served;
    }
    std::erase(fires_[fire].present, uav);
    m.at = -1;
    m.state = {Place::at_fire(fire), t};
    ++m.next;
    aim(uav);
  }

  void close(int fire) {
    fires_[fire].closed = true;
    std::erase(active_, fire);
  }

  // The members present leave at t and the fire is unserved.
  void abandon(int fire, double t) {
    FireRun& f = fires_[fire];
    while (!f.present.empty()) leave(f.present.front(), fire, t, false);  // each in its order
    if (f.sprayed && record_) note_change(fire, t, area_at(fire, t), 0);
    close(fire);
  }

  void change(int fire, double t) {
    now_ = std::max(now_, t);
    FireRun& f = fires_[fire];
    if (f.out_at <= next_change_of(f)) {  // out (a loss at the same moment comes after)
      f.outcome.served = true;
      f.outcome.out_s = t;
      while (!f.present.empty()) leave(f.present.front(), fire, t, true);
      note_change(fire, t, 0, 0);
      close(fire);
      return;
    }
    settle(fire, t);
    scratch_.assign(f.present.begin(), f.present.end());  // leave() changes f.present
    for (const int u : scratch_)
      if (s_.lost(u) <= t) leave(u, fire, t, false);
    crew_changed(fire);
    if (f.to_come == 0 && (f.present.empty() || !finishes(fire, t, -1))) abandon(fire, t);
  }

  // A UAV still to come to `fire` other than `uav`, or -1: its undecided route entries (past the
  // fire it is spraying, if it is) name the fire.
  int awaited(int fire, int uav) const {
    for (std::size_t u = 0; u < members_.size(); ++u) {
      const Member& m = members_[u];
      if (static_cast<int>(u) == uav) continue;
      const Route& route = routes_[u];
      const std::size_t undecided = m.next + (m.at >= 0 ? 1 : 0);
      if (std::find(route.begin() + static_cast<std::ptrdiff_t>(std::min(undecided, route.size())),
                    route.end(), fire) != route.end())
        return static_cast<int>(u);
    }
    return -1;
  }

  // Ids, which the scenario fills for every UAV and fire (model/ids.hpp).
  const std::string& uav_name(int uav) const { return s_.spec().uavs[uav].id; }
  const std::string& fire_name(int fire) const { return s_.spec().fires[fire].id; }

  const Scenario& s_;
  const Routes& routes_;
  InfeasiblePolicy policy_;
  bool record_;
  double now_ = 0;
  std::vector<Member> members_;
  std::vector<FireRun> fires_;
  std::vector<int> active_;                // fires with a crew present
  std::vector<int> scratch_;               // a copy of a crew, reused
  mutable std::vector<int> crew_scratch_;  // finishes()'s, reused
  std::vector<std::vector<Task>> tasks_;
  std::vector<std::vector<Leg>> legs_;
};

// The objective of a plan with crews, simulated only where crews couple the routes
// (crew_objective): the pass of CrewSimulation without its records, to the bit.
//
// A route entry naming a fire no other route names (a free entry) depends on its UAV alone: the
// pass takes it at the UAV's own start there, whatever else happens, and it is the single-UAV
// task (CrewSimulation::decide()). So each UAV runs through its free entries at once, and the
// pass in time order is kept only for the entries of fires several routes name (coupled) and the
// changes of those fires. What the pass shares between routes is its clock, now_: a coupled
// entry is decided at max(start, now_). That is the UAV's own clock here: the latest of its own
// steps (decisions and leaves) so far. Why: the pass takes the earliest step first, so from a
// UAV's last step on nothing later than its own next decision time is taken before that
// decision (now_ cannot pass it), and every step of the UAV but a free one taken "at the same
// time" after a skip (which leaves now_ where it is) comes at now_ or later; so now_ after each
// step of a UAV is the latest of that UAV's own steps. The steps on coupled fires are then taken
// in the same order as the pass takes them (its ties too: a fire's change before a decision at
// the same time, UAVs by index), and they read nothing a free entry changes.
class CoupledRun {
 public:
  // False when members wait on each other for ever (a deadlock).
  bool run(const Scenario& s, const Routes& routes, InfeasiblePolicy policy) {
    start(s, routes, policy);
    while (true) {
      int fire = -1, uav = -1;
      double fire_time = kNever, uav_time = kNever;
      for (const int j : active_) {
        const double t = next_change_of(fires_[j]);
        if (t < fire_time) fire = j, fire_time = t;
      }
      for (std::size_t u = 0; u < members_.size(); ++u) {
        const Member& m = members_[u];
        if (m.at >= 0 || m.next >= (*routes_)[u].size()) continue;
        const double t = std::max(m.start, m.clock);
        if (t < uav_time) uav = static_cast<int>(u), uav_time = t;
      }
      if (fire < 0 && uav < 0) break;
      if (fire >= 0 && fire_time <= uav_time)
        change(fire, fire_time);
      else
        decide(uav, uav_time);
    }
    for (const int j : coupled_)
      if (!fires_[j].present.empty()) return false;
    return true;
  }

  Objective objective() const {
    Objective o;
    for (int j = 0; j < s_->num_fires(); ++j) {
      if (served_[j]) {
        o.total_quench += quench_[j];
      } else {
        ++o.infeasible;
        o.unserved_weight += s_->weight(j);
      }
    }
    return o;
  }

 private:
  struct Member {
    std::size_t next = 0;  // the route entry it decides next
    RouteState state;      // where and when it is free
    double clock = 0;      // the latest of its own steps (the pass's now_ after them)
    int at = -1;           // the coupled fire it is spraying, or -1
    double arrive = 0;     // when it reaches routes[uav][next] (a coupled entry) ...
    double start = 0;      // ... and may begin there
  };
  // A fire that several routes name.
  struct Fire {
    int to_come = 0;
    std::vector<int> present;  // kept across runs: its capacity is reused
    double rate = 0, area = 0, time = 0, out_at = kNever, first_spray = 0;
    bool sprayed = false, closed = false;
  };

  void start(const Scenario& s, const Routes& routes, InfeasiblePolicy policy) {
    s_ = &s;
    routes_ = &routes;
    policy_ = policy;
    const std::size_t n = static_cast<std::size_t>(s.num_fires());
    listed_.assign(n, 0);
    served_.assign(n, 0);
    quench_.resize(n);
    if (fires_.size() < n) fires_.resize(n);
    coupled_.clear();
    active_.clear();
    for (const Route& route : routes)
      for (const int fire : route)
        if (++listed_[fire] == 2) coupled_.push_back(fire);
    for (const int j : coupled_) {
      Fire& f = fires_[j];
      f.to_come = listed_[j];
      f.present.clear();
      f.rate = f.area = f.time = f.first_spray = 0;
      f.out_at = kNever;
      f.sprayed = f.closed = false;
    }
    members_.assign(routes.size(), Member{});
    for (std::size_t u = 0; u < routes.size(); ++u) {
      Member& m = members_[u];
      m.state = route_start(s, static_cast<int>(u));
      run_free(static_cast<int>(u));
    }
  }

  // Takes the UAV's free entries from its next one on, each the single-UAV task at its own start
  // (as CrewSimulation::decide() does for them), up to its next coupled entry, which it aims at.
  void run_free(int uav) {
    Member& m = members_[uav];
    const Route& route = (*routes_)[uav];
    const Scenario& s = *s_;
    for (; m.next < route.size(); ++m.next) {
      const int fire = route[m.next];
      if (listed_[fire] > 1) {
        m.arrive = arrival(s, uav, m.state, fire);
        m.start = std::max(m.arrive, s.appears(fire));
        return;
      }
      const TaskStep step = task_on_arrival(s, uav, fire, arrival(s, uav, m.state, fire));
      m.clock = std::max(m.clock, step.start);
      if (s.lost(uav) > step.start && step.feasible) {
        const double out = step.start + step.quench;
        served_[fire] = 1;
        quench_[fire] = out - step.start;
        m.state = {Place::at_fire(fire), out};
        m.clock = std::max(m.clock, out);
      } else if (policy_ == InfeasiblePolicy::visit) {
        m.state = {Place::at_fire(fire), step.start};
      }
    }
  }

  double next_change_of(const Fire& f) const {
    double t = f.out_at;
    for (const int u : f.present) t = std::min(t, s_->lost(u));
    return t;
  }

  double area_at(int fire, double t) const {
    const Fire& f = fires_[fire];
    if (!f.sprayed) return s_->area_at(fire, t);
    return s_->fire_model(fire).area_under_spray(f.area, f.rate, t - f.time);
  }

  void settle(int fire, double t) {
    Fire& f = fires_[fire];
    if (!f.sprayed) return;
    f.area = area_at(fire, t);
    f.time = t;
  }

  void crew_changed(int fire) {
    Fire& f = fires_[fire];
    f.rate = 0;
    for (const int u : f.present) f.rate += s_->quench_rate(u);
    const FireModel& model = s_->fire_model(fire);
    f.out_at = !f.present.empty() && f.area < model.critical_area(f.rate)
                   ? f.time + model.quench_time(f.area, f.rate)
                   : kNever;
  }

  bool finishes(int fire, double t, int joining) {
    std::vector<int>& crew = crew_scratch_;
    crew.assign(fires_[fire].present.begin(), fires_[fire].present.end());
    if (joining >= 0) crew.push_back(joining);
    return crew_finishes(*s_, fire, area_at(fire, t), t, crew);
  }

  // Whether the crew present and `joining` cannot shrink the fire at any moment from its last
  // change on: a fire under a weak spray (or none) only grows, and the area under it is never
  // below its last area (the bisection's root is at least sqrt of it; 1e-14 covers the squaring),
  // so finishes() would refuse it, with `joining` and without.
  bool too_large_for_all(int fire, int joining) const {
    const Fire& f = fires_[fire];
    if (!f.sprayed) return false;
    const FireModel& model = s_->fire_model(fire);
    if (f.area < model.critical_area(f.rate)) return false;  // it shrinks
    double rate = 0;                                         // summed as finishes() sums it
    for (const int u : f.present) rate += s_->quench_rate(u);
    rate += s_->quench_rate(joining);
    return !(f.area * (1 - 1e-14) < model.critical_area(rate));
  }

  void decide(int uav, double t) {
    Member& m = members_[uav];
    m.clock = std::max(m.clock, t);
    const int fire = (*routes_)[uav][m.next];
    Fire& f = fires_[fire];
    // The area now matters only to a fire still open, and not to one the last member finds too
    // large for the whole crew whatever it is now: that one is given up.
    const bool given_up = !f.closed && f.to_come == 1 && too_large_for_all(fire, uav);
    if (!f.closed && !given_up) settle(fire, t);
    --f.to_come;
    const bool can_join = !f.closed && !given_up && s_->lost(uav) > t;
    if (can_join && !f.sprayed && f.to_come == 0 && t == m.start) {
      const TaskStep step = task_on_arrival(*s_, uav, fire, m.arrive);
      if (step.feasible) {
        join(uav, fire, t, false);
        f.out_at = t + step.quench;
        return;
      }
    } else if (can_join && (f.to_come > 0 || finishes(fire, t, uav))) {
      join(uav, fire, t, true);
      return;
    }
    if (policy_ == InfeasiblePolicy::visit) m.state = {Place::at_fire(fire), t};
    ++m.next;
    run_free(uav);
    if (!f.closed && f.to_come == 0 && (given_up || f.present.empty() || !finishes(fire, t, -1)))
      abandon(fire, t);
  }

  // `changed`: recompute the crew's out time (the single-UAV task sets its own).
  void join(int uav, int fire, double t, bool changed) {
    Fire& f = fires_[fire];
    if (!f.sprayed) {
      f.sprayed = true;
      f.area = s_->area_at(fire, t);
      f.time = t;
      f.first_spray = t;
    }
    if (f.present.empty()) active_.push_back(fire);
    f.present.push_back(uav);
    if (changed) {
      crew_changed(fire);
    } else {
      f.rate = s_->quench_rate(uav);  // 0 + φq, as crew_changed() sums it
    }
    members_[uav].at = fire;
  }

  void leave(int uav, int fire, double t) {
    Member& m = members_[uav];
    std::erase(fires_[fire].present, uav);
    m.at = -1;
    m.state = {Place::at_fire(fire), t};
    m.clock = std::max(m.clock, t);
    ++m.next;
    run_free(uav);
  }

  void close(int fire) {
    fires_[fire].closed = true;
    std::erase(active_, fire);
  }

  void abandon(int fire, double t) {
    Fire& f = fires_[fire];
    while (!f.present.empty()) leave(f.present.front(), fire, t);
    close(fire);
  }

  void change(int fire, double t) {
    Fire& f = fires_[fire];
    if (f.out_at <= next_change_of(f)) {
      served_[fire] = 1;
      quench_[fire] = t - f.first_spray;
      while (!f.present.empty()) leave(f.present.front(), fire, t);
      close(fire);
      return;
    }
    settle(fire, t);
    scratch_.assign(f.present.begin(), f.present.end());
    for (const int u : scratch_)
      if (s_->lost(u) <= t) leave(u, fire, t);
    crew_changed(fire);
    if (f.to_come == 0 && (f.present.empty() || !finishes(fire, t, -1))) abandon(fire, t);
  }

  const Scenario* s_ = nullptr;
  const Routes* routes_ = nullptr;
  InfeasiblePolicy policy_ = InfeasiblePolicy::skip;
  std::vector<Member> members_;
  std::vector<int> listed_;     // per fire: the route entries naming it
  std::vector<char> served_;    // per fire
  std::vector<double> quench_;  // per fire served: out − first spray
  std::vector<Fire> fires_;     // per fire; only the coupled ones are used
  std::vector<int> coupled_;    // the fires several routes name
  std::vector<int> active_;     // coupled fires with a crew present
  std::vector<int> scratch_, crew_scratch_;
};

// One per thread, so that a run allocates nothing once its buffers have grown.
CoupledRun& coupled_run() {
  thread_local CoupledRun run;
  return run;
}

}  // namespace

bool has_crews(const Scenario& s, const Routes& routes) {
  // A fire named again by the same route is a visit after a refill, not a crew.
  std::vector<int> route_of(s.num_fires(), -1);
  for (int i = 0; i < static_cast<int>(routes.size()); ++i)
    for (const int fire : routes[i]) {
      if (is_stop(fire)) continue;
      if (route_of[fire] >= 0 && route_of[fire] != i) return true;
      route_of[fire] = i;
    }
  return false;
}

Evaluation evaluate_crews(const Scenario& s, const Routes& routes,
                          const EvaluationOptions& options) {
  CrewSimulation run(s, routes, options.policy, true);
  if (!run.run()) throw InputError("routes: " + run.deadlock_text());
  Evaluation e = run.evaluation(options.kappa);
  if (options.fire_outcomes)
    describe_fires(s, routes, e);
  else
    e.fires.clear();
  return e;
}

Objective crew_objective(const Scenario& s, const Routes& routes, InfeasiblePolicy policy) {
  CoupledRun& run = coupled_run();
  if (!run.run(s, routes, policy)) return deadlocked_objective(s);
  return run.objective();
}

std::optional<std::string> crew_deadlock(const Scenario& s, const Routes& routes,
                                         InfeasiblePolicy policy) {
  if (!has_crews(s, routes) || coupled_run().run(s, routes, policy)) return std::nullopt;
  CrewSimulation run(s, routes, policy, false);  // the full pass, for the loop's names
  if (run.run()) return std::nullopt;
  return run.deadlock_text();
}

void describe_fires(const Scenario& s, const Routes& routes, Evaluation& e) {
  if (e.fires.empty()) {
    e.fires.resize(s.num_fires());
    for (const Task& t : e.schedule) {
      if (!t.feasible) continue;
      FireOutcome& f = e.fires[t.fire];
      f.crew = {t.uav};
      f.served = true;
      f.first_spray_s = t.start_s;
      f.out_s = t.end_s;
    }
  }
  std::vector<char> sent(s.num_fires(), 0);
  for (const Route& route : routes)
    for (const int fire : route)
      if (!is_stop(fire)) sent[fire] = 1;
  for (int j = 0; j < s.num_fires(); ++j) {
    FireOutcome& f = e.fires[j];
    f.smallest_team = s.smallest_team(j);
    if (f.served) continue;
    f.reason = f.smallest_team == 0 ? UnservedReason::out_of_reach
               : sent[j]            ? UnservedReason::too_large
                                    : UnservedReason::not_sent;
  }
}

}  // namespace garst
