// A mission as the service runs it (docs/service.md#events): events worked by hand, a restart
// from a snapshot, refusals, and the same mission driven by simulate's event loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "garst/io/scenario_io.hpp"
#include "garst/mission/simulator.hpp"
#include "garst/service/live_mission.hpp"
#include "garst/util/error.hpp"
#include "support/ode.hpp"

namespace garst::service {
namespace live_mission_test {

using mission::FireStatus;
using mission::UavActivity;
using nlohmann::json;

constexpr double kSpeed = 20, kQuench = 20, kSpread = 0.07;

// One UAV at the origin, fire "a" 1000 m east with a 10 m radius: reached at t = 50 s.
ScenarioSpec one_fire() {
  ScenarioSpec s;
  s.speed = kSpeed;
  s.quench_rate = kQuench;
  s.spread_rate = kSpread;
  UavSpec u{0, 0, {}, {}};
  u.id = "u";
  s.uavs.push_back(u);
  FireSpec f;
  f.x = 1000;
  f.id = "a";
  f.radius = 10;
  f.initial_area = std::numbers::pi * 100;
  s.fires.push_back(f);
  return s;
}

LiveMission planned(ScenarioSpec s, const MissionOptions& o = {}) {
  LiveMission m(std::move(s), o);
  m.adopt(plan_mission(m.planning_input(), m.options(), 1, nullptr).routes, false);
  return m;
}

// RK4 (tests/support/ode.hpp): independent of the closed forms the model uses.
double quenched_area(double area, double seconds) {
  return test::rk4_area_after(area, kQuench, kSpread, seconds, 100000);
}

TEST(LiveMission, ALossMidQuenchLeavesTheFireToRegrowFromWhatTheQuenchLeft) {
  LiveMission m = planned(one_fire());
  ASSERT_EQ(m.plan(), (Routes{{0}}));
  m = m.applied(json::parse(R"({"type": "uav_lost", "t_s": 60, "uav": "u"})"));
  // Arrival at 1000/20 = 50 s with radius 10 + 0.07·50 = 13.5 m; 10 s of spraying from there.
  const double expected = quenched_area(std::numbers::pi * 13.5 * 13.5, 10);
  EXPECT_EQ(m.state().uavs[0].activity, UavActivity::lost);
  EXPECT_EQ(m.state().fires[0].status, FireStatus::escaped);  // no UAV is left to put it out
  EXPECT_NEAR(m.state().fires[0].area_m2, expected, 1e-6 * expected);
  EXPECT_EQ(m.seq(), 1);
}

TEST(LiveMission, ARestartFromASnapshotKeepsTheQuenchUnderWay) {
  LiveMission m = planned(one_fire());
  m = m.applied(
      json::parse(R"({"type": "uav_position", "t_s": 20, "uav": "u", "x": 400, "y": 0})"));
  // Flying from (400, 0) at 20 s: at the fire at 50 s again; quenching at 55 s.
  m = m.applied(json::parse(R"({"type": "fires_reported", "t_s": 55,
                                "fires": [{"id": "b", "x": 0, "y": 900, "radius": 2}]})"));
  ASSERT_EQ(m.state().uavs[0].activity, UavActivity::quenching);
  LiveMission restarted(json::parse(m.snapshot().dump()), m.options());
  const json loss = json::parse(R"({"type": "uav_lost", "t_s": 60, "uav": "u"})");
  const LiveMission a = m.applied(loss), b = restarted.applied(loss);
  EXPECT_EQ(a.snapshot(), b.snapshot());
  EXPECT_EQ(b.seq(), 3);
  const double expected = quenched_area(std::numbers::pi * 13.5 * 13.5, 10);
  EXPECT_NEAR(b.state().fires[0].area_m2, expected, 1e-6 * expected);
}

TEST(LiveMission, AFireConfirmedOutFreesItsUavAtTheFire) {
  LiveMission m = planned(one_fire());
  m = m.applied(json::parse(R"({"type": "fire_out", "t_s": 55, "fire": "a"})"));
  EXPECT_EQ(m.state().fires[0].status, FireStatus::out);
  EXPECT_EQ(m.state().uavs[0].activity, UavActivity::idle);
  EXPECT_DOUBLE_EQ(m.state().uavs[0].x, 1000);
  EXPECT_EQ(m.plan(), (Routes{{}}));
}

TEST(LiveMission, AReportedFireJoinsThePlanInForceAtOnce) {
  LiveMission m = planned(one_fire());
  m = m.applied(json::parse(R"({"type": "fires_reported", "t_s": 10,
                                "fires": [{"id": "b", "x": 1200, "y": 0, "radius": 2}]})"));
  ASSERT_EQ(m.scenario().fires.size(), 2u);
  EXPECT_EQ(m.scenario().fires[1].id, "b");
  EXPECT_DOUBLE_EQ(m.scenario().fires[1].appears_s, 10);
  EXPECT_EQ(m.plan(), (Routes{{0, 1}}));  // on the way: a at 50 s, then b 200 m further
  // At 10 s the UAV has flown 200 m east.
  EXPECT_DOUBLE_EQ(m.state().uavs[0].x, 200);
  EXPECT_EQ(m.state().uavs[0].activity, UavActivity::flying);
}

std::string refusal(const LiveMission& m, const std::string& event) {
  try {
    (void)m.applied(json::parse(event));
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(LiveMission, RefusesWhatDoesNotFitTheMissionInOneLine) {
  LiveMission m = planned(one_fire());
  m = m.applied(json::parse(R"({"type": "fire_out", "t_s": 5, "fire": "a"})"));  // at x = 100
  m = m.applied(json::parse(R"({"type": "uav_position", "t_s": 8, "uav": "u", "x": 100, "y": 0})"));
  EXPECT_EQ(refusal(m, R"({"type": "uav_lost", "t_s": 7, "uav": "u"})"),
            "event: t_s must not be before the mission's time 8.0 s (got 7)");
  EXPECT_EQ(refusal(m, R"({"type": "uav_lost", "t_s": 9, "uav": "v"})"),
            "event: uav is not a UAV of the mission (got \"v\")");
  EXPECT_EQ(
      refusal(m, R"({"type": "meteor", "t_s": 9})"),
      "event: type must be fires_reported, uav_position, uav_lost or fire_out (got \"meteor\")");
  EXPECT_EQ(
      refusal(
          m,
          R"({"type": "fires_reported", "t_s": 9, "fires": [{"id": "a", "x": 0, "y": 0, "radius": 1}]})"),
      "event: fires[0].id is already a fire of the mission (got \"a\")");
  EXPECT_EQ(
      refusal(m,
              R"({"type": "fires_reported", "t_s": 9, "fires": [{"x": 0, "y": 0, "radius": 1}]})"),
      "event: fires[0].id is missing: a reported fire needs an id");
  EXPECT_EQ(
      refusal(
          m,
          R"({"type": "fires_reported", "t_s": 9, "fires": [{"id": "c", "x": 0, "y": 0, "radius": 1, "appears_s": 3}]})"),
      "event: fires[0].appears_s is not allowed: a reported fire appears at the event's t_s");
  EXPECT_EQ(refusal(m, R"({"type": "uav_lost", "t_s": 9, "uav": "u", "why": 1})"),
            "event: why is not a known field");
  EXPECT_EQ(refusal(m, R"({"type": "fire_out", "t_s": 9, "fire": "a"})"),
            "event: fire is already out");
  EXPECT_EQ(m.seq(), 2);
  // b, r = 5 m, reported where the UAV is: it quenches b from 10 s, for about 4.5 s.
  m = m.applied(json::parse(R"({"type": "fires_reported", "t_s": 10,
                                "fires": [{"id": "b", "x": 100, "y": 0, "radius": 5}]})"));
  // A quenching UAV's report is logged and changes nothing: it is at its fire until the end.
  const LiveMission after =
      m.applied(json::parse(R"({"type": "uav_position", "t_s": 12, "uav": "u", "x": 1, "y": 1})"));
  EXPECT_EQ(after.state().uavs[0].activity, UavActivity::quenching);
  EXPECT_DOUBLE_EQ(after.state().uavs[0].x, 100);
  EXPECT_EQ(after.seq(), 4);
  EXPECT_EQ(m.seq(), 3);
}

TEST(LiveMission, AScenarioWithLaterFiresOrLossesIsRefused) {
  ScenarioSpec s = one_fire();
  s.fires[0].appears_s = 5;
  EXPECT_THROW(LiveMission(s, {}), InputError);
  s = one_fire();
  s.uavs[0].lost_s = 9;
  EXPECT_THROW(LiveMission(s, {}), InputError);
}

// The service's events against simulate's own event loop: dynamic-n15 (fires reported at 30,
// 60, ..., 150 s, a UAV lost) with greedy's first plan and cheapest insertion at each event, as
// `simulate --solver greedy --replan insert` runs it. The states must agree at the last event.
TEST(LiveMission, EventsPostedOneByOneGiveSimulatesMission) {
  ScenarioSpec all =
      io::read_scenario_file(std::string(GARST_SOURCE_DIR) + "/data/dynamic-n15.json");
  for (std::size_t j = 0; j < all.fires.size(); ++j) all.fires[j].id = "f" + std::to_string(j);
  // Fires known at the start first, then the reported ones in report order: the service appends
  // reported fires, so the indices agree.
  std::stable_sort(all.fires.begin(), all.fires.end(),
                   [](const FireSpec& a, const FireSpec& b) { return a.appears_s < b.appears_s; });
  for (UavSpec& u : all.uavs)
    if (u.lost_s) u.lost_s = 75;  // a time of its own: the service re-plans at every event
  const double last = all.fires.back().appears_s;

  mission::SimulateOptions so;
  so.solver = "greedy";
  so.replan = mission::ReplanPolicy::insert;
  so.clairvoyant = false;
  so.snapshot_at_s = last;
  Rng rng(1);
  const mission::MissionResult sim = mission::simulate(Scenario(all), rng, so);
  ASSERT_TRUE(sim.snapshot);

  ScenarioSpec start = all;
  std::erase_if(start.fires, [](const FireSpec& f) { return f.appears_s > 0; });
  for (UavSpec& u : start.uavs) u.lost_s.reset();
  MissionOptions o;
  o.solver = "greedy";
  LiveMission m = planned(start, o);
  std::vector<std::pair<double, json>> events;
  for (const FireSpec& f : all.fires)
    if (f.appears_s > 0)
      events.push_back(
          {f.appears_s,
           {{"type", "fires_reported"},
            {"t_s", f.appears_s},
            {"fires", {{{"id", f.id}, {"x", f.x}, {"y", f.y}, {"area", f.initial_area}}}}}});
  for (const UavSpec& u : all.uavs)
    if (u.lost_s)
      events.push_back({*u.lost_s, {{"type", "uav_lost"}, {"t_s", *u.lost_s}, {"uav", u.id}}});
  std::stable_sort(events.begin(), events.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  ASSERT_EQ(events.size(), 6u);
  for (const auto& [t, e] : events) m = m.applied(e);

  const mission::MissionState& want = *sim.snapshot;
  const mission::MissionState& got = m.state();
  ASSERT_EQ(got.fires.size(), want.fires.size());
  EXPECT_DOUBLE_EQ(got.t_s, want.t_s);
  for (std::size_t j = 0; j < want.fires.size(); ++j) {
    EXPECT_EQ(got.fires[j].status, want.fires[j].status) << "fire " << j;
    EXPECT_DOUBLE_EQ(got.fires[j].area_m2, want.fires[j].area_m2) << "fire " << j;
  }
  for (std::size_t i = 0; i < want.uavs.size(); ++i) {
    EXPECT_EQ(got.uavs[i].activity, want.uavs[i].activity) << "uav " << i;
    EXPECT_DOUBLE_EQ(got.uavs[i].x, want.uavs[i].x) << "uav " << i;
    EXPECT_DOUBLE_EQ(got.uavs[i].y, want.uavs[i].y) << "uav " << i;
    EXPECT_EQ(got.uavs[i].fire, want.uavs[i].fire) << "uav " << i;
  }
}

}  // namespace live_mission_test
}  // namespace garst::service
