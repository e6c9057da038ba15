// The mission simulator (mission/simulator.hpp) against derivations written here, not its code:
// a replay of every executed mission (where and when each flight goes, each fire's area through
// time by the closed-form growth and an RK4 integration of the mitigation equation), solve's
// plan when nothing happens, the clairvoyant optimum as a bound, and re-planning against
// never re-planning over a fixed set of seeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "garst/mission/simulator.hpp"
#include "garst/solvers/solver.hpp"
#include "mission/dynamic_scenarios.hpp"
#include "mission/mission_physics.hpp"

namespace garst::mission {
namespace {

using test::dynamic_scenario;
using test::DynamicOptions;
using test::grown;
using test::Mitigation;
using test::mitigation;

constexpr double kTime = 1e-6;  // s: slack of time comparisons

// ---- The replay of an executed mission ----

Point position_of_fire(const Scenario& s, int fire) {
  return {s.spec().fires[fire].x, s.spec().fires[fire].y};
}

double distance(const Point& a, const Point& b) { return std::hypot(b[0] - a[0], b[1] - a[1]); }

// `p` lies on the segment from `a` to `b` (to rounding).
bool on_segment(const Point& a, const Point& b, const Point& p) {
  const double ab = distance(a, b), ap = distance(a, p);
  const double cross = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
  const double scale = std::max(1.0, ab);
  if (ab == 0) return ap <= 1e-6;
  return std::abs(cross) <= 1e-6 * scale * scale && ap <= ab + 1e-6 * scale &&
         distance(p, b) <= ab + 1e-6 * scale;
}

std::vector<const ExecutedTask*> tasks_where(const MissionResult& r,
                                             bool (*keep)(const ExecutedTask&, int), int index) {
  std::vector<const ExecutedTask*> out;
  for (const ExecutedTask& t : r.tasks)
    if (keep(t, index)) out.push_back(&t);
  std::stable_sort(out.begin(), out.end(), [](const ExecutedTask* a, const ExecutedTask* b) {
    return a->start_s < b->start_s;
  });
  return out;
}

bool of_uav(const ExecutedTask& t, int uav) { return t.uav == uav; }
bool of_fire(const ExecutedTask& t, int fire) { return t.fire == fire; }

// One flight leg against where and when the UAV was; moves `at` and `free` to its end.
void replay_flight(const Scenario& w, const Flight& f, Point& at, double& free) {
  const double lost = w.lost(f.uav);
  EXPECT_NEAR(f.from[0], at[0], 1e-6 * std::max(1.0, std::abs(at[0])));
  EXPECT_NEAR(f.from[1], at[1], 1e-6 * std::max(1.0, std::abs(at[1])));
  EXPECT_GE(f.depart_s, free - kTime) << "left before it was free";
  EXPECT_GE(f.depart_s, w.appears(f.fire) - kTime) << "flew to a fire not yet reported";
  EXPECT_LT(f.depart_s, lost) << "flew after it was lost";
  EXPECT_LE(f.arrive_s, lost + kTime);
  const double length = distance(f.from, f.to);
  EXPECT_NEAR(length, w.speed(f.uav) * (f.arrive_s - f.depart_s), 1e-6 * std::max(1.0, length));
  const Point fire = position_of_fire(w, f.fire);
  if (f.diverted || f.lost) {
    EXPECT_TRUE(on_segment(f.from, fire, f.to)) << "a cut leg off the line to its fire";
    EXPECT_FALSE(f.diverted && f.lost);
    if (f.lost) {
      EXPECT_NEAR(f.arrive_s, lost, kTime);
    }
  } else {
    EXPECT_NEAR(distance(f.to, fire), 0.0, 1e-6 * std::max(1.0, length)) << "ended off its fire";
  }
  at = f.to;
  free = f.arrive_s;
}

// Per UAV: flights and quenches in time order, each starting where and when the last ended.
void replay_uav(const Scenario& w, const MissionResult& r, int uav) {
  SCOPED_TRACE("uav " + std::to_string(uav));
  std::vector<const Flight*> flights;
  for (const Flight& f : r.flights)
    if (f.uav == uav) flights.push_back(&f);
  std::stable_sort(flights.begin(), flights.end(),
                   [](const Flight* a, const Flight* b) { return a->depart_s < b->depart_s; });
  const std::vector<const ExecutedTask*> tasks = tasks_where(r, of_uav, uav);
  Point at = {w.spec().uavs[uav].x, w.spec().uavs[uav].y};
  double free = w.available(uav);
  std::size_t next = 0;
  bool lost_seen = false;
  for (const Flight* f : flights) {
    EXPECT_FALSE(lost_seen) << "a flight after the loss";
    replay_flight(w, *f, at, free);
    lost_seen = lost_seen || f->lost;
    if (f->diverted || f->lost) continue;
    // A leg that reaches its fire ends in a quench of that fire: the UAV's next task.
    ASSERT_LT(next, tasks.size()) << "a flight to fire " << f->fire << " without its quench";
    const ExecutedTask& t = *tasks[next++];
    EXPECT_EQ(t.fire, f->fire);
    EXPECT_GE(t.start_s, f->arrive_s - kTime) << "quench before the UAV arrived";
    EXPECT_LT(t.start_s, w.lost(uav)) << "quench after the loss";
    EXPECT_NEAR(t.end_s, t.start_s + t.quench_s, kTime);
    if (t.completed) {
      EXPECT_LE(t.end_s, w.lost(uav) + kTime);
    } else {
      EXPECT_NEAR(t.end_s, w.lost(uav), kTime) << "unfinished, but not by the loss";
      lost_seen = true;
    }
    at = position_of_fire(w, t.fire);
    free = t.end_s;
  }
  EXPECT_EQ(next, tasks.size()) << "a quench with no flight to it";
}

// Per fire: its area through time, replayed from its report, against every task on it.
void replay_fire(const Scenario& w, const MissionResult& r, int fire) {
  SCOPED_TRACE("fire " + std::to_string(fire));
  double area = w.initial_area(fire), since = w.appears(fire);
  double slack = 1e-9 * area;  // how far the replayed area may be from the exact one
  int completed = 0;
  bool first = true;
  for (const ExecutedTask* t : tasks_where(r, of_fire, fire)) {
    EXPECT_EQ(completed, 0) << "a quench of a fire already out";
    EXPECT_GE(t->start_s, since - kTime) << "before the report, or during another quench";
    const double expected = grown(area, w.spread_rate(fire), t->start_s - since);
    // An error e in A is at most sqrt(e) in sqrt(A), which growth carries on unchanged.
    const double tolerance = 1e-9 * expected + slack + 2 * std::sqrt(expected * slack);
    EXPECT_NEAR(t->start_area_m2, expected, tolerance);
    EXPECT_LT(t->start_area_m2, w.critical_area(t->uav, fire)) << "started past A_c";
    if (first) {  // a fire never quenched: its deadline is the scenario's
      EXPECT_LT(t->start_s, w.deadline(t->uav, fire)) << "started at or after the deadline";
    }
    first = false;
    const Mitigation ode = mitigation(w, t->uav, fire);
    if (t->completed) {
      const double q = ode.time_to_out(t->start_area_m2, 4000);
      EXPECT_NEAR(t->quench_s, q, 1e-6 * q);
      ++completed;
      area = 0;
    } else {
      area = ode.area_after(t->start_area_m2, t->quench_s, 20000);
      slack = 1e-6 * t->start_area_m2;  // the RK4 of A(τ) holds to this (test_physics.cpp)
    }
    since = t->end_s;
  }
  const bool out = completed == 1;
  EXPECT_EQ(r.final_status[fire] == FireStatus::out, out);
  if (!out) {
    EXPECT_EQ(r.final_status[fire], FireStatus::escaped);
  }
}

void replay(const Scenario& w, const MissionResult& r) {
  for (int i = 0; i < w.num_uavs(); ++i) replay_uav(w, r, i);
  ASSERT_EQ(r.final_status.size(), static_cast<std::size_t>(w.num_fires()));
  for (int j = 0; j < w.num_fires(); ++j) replay_fire(w, r, j);
  int not_out = 0;
  for (const FireStatus s : r.final_status) not_out += s == FireStatus::out ? 0 : 1;
  double quench = 0;
  for (const ExecutedTask& t : r.tasks) quench += t.quench_s;
  EXPECT_EQ(r.metrics.infeasible, not_out);
  EXPECT_EQ(r.metrics.success, not_out == 0);
  EXPECT_NEAR(r.metrics.total_quench_time_s, quench, 1e-9 * std::max(1.0, quench));
}

// Fire and UAV counts and φs drawn (from `seed`) in the given ranges.
DynamicOptions random_size(std::uint64_t seed, std::array<int, 2> fires, std::array<int, 2> uavs,
                           std::array<double, 2> spread_rate) {
  Rng draw(seed);
  DynamicOptions o;
  o.base.fires = draw.uniform_int(fires[0], fires[1]);
  o.base.uavs = draw.uniform_int(uavs[0], uavs[1]);
  o.base.spread_rate = draw.uniform(spread_rate[0], spread_rate[1]);
  return o;
}

struct Config {
  const char* solver;
  ReplanPolicy policy;
  OptionMap options;
};

// A small budget for the searching solvers: the replay checks execution, not plan quality.
const std::vector<Config>& replay_configs() {
  static const std::vector<Config> configs = {
      {"memetic", ReplanPolicy::reoptimise, {{"max_iterations", 300}, {"initial", 4}}},
      {"greedy", ReplanPolicy::reoptimise, {}},
      {"memetic", ReplanPolicy::insert, {{"max_iterations", 300}, {"initial", 4}}},
      {"greedy", ReplanPolicy::none, {}},
      {"cbba", ReplanPolicy::reoptimise, {}},
      {"garst", ReplanPolicy::reoptimise, {{"generations", 10}, {"population", 20}}},
  };
  return configs;
}

TEST(SimulatorReplay, EveryExecutedMissionFollowsFromThePhysics) {
  int partial = 0, diverted = 0, late_tasks = 0;
  for (std::uint64_t seed = 1; seed <= 96; ++seed) {
    DynamicOptions o = random_size(1000 + seed, {4, 18}, {1, 5}, {0.04, 0.1});
    o.late_uav_share = 0.3;
    o.loss_probability = 0.6;
    const Scenario world(dynamic_scenario(o, seed));
    const Config& c = replay_configs()[seed % replay_configs().size()];
    SimulateOptions so;
    so.solver = c.solver;
    so.solver_options = c.options;
    so.replan = c.policy;
    so.clairvoyant = false;
    Rng rng(seed);
    const MissionResult r = simulate(world, rng, so);
    SCOPED_TRACE("seed " + std::to_string(seed) + ", " + c.solver + " " + policy_name(c.policy));
    replay(world, r);
    for (const ExecutedTask& t : r.tasks) partial += t.completed ? 0 : 1;
    for (const ExecutedTask& t : r.tasks) late_tasks += world.appears(t.fire) > 0 ? 1 : 0;
    for (const Flight& f : r.flights) diverted += f.diverted ? 1 : 0;
  }
  // The set must exercise what the replay is about.
  EXPECT_GT(partial, 2);
  EXPECT_GT(diverted, 5);
  EXPECT_GT(late_tasks, 50);
}

// A hand-built loss mid-quench: one UAV, one fire 100 m away; the UAV is lost half-way through
// the quench, a second UAV released later takes the fire and must find it regrown from the area
// the first left.
TEST(SimulatorReplay, ALossDuringAQuenchLeavesTheFireToRegrowFromWhatIsLeft) {
  ScenarioSpec s;
  s.spread_rate = 0.07;
  s.uavs.resize(2);             // both start at (0, 0)
  s.uavs[1].available_s = 200;  // the second UAV is released only after the loss
  s.fires.resize(1);
  s.fires[0].x = 100;
  s.fires[0].initial_area = 300;
  // The first arrives at 5 s; a 300 m² fire takes about 20 s, so 12 s is mid-quench.
  s.uavs[0].lost_s = 12;
  const Scenario world(s);
  SimulateOptions so;
  so.solver = "greedy";
  so.clairvoyant = false;
  Rng rng(1);
  const MissionResult r = simulate(world, rng, so);
  replay(world, r);
  ASSERT_EQ(r.tasks.size(), 2u);
  EXPECT_FALSE(r.tasks[0].completed);
  EXPECT_NEAR(r.tasks[0].start_s, 5.0, 1e-12);
  EXPECT_NEAR(r.tasks[0].quench_s, 7.0, 1e-12);
  EXPECT_TRUE(r.tasks[1].completed);
  EXPECT_EQ(r.tasks[1].uav, 1);
  // The second UAV leaves at 200 s and flies 100 m at 20 m/s.
  EXPECT_NEAR(r.tasks[1].start_s, 205.0, 1e-9);
  EXPECT_EQ(r.final_status[0], FireStatus::out);
}

// ---- With nothing happening, the mission is solve's plan ----

// The fires each UAV puts out, in order: the routes of a mission.
Routes executed_routes(const MissionResult& r, int uavs) {
  Routes out(uavs);
  std::vector<const ExecutedTask*> tasks;
  for (const ExecutedTask& t : r.tasks) tasks.push_back(&t);
  std::stable_sort(tasks.begin(), tasks.end(), [](const ExecutedTask* a, const ExecutedTask* b) {
    return a->start_s < b->start_s;
  });
  for (const ExecutedTask* t : tasks)
    if (t->completed) out[t->uav].push_back(t->fire);
  return out;
}

// The fires of `routes` the schedule serves, in order: what executing the plan puts out.
Routes served_routes(const Scenario& s, const Routes& routes) {
  Routes out(routes.size());
  for (const Task& t : evaluate(s, routes).schedule)
    if (t.feasible) out[t.uav].push_back(t.fire);
  return out;
}

// Every UAV lost, and fires still to come: the re-plans have nothing to plan with, every solver
// is spared an empty problem, and the mission ends with those fires never put out.
TEST(SimulatorReplay, AMissionWithEveryUavLostEnds) {
  for (const std::string& solver : solver_names()) {
    ScenarioSpec s;
    s.uavs.resize(2);
    s.uavs[0].lost_s = 30;
    s.uavs[1].lost_s = 40;
    s.fires.resize(3);
    for (int j = 0; j < 3; ++j) {
      s.fires[j].x = 3000.0 * (j + 1);  // 150 s or more away: lost on the way
      s.fires[j].initial_area = 100;
    }
    s.fires[2].appears_s = 100;  // reported when no UAV is left
    const Scenario world(s);
    SimulateOptions so;
    so.solver = solver;
    Rng rng(1);
    const MissionResult r = simulate(world, rng, so);
    replay(world, r);
    EXPECT_EQ(r.metrics.infeasible, 3) << solver;  // no UAV reaches a fire before it is lost
    ASSERT_EQ(r.replans.size(), 4u) << solver;     // start, two losses, the late fire
    // With no UAV left every burning fire has escaped: nothing is planned.
    EXPECT_EQ(r.replans.back().planned_fires, 0) << solver;
    EXPECT_TRUE(r.tasks.empty()) << solver;
  }
}

TEST(SimulatorStatic, WithNoEventTheMissionIsSolvesPlan) {
  for (const char* solver : {"memetic", "greedy", "garst", "cbba", "random", "exact"}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE(std::string(solver) + ", seed " + std::to_string(seed));
      DynamicOptions o;
      o.base.fires = 7;
      o.base.uavs = 3;
      o.base.spread_rate = 0.09;  // some fires out of reach: solve's routes then hold skips
      o.late_share = 0;
      o.late_uav_share = 0.5;
      const Scenario world(dynamic_scenario(o, seed));
      SimulateOptions so;
      so.solver = solver;
      so.clairvoyant = false;
      Rng mission_rng(seed), solve_rng(seed);
      const MissionResult r = simulate(world, mission_rng, so);
      const SolveResult plan = make_solver(solver)->solve(world, solve_rng, {});
      EXPECT_EQ(executed_routes(r, world.num_uavs()), served_routes(world, plan.routes));
      EXPECT_EQ(r.replans.size(), 1u);
      EXPECT_TRUE(r.flights.size() == r.tasks.size());  // no leg cut short
      const Metrics m = evaluate(world, plan.routes).metrics;
      EXPECT_EQ(r.metrics.infeasible, m.infeasible);
      EXPECT_NEAR(r.metrics.total_quench_time_s, m.total_quench_time_s, 1e-9);
      EXPECT_NEAR(r.metrics.completion_time_s, m.completion_time_s, 1e-9);
    }
  }
}

// ---- Online never beats the clairvoyant optimum ----

// Without losses every executed mission is a static plan played late: its legs are straight or
// bent (a diverted leg turns on the line to a fire, so by the triangle inequality flying
// straight is never later), so the same routes as a static plan start every quench no later,
// on a fire no larger. The exact optimum of the static problem is hence a bound. With losses it
// is not: an unfinished quench (useless to a static plan) can help online (docs/model.md#losses).
TEST(SimulatorClairvoyant, OnlineIsNeverBetterThanTheExactClairvoyantPlan) {
  int compared = 0, worse = 0;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    DynamicOptions o = random_size(2000 + seed, {4, 8}, {2, 3}, {0.06, 0.1});
    o.late_share = 0.5;
    o.appear_until = 600;
    const Scenario world(dynamic_scenario(o, seed));
    Rng solve_rng(seed);
    const Metrics best =
        evaluate(world, make_solver("exact")->solve(world, solve_rng, {}).routes).metrics;
    for (const ReplanPolicy policy :
         {ReplanPolicy::reoptimise, ReplanPolicy::insert, ReplanPolicy::none}) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", " + policy_name(policy));
      SimulateOptions so;
      so.solver = "exact";
      so.replan = policy;
      so.clairvoyant = policy == ReplanPolicy::reoptimise;
      Rng rng(seed);
      const MissionResult r = simulate(world, rng, so);
      EXPECT_GE(r.metrics.infeasible, best.infeasible);
      if (r.metrics.infeasible == best.infeasible) {
        EXPECT_GE(r.metrics.total_quench_time_s, best.total_quench_time_s - 1e-6);
      }
      if (r.clairvoyant) {  // the simulator's own clairvoyant plan is that optimum
        EXPECT_EQ(r.clairvoyant->infeasible, best.infeasible);
        EXPECT_NEAR(r.clairvoyant->total_quench_time_s, best.total_quench_time_s, 1e-6);
      }
      ++compared;
      worse += r.metrics.infeasible > best.infeasible ||
               r.metrics.total_quench_time_s > best.total_quench_time_s + 1e-6;
    }
  }
  EXPECT_EQ(compared, 72);
  EXPECT_GT(worse, 0);  // the set holds missions where not knowing costs something
}

// ---- Re-planning against never re-planning ----

// The paper's scale made dynamic: 5 UAVs, 15 fires at t = 0 and 10 reported in [0, 600) s. At
// φs = 0.08 m/s both policies put out every fire of every instance (nothing to compare); at
// 0.1 m/s a fire or two now and then is out of reach.
Scenario paper_dynamic(std::uint64_t seed) {
  Rng rng(seed);
  GeneratorOptions g;
  g.fires = 25;
  g.uavs = 5;
  g.spread_rate = 0.1;
  ScenarioSpec s = generate_scenario(g, rng);
  for (std::size_t j = 15; j < s.fires.size(); ++j) s.fires[j].appears_s = rng.uniform(0, 600);
  return Scenario(std::move(s));
}

Metrics mission_metrics(const Scenario& world, std::uint64_t seed, ReplanPolicy policy) {
  SimulateOptions so;
  so.solver = "memetic";
  // A small budget: the claim is about the policies, not the search.
  so.solver_options = {{"max_iterations", 150}, {"initial", 4}};
  so.replan = policy;
  so.clairvoyant = false;
  Rng rng(seed);
  return simulate(world, rng, so).metrics;
}

// The mean of `d` and twice its standard error: a one-sided bound that a mean of zero exceeds
// by chance in about 2 % of sets.
std::pair<double, double> mean_and_two_errors(const std::vector<double>& d) {
  double mean = 0, square = 0;
  for (const double x : d) mean += x / static_cast<double>(d.size());
  for (const double x : d) square += (x - mean) * (x - mean);
  const double n = static_cast<double>(d.size());
  return {mean, 2 * std::sqrt(square / (n - 1) / n)};
}

// Paired over the same 60 instances (same seed for both policies). The margin is two standard
// errors of the paired mean, so the test fails when re-optimising is worse than never
// re-planning by more than chance explains on 60 instances, not when both are about equal.
// Measured when written: unserved differs by −0.25 fire per instance (margin 0.15; 59 % of the
// instances tie), and where unserved ties, re-optimising quenches 352 s less (margin 168 s).
TEST(SimulatorPolicies, ReoptimisingIsNotWorseThanNeverReplanningOnAverage) {
  constexpr int kInstances = 60;
  std::vector<double> unserved, quench_when_tied;
  double none_unserved = 0;
  for (std::uint64_t seed = 1; seed <= kInstances; ++seed) {
    const Scenario world = paper_dynamic(seed);
    const Metrics re = mission_metrics(world, seed, ReplanPolicy::reoptimise);
    const Metrics none = mission_metrics(world, seed, ReplanPolicy::none);
    unserved.push_back(re.infeasible - none.infeasible);
    none_unserved += none.infeasible;
    if (re.infeasible == none.infeasible)
      quench_when_tied.push_back(re.total_quench_time_s - none.total_quench_time_s);
  }
  const auto [d_unserved, unserved_margin] = mean_and_two_errors(unserved);
  const auto [d_quench, quench_margin] = mean_and_two_errors(quench_when_tied);
  std::cout << "reoptimise − none: unserved " << d_unserved << " per instance (margin "
            << unserved_margin << "); quench where tied (" << quench_when_tied.size()
            << " instances) " << d_quench << " s (margin " << quench_margin << " s)\n";
  EXPECT_GT(none_unserved, 0) << "a set where every fire is put out compares nothing";
  EXPECT_LE(d_unserved, unserved_margin);
  ASSERT_GE(quench_when_tied.size(), 10u);
  EXPECT_LE(d_quench, quench_margin);
}

}  // namespace
}  // namespace garst::mission
