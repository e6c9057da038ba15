// Missions that plan crews (docs/dynamic.md#crews) against derivations written here: a crew's
// fire integrated by RK4 through each change of the crew present (a member arriving, a member
// lost), an event in the middle of a crew's quench that changes nothing, and a state with a crew
// under way written, read and re-planned.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "garst/io/mission_io.hpp"
#include "garst/mission/simulator.hpp"
#include "garst/model/generator.hpp"
#include "garst/schedule/crews.hpp"
#include "mission/dynamic_scenarios.hpp"
#include "support/ode.hpp"

namespace garst::mission::crew_missions_test {
namespace {

SimulateOptions crew_options(ReplanPolicy policy) {
  SimulateOptions o;
  o.solver = "memetic";
  o.solver_options = {{"crews", true}};
  o.replan = policy;
  o.plan.evaluation_limit = 20000;
  o.clairvoyant = false;
  return o;
}

// Two UAVs, 20 and 60 s of flight from one fire (speed 10, φq = 20 each, φs = 0.07): one UAV
// alone shrinks the fire below A_c = (20 / (2·sqrt(pi)·0.07))² = 6497 m²; `radius` sets which.
ScenarioSpec pair_and_fire(double radius, std::optional<double> first_lost_s) {
  ScenarioSpec s;
  s.speed = 10;
  s.quench_rate = 20;
  s.spread_rate = 0.07;
  s.uavs = {UavSpec{}, UavSpec{}};
  s.uavs[0].id = "a";
  s.uavs[0].x = 0;
  s.uavs[0].lost_s = first_lost_s;
  s.uavs[1].id = "b";
  s.uavs[1].x = -400;
  FireSpec f;
  f.id = "f";
  f.x = 200;
  f.initial_area = std::numbers::pi * radius * radius;
  s.fires = {f};
  return s;
}

// The fire's area under the piecewise rates: free until 20 s, a alone until 60 s, a and b from
// then until `until` (a's loss), then b alone; RK4 in steps of at most 0.01 s.
struct CrewOde {
  double a0, loss;
  double rate_at(double t) const { return t < 20 ? 0 : t < 60 ? 20 : t < loss ? 40 : 20; }
  double area_at(double t_end) const {
    double a = a0, t = 0;
    while (t < t_end) {
      const double next = std::min({t_end, t < 20 ? 20 : t < 60 ? 60 : t < loss ? loss : t_end});
      const int steps = std::max(1, static_cast<int>(std::ceil((next - t) / 0.01)));
      a = test::rk4_area_after(a, rate_at(t), 0.07, next - t, steps);
      t = next;
    }
    return a;
  }
  // When the area reaches 0 under b alone after the loss: RK4 in 1 ms steps, the last step
  // interpolated.
  double out_time() const {
    double a = area_at(loss), t = loss;
    for (;;) {
      const double next = test::rk4_area_after(a, 20, 0.07, 1e-3, 1);
      if (next <= 0) return t + 1e-3 * a / (a - next);
      a = next, t += 1e-3;
    }
  }
};

const ExecutedTask& task_of(const MissionResult& r, int uav) {
  const auto it = std::find_if(r.tasks.begin(), r.tasks.end(),
                               [&](const ExecutedTask& t) { return t.uav == uav; });
  EXPECT_NE(it, r.tasks.end()) << "uav " << uav << " sprayed nothing";
  return *it;
}

TEST(CrewMissions, AMemberLostMidQuenchLeavesTheRestToFinish) {
  const ScenarioSpec spec = pair_and_fire(30, 100);
  const CrewOde ode{spec.fires[0].initial_area, 100};
  ASSERT_LT(ode.area_at(100), 6497) << "b alone must still shrink the fire after the loss";
  Rng rng(1);
  const MissionResult r = simulate(Scenario(spec), rng, crew_options(ReplanPolicy::none));
  ASSERT_EQ(r.tasks.size(), 2u) << "the plan sends both UAVs to the one fire";
  const ExecutedTask &a = task_of(r, 0), &b = task_of(r, 1);
  EXPECT_NEAR(a.start_s, 20, 1e-9);
  EXPECT_NEAR(a.end_s, 100, 1e-9);
  EXPECT_FALSE(a.completed);
  EXPECT_NEAR(b.start_s, 60, 1e-9);
  EXPECT_NEAR(b.start_area_m2, ode.area_at(60), 1e-6 * ode.area_at(60));
  EXPECT_NEAR(b.end_s, ode.out_time(), 1e-2);
  EXPECT_TRUE(b.completed);
  EXPECT_EQ(r.final_status[0], FireStatus::out);
  // One spell of spraying, from a's arrival to the fire out.
  EXPECT_NEAR(r.metrics.total_quench_time_s, b.end_s - 20, 1e-9);
  EXPECT_EQ(r.metrics.infeasible, 0);
}

TEST(CrewMissions, WhenTheRestCannotFinishTheyLeaveAndTheFireBurns) {
  // r = 50 m: 7854 m², past one UAV's critical area; a sprays it while b comes, the two shrink
  // it, and a is lost at 70 s, when b alone cannot.
  const ScenarioSpec spec = pair_and_fire(50, 70);
  const CrewOde ode{spec.fires[0].initial_area, 70};
  ASSERT_GT(ode.area_at(70), 6497);
  Rng rng(1);
  SimulateOptions o = crew_options(ReplanPolicy::none);
  o.snapshot_at_s = 70;
  const MissionResult r = simulate(Scenario(spec), rng, o);
  ASSERT_EQ(r.tasks.size(), 2u) << "the plan sends both UAVs to the one fire";
  const ExecutedTask& b = task_of(r, 1);
  EXPECT_NEAR(b.end_s, 70, 1e-9);
  EXPECT_FALSE(b.completed);
  EXPECT_NE(r.final_status[0], FireStatus::out);
  EXPECT_EQ(r.metrics.infeasible, 1);
  ASSERT_TRUE(r.snapshot);
  // The state after the loss, before its re-plan: b still at the fire, which its re-plan then
  // finds it cannot finish alone (so it leaves at 70 s, above).
  EXPECT_TRUE(r.snapshot->crews);
  EXPECT_EQ(r.snapshot->uavs[0].activity, UavActivity::lost);
  EXPECT_EQ(r.snapshot->uavs[1].activity, UavActivity::quenching);
  EXPECT_EQ(r.snapshot->fires[0].status, FireStatus::quenching);
  EXPECT_NEAR(r.snapshot->fires[0].area_m2, ode.area_at(70), 1e-6 * ode.area_at(70));
}

// n fires, m UAVs, radii up to 70 m (past one UAV's 45.5 m for some): crews matter.
ScenarioSpec instance(std::uint64_t seed) {
  GeneratorOptions g;
  g.fires = 4;
  g.uavs = 2;
  g.radius_min = 10;
  g.radius_max = 70;
  Rng rng(seed);
  return generate_scenario(g, rng);
}

// A moment two UAVs spray one fire together in `r`, or -1.
double mid_crew(const MissionResult& r) {
  for (const ExecutedTask& x : r.tasks)
    for (const ExecutedTask& y : r.tasks) {
      const double from = std::max(x.start_s, y.start_s), to = std::min(x.end_s, y.end_s);
      if (x.uav < y.uav && x.fire == y.fire && to - from > 1) return (from + to) / 2;
    }
  return -1;
}

TEST(CrewMissions, AnEventInTheMiddleOfACrewChangesNothingThePlanDidNotChange) {
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 40 && checked < 8; ++seed) {
    const ScenarioSpec spec = instance(seed);
    Rng rng0(7);
    const MissionResult calm = simulate(Scenario(spec), rng0, crew_options(ReplanPolicy::none));
    const double t = mid_crew(calm);
    if (t < 0) continue;
    // The same mission with a fire reported at t, far away: under `none` it waits for a route's
    // end, so the fires before it go exactly as planned, across the cut at t.
    ScenarioSpec late = spec;
    FireSpec far = spec.fires[0];
    far.id = "far";
    far.x += 50000;
    far.appears_s = t;
    late.fires.push_back(far);
    Rng rng1(7);
    SimulateOptions o = crew_options(ReplanPolicy::none);
    o.snapshot_at_s = t;
    const MissionResult cut = simulate(Scenario(late), rng1, o);
    ++checked;
    ASSERT_TRUE(cut.snapshot);
    EXPECT_GE(std::count_if(cut.snapshot->uavs.begin(), cut.snapshot->uavs.end(),
                            [](const UavState& u) { return u.activity == UavActivity::quenching; }),
              2)
        << "seed " << seed;
    // Each task in (UAV, start) order: the cut records them window by window.
    const auto by_uav = [](const ExecutedTask& a, const ExecutedTask& b) {
      return std::pair(a.uav, a.start_s) < std::pair(b.uav, b.start_s);
    };
    std::vector<ExecutedTask> kept, calm_tasks = calm.tasks;
    for (const ExecutedTask& x : cut.tasks)
      if (x.fire < static_cast<int>(spec.fires.size())) kept.push_back(x);
    std::sort(kept.begin(), kept.end(), by_uav);
    std::sort(calm_tasks.begin(), calm_tasks.end(), by_uav);
    ASSERT_EQ(kept.size(), calm_tasks.size()) << "seed " << seed;
    for (std::size_t k = 0; k < kept.size(); ++k) {
      EXPECT_EQ(kept[k].uav, calm_tasks[k].uav) << "seed " << seed;
      EXPECT_EQ(kept[k].fire, calm_tasks[k].fire) << "seed " << seed;
      EXPECT_EQ(kept[k].completed, calm_tasks[k].completed) << "seed " << seed;
      EXPECT_NEAR(kept[k].start_s, calm_tasks[k].start_s, 1e-9) << "seed " << seed;
      EXPECT_NEAR(kept[k].end_s, calm_tasks[k].end_s, 1e-6 * (1 + calm_tasks[k].end_s))
          << "seed " << seed;
    }
    for (std::size_t j = 0; j < spec.fires.size(); ++j)
      EXPECT_EQ(cut.final_status[j], calm.final_status[j]) << "seed " << seed << " fire " << j;
  }
  EXPECT_GE(checked, 5) << "too few instances with a crew";
}

TEST(CrewMissions, WithNoEventTheMissionIsItsPlansSchedule) {
  // With no event a mission with crews is its first plan (kept by a snapshot at t = 0): every
  // fire out when the one evaluator's schedule of that plan puts it out, and the same metrics.
  int crews = 0, compared = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Scenario s(instance(seed));
    Rng rng(3);
    SimulateOptions o = crew_options(ReplanPolicy::reoptimise);
    o.snapshot_at_s = 0;
    const MissionResult r = simulate(s, rng, o);
    const Evaluation e = evaluate(s, r.snapshot_plan, {InfeasiblePolicy::skip, 0.0});
    crews += e.crews;
    // A crew that gives a fire up sprays for nothing: the mission counts that time (its metric
    // counts unfinished quenches), the static objective does not; such plans are left out.
    if (std::any_of(r.tasks.begin(), r.tasks.end(), [](auto& t) { return !t.completed; })) continue;
    ++compared;
    EXPECT_EQ(e.metrics.infeasible, r.metrics.infeasible) << "seed " << seed;
    EXPECT_NEAR(e.metrics.total_quench_time_s, r.metrics.total_quench_time_s,
                1e-6 * (1 + r.metrics.total_quench_time_s))
        << "seed " << seed;
    for (int j = 0; j < s.num_fires(); ++j) {
      EXPECT_EQ(e.fires[j].served, r.final_status[j] == FireStatus::out) << "seed " << seed;
      double out = 0;
      for (const ExecutedTask& t : r.tasks)
        if (t.fire == j) out = std::max(out, t.end_s);
      if (e.fires[j].served) {
        EXPECT_NEAR(out, e.fires[j].out_s, 1e-6) << "seed " << seed;
      }
    }
  }
  EXPECT_GE(crews, 3) << "too few plans with a crew";
  EXPECT_GE(compared, 6);
}

TEST(CrewMissions, PlannersThatStartColdPlanCrewMissionsToo) {
  // greedy and exact take no warm start with crews: each re-plan starts cold and keeps the plan
  // in force when that is better, so a mission with crews runs with them too, and re-planning
  // at an event never serves fewer of the fires it knows than the plan in force.
  for (const char* solver : {"greedy", "exact"}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      test::DynamicOptions d;
      d.base.fires = 5;
      d.base.uavs = 2;
      d.base.radius_min = 10;
      d.base.radius_max = 60;
      d.late_share = 0.5;
      d.appear_until = 300;
      const Scenario s(test::dynamic_scenario(d, seed));
      SimulateOptions o = crew_options(ReplanPolicy::reoptimise);
      o.solver = solver;
      Rng rng(seed);
      MissionResult r;
      EXPECT_NO_THROW(r = simulate(s, rng, o)) << solver << " seed " << seed;
      EXPECT_EQ(r.final_status.size(), 5u) << solver << " seed " << seed;
    }
  }
}

TEST(CrewMissions, AStateWithACrewUnderWayIsWrittenReadAndReplanned) {
  const ScenarioSpec spec = pair_and_fire(30, std::nullopt);
  Rng rng(1);
  SimulateOptions o = crew_options(ReplanPolicy::none);
  o.snapshot_at_s = 80;  // both spray from 60 s
  const MissionResult r = simulate(Scenario(spec), rng, o);
  ASSERT_TRUE(r.snapshot);
  const nlohmann::json doc = io::state_to_json(spec, *r.snapshot);
  EXPECT_EQ(doc["crews"], true);
  EXPECT_EQ(doc["uavs"][0]["status"], "quenching");
  EXPECT_EQ(doc["uavs"][1]["status"], "quenching");
  const CrewOde ode{spec.fires[0].initial_area, INFINITY};
  EXPECT_NEAR(doc["fires"][0]["area_m2"].get<double>(), ode.area_at(80), 1e-6 * ode.area_at(80));
  const io::StateFile back = io::parse_state(doc, "state.json");
  EXPECT_TRUE(back.state.crews);
  // The re-plan problem holds the fire at its area and both UAVs at it, free now; its plan
  // keeps them on it.
  Rng rng2(2);
  const ReplanResult p =
      replan(back.scenario, back.state, rng2, crew_options(ReplanPolicy::reoptimise));
  ASSERT_EQ(p.problem.scenario.num_fires(), 1);
  EXPECT_NEAR(p.problem.scenario.available(0), 80, 1e-9);
  EXPECT_EQ(p.routes, (Routes{{0}, {0}}));
  // Without crews the same file is refused: two UAVs cannot quench one fire.
  nlohmann::json single = doc;
  single.erase("crews");
  EXPECT_THROW(io::parse_state(single, "state.json"), InputError);
}

}  // namespace
}  // namespace garst::mission::crew_missions_test
