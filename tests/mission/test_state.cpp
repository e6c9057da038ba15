// A mission state as a static re-plan problem (mission/state.hpp), checked on a state written by
// hand: what each UAV and fire becomes, and how the indices map back; and the checks of a state
// that does not fit its mission.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

#include "garst/mission/state.hpp"

namespace garst::mission {
namespace {

// Five UAVs, six fires. UAV 1 is faster than the others and fire 2 spreads faster.
ScenarioSpec hand_mission() {
  ScenarioSpec s;
  s.speed = 20;
  s.spread_rate = 0.07;
  s.uavs.resize(5);
  for (int i = 0; i < 5; ++i) s.uavs[i].x = 10.0 * i;  // on the x axis, 10 m apart
  s.uavs[1].speed = 30;
  s.uavs[3].available_s = 150;  // released after the state's time
  s.uavs[4].lost_s = 500;       // a loss the mission announces
  s.fires.resize(6);
  for (int j = 0; j < 6; ++j) {  // fire j at (100 + 100·j, 100), of 50 + 10·j m²
    s.fires[j].x = 100.0 + 100.0 * j;
    s.fires[j].y = 100;
    s.fires[j].initial_area = 50.0 + 10.0 * j;
  }
  s.fires[2].spread_rate = 0.09;
  s.fires[2].radius = std::sqrt(70 / std::numbers::pi);
  return s;
}

// At t = 100: UAV 0 quenches fire 1 until 130, UAV 1 flies to fire 2 and is at (50, 60), UAV 2
// is lost, UAVs 3 and 4 are idle. Fire 0 burns at 210 m², fire 2 at 320 m², fire 3 is out,
// fire 4 not yet reported, fire 5 has escaped.
MissionState hand_state() {
  MissionState st;
  st.t_s = 100;
  st.uavs = {{UavActivity::quenching, 0, 0, 1, 130},
             {UavActivity::flying, 50, 60, 2, 0},
             {UavActivity::lost, 20, 0, -1, 0},
             {UavActivity::idle, 30, 0, -1, 0},
             {UavActivity::idle, 45, 5, -1, 0}};
  st.fires = {{FireStatus::burning, 210}, {FireStatus::quenching, 0}, {FireStatus::burning, 320},
              {FireStatus::out, 0},       {FireStatus::unknown, 0},   {FireStatus::escaped, 0}};
  return st;
}

TEST(ReplanProblem, UavsStartWhereAndWhenTheyBecomeFree) {
  const ReplanProblem p = make_replan_problem(hand_mission(), hand_state());
  EXPECT_EQ(p.mission_uav, (std::vector<int>{0, 1, 3, 4}));  // the lost UAV 2 is left out
  const auto& u = p.scenario.spec().uavs;
  ASSERT_EQ(u.size(), 4u);
  // The quenching UAV: at its fire (200, 100) when the quench ends.
  EXPECT_EQ(u[0].x, 200);
  EXPECT_EQ(u[0].y, 100);
  EXPECT_EQ(p.scenario.available(0), 130);
  // The flying one: where it has got to, now; its own speed kept.
  EXPECT_EQ(u[1].x, 50);
  EXPECT_EQ(u[1].y, 60);
  EXPECT_EQ(p.scenario.available(1), 100);
  EXPECT_EQ(p.scenario.speed(1), 30);
  // Idle ones: where they are, now, or at their release when it is later.
  EXPECT_EQ(u[2].x, 30);
  EXPECT_EQ(p.scenario.available(2), 150);
  EXPECT_EQ(u[3].x, 45);
  EXPECT_EQ(u[3].y, 5);
  EXPECT_EQ(p.scenario.available(3), 100);
  EXPECT_EQ(p.scenario.lost(3), 500);  // a loss the mission announces is known to the planner
  EXPECT_TRUE(std::isinf(p.scenario.lost(0)));
}

TEST(ReplanProblem, FiresAreTheBurningOnesReportedNowAtTheirCurrentArea) {
  const ReplanProblem p = make_replan_problem(hand_mission(), hand_state());
  // Out, unknown, escaped and being quenched: none is in the problem.
  EXPECT_EQ(p.mission_fire, (std::vector<int>{0, 2}));
  ASSERT_EQ(p.scenario.num_fires(), 2);
  EXPECT_EQ(p.scenario.spec().fires[1].x, 300);
  EXPECT_EQ(p.scenario.spread_rate(1), 0.09);
  EXPECT_EQ(p.scenario.spread_rate(0), 0.07);
  for (int k = 0; k < 2; ++k) EXPECT_EQ(p.scenario.appears(k), 100);
  EXPECT_EQ(p.scenario.initial_area(0), 210);
  EXPECT_EQ(p.scenario.initial_area(1), 320);  // not the radius the mission file gave
  EXPECT_FALSE(p.scenario.spec().fires[1].radius);
  EXPECT_DOUBLE_EQ(p.scenario.area_at(1, 100), 320);
  // A UAV flying to fire 2 from (50, 60) reaches it after |(250, 40)| / 30 s.
  const double flight = std::hypot(250.0, 40.0) / 30;
  EXPECT_NEAR(p.scenario.flight_time_from_start(1, 1), flight, 1e-12);
}

TEST(ReplanProblem, IndicesMapBothWays) {
  const ReplanProblem p = make_replan_problem(hand_mission(), hand_state());
  // Problem routes: UAV 0 (mission 0) takes fire 1 (mission 2), UAV 3 (mission 4) fire 0.
  const Routes mission = p.to_mission({{1}, {}, {}, {0}}, 5);
  EXPECT_EQ(mission, (Routes{{2}, {}, {}, {}, {0}}));
  // Back: fires and UAVs not in the problem drop out.
  EXPECT_EQ(p.from_mission({{3, 2}, {1, 0}, {5, 0}, {}, {4}}), (Routes{{1}, {0}, {}, {}}));
  EXPECT_EQ(p.from_mission(mission), (Routes{{1}, {}, {}, {0}}));
}

TEST(ReplanProblem, AQuenchEndingAfterAnAnnouncedLossLeavesTheUavNothingToDo) {
  ScenarioSpec mission = hand_mission();
  mission.uavs[0].lost_s = 120;  // lost before its quench (until 130) ends
  const ReplanProblem p = make_replan_problem(mission, hand_state());
  EXPECT_LE(p.scenario.lost(0), p.scenario.available(0));
}

// state_problem: the reason a state does not fit, naming the field.
std::string problem_of(const MissionState& st) {
  return state_problem(hand_mission(), st).value_or("fits");
}

TEST(StateProblem, AHandWrittenStateFits) { EXPECT_EQ(problem_of(hand_state()), "fits"); }

TEST(StateProblem, NamesTheFieldThatDoesNotFit) {
  const auto contains = [](const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
  };
  MissionState st = hand_state();
  st.uavs.pop_back();
  EXPECT_TRUE(contains(problem_of(st), "uavs must have one entry per UAV")) << problem_of(st);
  st = hand_state();
  st.fires.push_back({});
  EXPECT_TRUE(contains(problem_of(st), "fires must have one entry per fire")) << problem_of(st);
  st = hand_state();
  st.uavs[0].fire = 3;  // quenching a fire that is out
  EXPECT_TRUE(contains(problem_of(st), "uavs[0].fire is fire 3, which is out")) << problem_of(st);
  st = hand_state();
  st.uavs[1].fire = 6;  // flying to a fire that does not exist
  EXPECT_TRUE(contains(problem_of(st), "uavs[1].fire must be a fire index in [0, 6) (got 6)"))
      << problem_of(st);
  st = hand_state();
  st.uavs[1].fire = -1;
  EXPECT_TRUE(contains(problem_of(st), "uavs[1].fire must be a fire index")) << problem_of(st);
  st = hand_state();
  st.uavs[1].fire = 1;  // flying to a fire under quench
  EXPECT_TRUE(contains(problem_of(st), "uavs[1].fire is fire 1, which is quenching"))
      << problem_of(st);
  st = hand_state();
  st.uavs[3] = {UavActivity::quenching, 0, 0, 1, 140};  // a second UAV on fire 1
  EXPECT_TRUE(contains(problem_of(st), "uavs[3].fire is fire 1, already quenched by uavs[0]"))
      << problem_of(st);
  st = hand_state();
  st.uavs[0].until_s = 100;  // a quench that is over is not under way
  EXPECT_TRUE(contains(problem_of(st), "uavs[0].until_s must be after t_s")) << problem_of(st);
  st = hand_state();
  st.fires[3].status = FireStatus::quenching;  // nobody quenches it
  EXPECT_TRUE(contains(problem_of(st), "fires[3].status is quenching, but no UAV"))
      << problem_of(st);
  st = hand_state();
  st.fires[0].area_m2 = 0;
  EXPECT_TRUE(contains(problem_of(st), "fires[0].area_m2 must be > 0")) << problem_of(st);
  st.fires[0].area_m2 = NAN;
  EXPECT_TRUE(contains(problem_of(st), "fires[0].area_m2 must be > 0")) << problem_of(st);
  st.fires[0].area_m2 = INFINITY;
  EXPECT_TRUE(contains(problem_of(st), "fires[0].area_m2 must be > 0")) << problem_of(st);
}

TEST(StateProblem, LargestCriticalAreaCountsOnlyUavsStillFlying) {
  ScenarioSpec mission = hand_mission();
  mission.uavs[2].quench_rate = 40;  // the lost one would have had the largest A_c
  const Scenario s(mission);
  const MissionState st = hand_state();
  // A_c = (φq / (2·sqrt(pi)·φs))² with φq = 20 for every UAV left.
  const double ac = std::pow(20 / (2 * std::sqrt(std::numbers::pi) * 0.07), 2);
  EXPECT_NEAR(largest_critical_area(s, st, 0), ac, 1e-9 * ac);
  MissionState all_in = st;
  all_in.uavs[2].activity = UavActivity::idle;
  EXPECT_NEAR(largest_critical_area(s, all_in, 0), 4 * ac, 4e-9 * ac);
}

}  // namespace
}  // namespace garst::mission
