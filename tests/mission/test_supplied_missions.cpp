// Missions executed with water and batteries (docs/dynamic.md#tank-and-battery-levels), against
// derivations written here: a UAV that runs dry, refills and comes back, checked by the RK4
// physics and the stop times by hand; a fire reported during a dry spray, which must not keep
// the UAV from coming back; the state at three moments of that mission; and, with nothing
// happening, every mission of a random set flying the evaluator's schedule of solve's plan.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "garst/mission/execution.hpp"
#include "garst/mission/simulator.hpp"
#include "garst/solvers/solver.hpp"
#include "mission/dynamic_scenarios.hpp"
#include "mission/mission_physics.hpp"

namespace garst::mission::supplied {  // named: the unity build batches test files together
namespace {

using test::grown;
using test::Mitigation;

// One UAV at base "home" (0, 0) with an 8 s tank; fire a, 200 m², 100 m east, needs about 13 s
// of spraying; a pond 50 m past it refills in 5 s. The plan sprays a dry, refills at the pond
// and comes back: the only way to put a out.
ScenarioSpec pond_scenario() {
  ScenarioSpec s;
  s.spread_rate = 0.05;
  s.bases = {{"home", 0, 0, 30}};
  s.water_points = {{"pond", 150, 0, 5}};
  s.uavs.resize(1);
  s.uavs[0].base = "home";
  s.uavs[0].tank_s = 8;
  s.fires.resize(1);
  s.fires[0].x = 100;
  s.fires[0].initial_area = 200;
  s.fires[0].id = "a";
  return s;
}

MissionResult run(const Scenario& world, std::optional<double> snapshot_at = std::nullopt) {
  SimulateOptions so;
  so.solver = "memetic";
  so.clairvoyant = false;
  so.snapshot_at_s = snapshot_at;
  Rng rng(1);
  return simulate(world, rng, so);
}

TEST(SuppliedMissions, ADryUavRefillsAndComesBackToPutTheFireOut) {
  const Scenario world(pond_scenario());
  const MissionResult r = run(world);
  ASSERT_EQ(r.tasks.size(), 2u);
  const ExecutedTask &dry = r.tasks[0], &last = r.tasks[1];
  const Mitigation under_spray{0.05, 20};
  // 100 m at 20 m/s: it sprays from 5 s, the whole tank, and leaves a burning.
  EXPECT_NEAR(dry.start_s, 5.0, 1e-12);
  EXPECT_NEAR(dry.start_area_m2, grown(200, 0.05, 5), 1e-9);
  EXPECT_NEAR(dry.quench_s, 8.0, 1e-12);
  EXPECT_TRUE(dry.tank_empty);
  EXPECT_FALSE(dry.completed);
  // 50 m to the pond (2.5 s), 5 s of refill, 50 m back.
  ASSERT_EQ(r.stops.size(), 1u);
  EXPECT_EQ(r.stops[0].point, 1);  // the pond: bases first, then water points
  EXPECT_NEAR(r.stops[0].arrive_s, 15.5, 1e-12);
  EXPECT_NEAR(r.stops[0].end_s, 20.5, 1e-12);
  EXPECT_NEAR(last.start_s, 23.0, 1e-12);
  // Back at a, the fire has grown freely for 10 s from what the spray left.
  const double left = under_spray.area_after(dry.start_area_m2, 8.0, 4000);
  EXPECT_NEAR(last.start_area_m2, grown(left, 0.05, 10.0), 1e-6 * last.start_area_m2);
  EXPECT_TRUE(last.completed);
  EXPECT_FALSE(last.tank_empty);
  EXPECT_NEAR(last.quench_s, under_spray.time_to_out(last.start_area_m2, 4000), 1e-3);
  EXPECT_EQ(r.final_status[0], FireStatus::out);
  // The flights: home to a, a to the pond, the pond to a.
  ASSERT_EQ(r.flights.size(), 3u);
  EXPECT_EQ(r.flights[0].fire, 0);
  EXPECT_EQ(r.flights[1].point, 1);
  EXPECT_EQ(r.flights[1].fire, -1);
  EXPECT_EQ(r.flights[1].to, (Point{150, 0}));
  EXPECT_EQ(r.flights[2].fire, 0);
  // Its quench time runs from the first spray to the out time, the refill included.
  EXPECT_NEAR(r.metrics.total_quench_time_s, last.end_s - 5.0, 1e-9);
  EXPECT_NEAR(r.metrics.completion_time_s, last.end_s, 1e-9);
  EXPECT_EQ(r.executed_routes(1), (Routes{{0, stop_item(1), 0}}));
}

// Taking a state changes nothing of the mission: the same sprays, the same fire put out.
void expect_same_mission(const MissionResult& a, const MissionResult& b) {
  ASSERT_EQ(a.tasks.size(), b.tasks.size());
  for (std::size_t k = 0; k < a.tasks.size(); ++k) {
    EXPECT_EQ(a.tasks[k].fire, b.tasks[k].fire);
    EXPECT_EQ(a.tasks[k].start_s, b.tasks[k].start_s);
    EXPECT_EQ(a.tasks[k].end_s, b.tasks[k].end_s);
  }
  EXPECT_EQ(a.final_status, b.final_status);
}

TEST(SuppliedMissions, TheStateCarriesTheLevelsAndTheRefill) {
  const Scenario world(pond_scenario());
  const MissionResult whole = run(world);
  for (const double t : {9.0, 17.0, 22.0}) {
    SCOPED_TRACE("state at " + std::to_string(t));
    expect_same_mission(run(world, t), whole);
  }
  // Mid-spray at 9 s: 4 s of the tank sprayed; the re-plan will find it free at 13 s.
  const MissionState spraying = *run(world, 9.0).snapshot;
  EXPECT_EQ(spraying.uavs[0].activity, UavActivity::quenching);
  EXPECT_NEAR(*spraying.uavs[0].tank_s, 4.0, 1e-9);
  EXPECT_NEAR(spraying.uavs[0].until_s, 13.0, 1e-12);
  // At 17 s it refills at the pond until 20.5 s; the re-plan's UAV leaves the pond then, full.
  const MissionState refilling = *run(world, 17.0).snapshot;
  EXPECT_EQ(refilling.uavs[0].activity, UavActivity::refilling);
  EXPECT_EQ(refilling.uavs[0].point, 1);
  EXPECT_NEAR(refilling.uavs[0].until_s, 20.5, 1e-12);
  EXPECT_EQ(refilling.fires[0].status, FireStatus::burning);
  const ReplanProblem p = make_replan_problem(world.spec(), refilling);
  EXPECT_EQ(p.scenario.spec().uavs[0].x, 150.0);
  EXPECT_NEAR(p.scenario.available(0), 20.5, 1e-12);
  EXPECT_FALSE(p.scenario.spec().uavs[0].tank_left_s);  // a full tank
  // At 22 s it flies back to a with a full tank.
  const MissionState flying = *run(world, 22.0).snapshot;
  EXPECT_EQ(flying.uavs[0].activity, UavActivity::flying);
  EXPECT_EQ(flying.uavs[0].fire, 0);
  EXPECT_NEAR(flying.uavs[0].x, 150 - 20 * 1.5, 1e-9);
  EXPECT_NEAR(*flying.uavs[0].tank_s, 8.0, 1e-9);
}

TEST(SuppliedMissions, AFireReportedDuringADrySprayDoesNotKeepTheUavFromComingBack) {
  ScenarioSpec s = pond_scenario();
  // Reported at 9 s, mid-spray, while a is being quenched and so in no re-plan: the mission
  // re-plans when the spray ends, at 13 s, with a burning again.
  FireSpec b;
  b.x = -1500;
  b.initial_area = 20;
  b.appears_s = 9;
  b.id = "b";
  s.fires.push_back(b);
  const Scenario world(s);
  const MissionResult r = run(world);
  ASSERT_GE(r.replans.size(), 3u);
  EXPECT_EQ(r.replans[1].trigger, "fire b appears");
  EXPECT_NEAR(r.replans[2].t_s, 13.0, 1e-12);
  EXPECT_EQ(r.replans[2].trigger, "uav uav-0 runs dry at fire a");
  EXPECT_EQ(r.final_status[0], FireStatus::out);
}

// A mission's routes are a plan with supplies (docs/dynamic.md, the mission file):
// a fire in one route, the route of the UAV that put it out, and a landing that refilled a UAV
// between two of its visits to one fire. By hand: UAV 0 sprays fire 0 dry, lands at base 0 and
// refills, comes back and sprays it dry again; UAV 1 puts it out; UAV 0 also puts out fire 1.
TEST(SuppliedMissions, ExecutedRoutesHaveAFireInOneRouteAndAStopBetweenVisits) {
  MissionResult r;
  r.tasks = {{0, 0, 10, 100, 5, 15, false, true},
             {0, 0, 300, 120, 5, 305, false, true},
             {1, 0, 320, 110, 8, 328, true, false},
             {0, 1, 400, 50, 3, 403, true, false}};
  r.stops = {{0, 0, 50, 350, true}, {0, 0, 500, 500, true}};  // a landing, then a plan's home
  EXPECT_EQ(r.executed_routes(2), (Routes{{stop_item(0), 1}, {0}}));
  // Without supplies (no dry spray, no stop) the routes are the fires each UAV put out.
  MissionResult plain;
  plain.tasks = {{1, 2, 5, 10, 1, 6, true, false}, {0, 1, 7, 10, 1, 8, false, false}};
  EXPECT_EQ(plain.executed_routes(2), (Routes{{}, {2}}));
}

// A random scenario of `seed` with a base at the UAVs' start, a water point among the fires,
// tanks of a fraction of an average quench, and batteries of 30 min: enough dry sprays, refills and
// flights home.
Scenario random_supplied(std::uint64_t seed) {
  test::DynamicOptions o;
  o.base.fires = 6;
  o.base.uavs = 2;
  o.base.spread_rate = 0.06;
  o.late_share = 0;
  ScenarioSpec s = test::dynamic_scenario(o, seed);
  Rng draw(seed + 100);
  s.bases = {{"base", s.uavs[0].x, s.uavs[0].y, 60}};
  // A quick water point among the fires: spraying dry and coming back can pay.
  double x = 0, y = 0;
  for (const FireSpec& f : s.fires) x += f.x / 6, y += f.y / 6;
  s.water_points = {{"lake", x, y, 5}};
  for (UavSpec& u : s.uavs) {
    u.x = s.uavs[0].x, u.y = s.uavs[0].y;
    u.base = "base";
    // Small enough that some visits run dry in both solvers' plans (with 15-40 s only one did in
    // the sanitizer build, whose rounding differs, once memetic's stop moves improved).
    u.tank_s = draw.uniform(8, 25);
    u.endurance_s = 1800;
  }
  return Scenario(s);
}

// With no event a mission is its first plan played out: every spray, dry or not, and every stop
// of the evaluator's schedule of solve's plan, at its times, and the same fires out; the flight
// home ends with a refill at the base.
TEST(SuppliedMissions, WithNoEventTheMissionFliesTheSchedule) {
  int dry = 0, stops = 0, homes = 0;
  for (const char* solver : {"greedy", "memetic"}) {
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
      SCOPED_TRACE(std::string(solver) + ", seed " + std::to_string(seed));
      const Scenario world = random_supplied(seed);
      SimulateOptions so;
      so.solver = solver;
      so.solver_options = {{"max_iterations", 300}};
      if (std::string(solver) == "greedy") so.solver_options.clear();
      so.clairvoyant = false;
      Rng mission_rng(seed), solve_rng(seed);
      const MissionResult r = simulate(world, mission_rng, so);
      SolveOptions plain;
      plain.evaluation = mission_evaluation(0);
      const SolveResult plan =
          make_solver(solver, so.solver_options)->solve(world, solve_rng, plain);
      const Evaluation e = evaluate(world, plan.routes, mission_evaluation(1e6));
      std::vector<Task> sprays;  // the schedule's sprays: a visit with an empty tank sprays none
      double unserved_spray = 0;
      for (const Task& t : e.schedule) {
        if (!t.feasible || !(t.quench_s > 0)) continue;
        sprays.push_back(t);
        if (!e.fires[t.fire].served) unserved_spray += t.quench_s;
      }
      EXPECT_EQ(r.replans.size(), 1u);
      ASSERT_EQ(r.tasks.size(), sprays.size());
      for (std::size_t k = 0; k < sprays.size(); ++k) {
        EXPECT_EQ(r.tasks[k].fire, sprays[k].fire);
        EXPECT_NEAR(r.tasks[k].start_s, sprays[k].start_s, 1e-9);
        EXPECT_NEAR(r.tasks[k].quench_s, sprays[k].quench_s, 1e-9);
        EXPECT_EQ(r.tasks[k].tank_empty, sprays[k].tank_empty);
        dry += sprays[k].tank_empty;
      }
      ASSERT_EQ(r.stops.size(), e.stops.size());
      for (std::size_t k = 0; k < e.stops.size(); ++k) {
        EXPECT_EQ(r.stops[k].point, e.stops[k].point);
        EXPECT_NEAR(r.stops[k].arrive_s, e.stops[k].arrive_s, 1e-9);
        // Home after its last fire, the UAV lands and refills, as at a stop.
        const double end = e.stops[k].home
                               ? e.stops[k].arrive_s + world.point(e.stops[k].point).refill_s
                               : e.stops[k].end_s;
        EXPECT_NEAR(r.stops[k].end_s, end, 1e-9);
        homes += e.stops[k].home;
      }
      stops += static_cast<int>(e.stops.size());
      for (int j = 0; j < world.num_fires(); ++j)
        EXPECT_EQ(r.final_status[j] == FireStatus::out, e.fires[j].served) << "fire " << j;
      EXPECT_EQ(r.metrics.infeasible, e.metrics.infeasible);
      // The mission counts the spraying of fires never put out too (docs/dynamic.md#metrics).
      EXPECT_NEAR(r.metrics.total_quench_time_s, e.metrics.total_quench_time_s + unserved_spray,
                  1e-6);
      EXPECT_NEAR(r.metrics.completion_time_s, e.metrics.completion_time_s, 1e-9);
    }
  }
  // The set must hold what the test is about.
  EXPECT_GE(dry, 2);
  EXPECT_GT(stops, 10);
  EXPECT_GT(homes, 10);
}

}  // namespace
}  // namespace garst::mission::supplied
