// The evaluator on small cases worked out by hand. Expected values are computed here from the
// docs/model.md formulas written out again (not through the library's physics), step by step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>
#include <vector>

#include "garst/schedule/evaluator.hpp"

namespace garst {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSpeed = 10, kQuench = 20, kSpread = 0.07;

// Closed form of docs/model.md#quench-time: Q(A) = 2φq/(Kφs)²·ln(φq/(φq − Kφs√A)) − 2√A/(Kφs).
double hand_quench(double area) {
  const double k = 2 * std::sqrt(kPi);
  return 2 * kQuench / std::pow(k * kSpread, 2) *
             std::log(kQuench / (kQuench - k * kSpread * std::sqrt(area))) -
         2 * std::sqrt(area) / (k * kSpread);
}
// Area of a fire of initial radius r0 at time t: π·(r0 + φs·t)².
double hand_area(double r0, double t) { return kPi * (r0 + kSpread * t) * (r0 + kSpread * t); }

// One UAV at the origin; fire 0 at (100, 0) r = 10; fire 1 at (100, 50) r = 50 (above the
// critical radius φq/(2π φs) = 45.47 m, so infeasible from t = 0); fire 2 at (100, 100) r = 5.
Scenario three_fires() {
  ScenarioSpec s;
  s.speed = kSpeed;
  s.quench_rate = kQuench;
  s.spread_rate = kSpread;
  s.uavs = {{0, 0, {}, {}}};
  for (auto [x, y, r] : {std::tuple{100.0, 0.0, 10.0}, {100.0, 50.0, 50.0}, {100.0, 100.0, 5.0}})
    s.fires.push_back({x, y, kPi * r * r, r, {}});
  return Scenario(s);
}

TEST(Evaluator, SkipPolicyByHand) {
  const Scenario s = three_fires();
  const Evaluation e = evaluate(s, {{0, 1, 2}});
  ASSERT_EQ(e.schedule.size(), 3u);

  // Fire 0: 100 m at 10 m/s -> starts at 10 s with radius 10.7 m.
  const double start0 = 10, area0 = hand_area(10, start0), q0 = hand_quench(area0);
  EXPECT_DOUBLE_EQ(e.schedule[0].start_s, start0);
  EXPECT_NEAR(e.schedule[0].start_area_m2, kPi * 10.7 * 10.7, 1e-9);
  EXPECT_NEAR(e.schedule[0].quench_s, q0, 1e-9);
  EXPECT_NEAR(q0, 21.42, 0.01);  // by hand: x = 0.2353, F = 0.03298, 2φq/c² = 649.6 s
  EXPECT_TRUE(e.schedule[0].feasible);

  // Fire 1: arrival 10 + q0 + 5 s, but it is past A_c already: infeasible, skipped.
  EXPECT_FALSE(e.schedule[1].feasible);
  EXPECT_NEAR(e.schedule[1].start_s, start0 + q0 + 5, 1e-9);
  EXPECT_DOUBLE_EQ(e.schedule[1].quench_s, 0);

  // Fire 2: the UAV flies from fire 0 (skip: it never went to fire 1), 100 m -> 10 s.
  const double start2 = start0 + q0 + 10, area2 = hand_area(5, start2), q2 = hand_quench(area2);
  EXPECT_NEAR(e.schedule[2].start_s, start2, 1e-9);
  EXPECT_NEAR(e.schedule[2].quench_s, q2, 1e-9);

  EXPECT_FALSE(e.metrics.success);
  EXPECT_EQ(e.metrics.infeasible, 1);
  EXPECT_NEAR(e.metrics.total_quench_time_s, q0 + q2, 1e-9);
  EXPECT_NEAR(e.metrics.completion_time_s, start2 + q2, 1e-9);
  EXPECT_NEAR(e.metrics.J, q0 + q2 + 1e6, 1e-6);
  const double fer0 = (area0 - kPi * 100) / (kPi * 100), fer2 = (area2 - kPi * 25) / (kPi * 25);
  EXPECT_NEAR(e.metrics.mean_fer, (fer0 + fer2) / 2, 1e-12);
}

TEST(Evaluator, VisitPolicyFliesToTheLateFire) {
  const Scenario s = three_fires();
  const Evaluation e = evaluate(s, {{0, 1, 2}}, {InfeasiblePolicy::visit, 1e6});
  const double q0 = hand_quench(hand_area(10, 10));
  // To fire 1 (50 m, 5 s), no quenching there, then to fire 2 (50 m, 5 s).
  const double start2 = 10 + q0 + 5 + 5;
  EXPECT_NEAR(e.schedule[2].start_s, start2, 1e-9);
  EXPECT_NEAR(e.schedule[2].quench_s, hand_quench(hand_area(5, start2)), 1e-9);
  EXPECT_EQ(e.metrics.infeasible, 1);
}

TEST(Evaluator, FiresInNoRouteAreInfeasible) {
  const Scenario s = three_fires();
  const Evaluation e = evaluate(s, {{2}});
  EXPECT_EQ(e.metrics.infeasible, 2);
  // Fire 2 straight from the origin: sqrt(100² + 100²) / 10 s.
  const double start = std::sqrt(2.0) * 10;
  EXPECT_NEAR(e.metrics.total_quench_time_s, hand_quench(hand_area(5, start)), 1e-9);
  EXPECT_EQ(evaluate_objective(s, {{2}}).infeasible, 2);
}

TEST(Evaluator, DeadlineIsStrict) {
  // A fire exactly at the UAV's position whose area is exactly A_c: T_d = 0 = T_s, infeasible.
  ScenarioSpec spec;
  spec.speed = kSpeed;
  spec.quench_rate = kQuench;
  spec.spread_rate = kSpread;
  spec.uavs = {{0, 0, {}, {}}};
  const double ac = std::pow(kQuench / (2 * std::sqrt(kPi) * kSpread), 2);
  spec.fires = {{0, 0, ac, {}, {}}};
  EXPECT_EQ(evaluate_objective(Scenario(spec), {{0}}).infeasible, 1);
  // Just inside: a start a hair before the deadline is feasible with a huge but finite Q.
  spec.fires = {{0, 0, ac * (1 - 1e-9), {}, {}}};
  const Evaluation e = evaluate(Scenario(spec), {{0}});
  EXPECT_EQ(e.metrics.infeasible, 0);
  EXPECT_TRUE(std::isfinite(e.metrics.total_quench_time_s));
  EXPECT_GT(e.metrics.total_quench_time_s, 5000);
}

TEST(Evaluator, TwoUavsAndGiantTourAgree) {
  ScenarioSpec spec;
  spec.speed = kSpeed;
  spec.quench_rate = kQuench;
  spec.spread_rate = kSpread;
  spec.uavs = {{0, 0, {}, {}}, {200, 0, {}, {}}};
  for (double x : {50.0, 100.0, 150.0, 250.0}) spec.fires.push_back({x, 0, kPi * 64, 8.0, {}});
  const Scenario s(spec);
  // UAV 0: 0 then 1; UAV 1: 3 then 2.
  const Routes routes = {{0, 1}, {3, 2}};
  const std::vector<int> order = {0, 1, 3, 2}, counts = {2, 2};
  const Objective a = evaluate_objective(s, routes), b = evaluate_objective(s, order, counts);
  EXPECT_EQ(a.infeasible, b.infeasible);
  EXPECT_DOUBLE_EQ(a.total_quench, b.total_quench);

  // By hand, UAV 1: to fire 3 is 50 m -> 5 s; then fire 2 is 100 m further -> 10 s.
  const double q3 = hand_quench(hand_area(8, 5)), q2 = hand_quench(hand_area(8, 5 + q3 + 10));
  const RouteResult r = evaluate_route(s, 1, routes[1]);
  EXPECT_NEAR(r.total_quench, q3 + q2, 1e-9);
  EXPECT_NEAR(r.completion, 15 + q3 + q2, 1e-9);
}

TEST(Evaluator, HeterogeneousUavUsesItsOwnSpeedAndQuenchRate) {
  ScenarioSpec spec;
  spec.speed = kSpeed;
  spec.quench_rate = kQuench;
  spec.spread_rate = kSpread;
  spec.uavs = {{0, 0, 20.0, 40.0}};  // twice as fast, twice the quench rate
  spec.fires = {{100, 0, kPi * 100, 10.0, 0.05}};
  const Scenario s(spec);
  EXPECT_FALSE(s.homogeneous());
  // Arrives at 5 s; radius 10 + 0.05·5 = 10.25 m; Q with φq = 40, φs = 0.05.
  const double area = kPi * 10.25 * 10.25, c = 2 * std::sqrt(kPi) * 0.05;
  const double q =
      2 * 40 / (c * c) * std::log(40 / (40 - c * std::sqrt(area))) - 2 * std::sqrt(area) / c;
  EXPECT_NEAR(evaluate(s, {{0}}).metrics.total_quench_time_s, q, 1e-9);
  // Its own deadline: critical radius 40/(2π·0.05) = 127.3 m reached at (127.32 - 10)/0.05 s.
  EXPECT_NEAR(s.deadline(0, 0), (40 / (2 * kPi * 0.05) - 10) / 0.05, 1e-6);
}

TEST(Evaluator, ObjectiveIsLexicographic) {
  constexpr std::int64_t one = kPriorityUnit;
  EXPECT_TRUE((Objective{0, 0, 1e9} < Objective{one, 1, 0}));
  EXPECT_TRUE((Objective{one, 1, 5} < Objective{one, 1, 6}));
  EXPECT_FALSE((Objective{one, 1, 6} < Objective{one, 1, 6}));
  // The weight decides, not the count: two fires of priority 1 before one of priority 3.
  EXPECT_TRUE((Objective{2 * one, 2, 1e9} < Objective{3 * one, 1, 0}));
}

TEST(Evaluator, ValidateRoutesNamesTheProblem) {
  const Scenario s = three_fires();
  EXPECT_FALSE(validate_routes(s, {{0, 1, 2}}).has_value());
  EXPECT_EQ(*validate_routes(s, {{0, 0}}), "routes[0][1] names fire 0 twice in one route");
  EXPECT_EQ(*validate_routes(s, {{3}}), "routes[0][0] must be a fire index in [0, 3) (got 3)");
  EXPECT_EQ(*validate_routes(s, {{0}, {1}}), "routes must have one list per UAV (1), got 2");
}

// Release times (docs/model.md#release-times), by hand: the UAV leaves its start at 30 s; fire 2
// is reported at 200 s with radius 5 m, so the UAV, there early, waits and starts on a 5 m fire,
// and that fire's deadline counts from 200 s: 200 + (45.47 − 5)/0.07 s.
// One UAV at the origin, available at `available_s`, and no fire yet.
ScenarioSpec one_uav(double available_s) {
  ScenarioSpec spec;
  spec.speed = kSpeed;
  spec.quench_rate = kQuench;
  spec.spread_rate = kSpread;
  UavSpec uav{0, 0, {}, {}};
  uav.available_s = available_s;
  spec.uavs = {uav};
  return spec;
}

// The UAV available at 30 s; fire 0 at (100, 0), r = 10 m, at once; fire 1 at (100, 100),
// r = 5 m, reported at 200 s.
Scenario released_and_reported() {
  ScenarioSpec spec = one_uav(30);
  spec.fires.push_back({100, 0, kPi * 100, 10.0, {}});
  FireSpec late{100, 100, kPi * 25, 5.0, {}};
  late.appears_s = 200;
  spec.fires.push_back(late);
  return Scenario(spec);
}

TEST(Evaluator, ReleaseTimesByHand) {
  const Scenario s = released_and_reported();

  const Evaluation e = evaluate(s, {{0, 1}});
  ASSERT_EQ(e.schedule.size(), 2u);
  const double start0 = 30 + 10, q0 = hand_quench(hand_area(10, start0));
  EXPECT_NEAR(e.schedule[0].start_s, start0, 1e-12);
  EXPECT_NEAR(e.schedule[0].quench_s, q0, 1e-9);
  ASSERT_LT(start0 + q0 + 10, 200.0);  // it arrives before the report
  EXPECT_EQ(e.schedule[1].start_s, 200.0);
  EXPECT_NEAR(e.schedule[1].start_area_m2, kPi * 25, 1e-9);
  EXPECT_NEAR(e.schedule[1].quench_s, hand_quench(kPi * 25), 1e-9);
  EXPECT_TRUE(e.schedule[1].feasible);

  const double critical_radius = kQuench / (2 * kPi * kSpread);
  EXPECT_NEAR(s.deadline(0, 1), 200 + (critical_radius - 5) / kSpread, 1e-9);
  EXPECT_NEAR(s.area_at(1, 300), hand_area(5, 100), 1e-9);
  EXPECT_NEAR(s.area_at(1, 100), kPi * 25, 1e-12);  // before its report: its reported size
}

// A fire reported late is served late: with the UAV available only after that fire's deadline
// measured from t = 0, the fire is still feasible, since its deadline counts from its report.
TEST(Evaluator, ALateReportMovesTheDeadline) {
  ScenarioSpec spec = one_uav(1000);  // past (45.47 − 10)/0.07 = 506.7 s
  FireSpec fire{100, 0, kPi * 100, 10.0, {}};
  spec.fires = {fire};
  EXPECT_FALSE(evaluate(Scenario(spec), {{0}}).schedule[0].feasible);
  spec.fires[0].appears_s = 900;
  const Evaluation e = evaluate(Scenario(spec), {{0}});
  EXPECT_TRUE(e.schedule[0].feasible);
  EXPECT_NEAR(e.schedule[0].start_s, 1010, 1e-12);
  EXPECT_NEAR(e.schedule[0].start_area_m2, hand_area(10, 110), 1e-9);
}

// A UAV known to be lost (docs/model.md#losses) serves only the quenches it finishes by then:
// by hand, the first fire ends at 20 + Q0; lost just after, the UAV still serves it, and the
// second fire becomes infeasible and is skipped (the UAV does not fly there).
TEST(Evaluator, AUavServesOnlyTheQuenchesItFinishesBeforeItIsLost) {
  ScenarioSpec spec = one_uav(0);
  spec.fires.push_back({200, 0, kPi * 100, 10.0, {}});
  spec.fires.push_back({400, 0, kPi * 100, 10.0, {}});
  const double end0 = 20 + hand_quench(hand_area(10, 20));
  spec.uavs[0].lost_s = end0 + 1e-6;
  const Evaluation e = evaluate(Scenario(spec), {{0, 1}});
  ASSERT_EQ(e.schedule.size(), 2u);
  EXPECT_TRUE(e.schedule[0].feasible);
  EXPECT_NEAR(e.schedule[0].end_s, end0, 1e-9);
  EXPECT_FALSE(e.schedule[1].feasible);
  EXPECT_EQ(e.metrics.infeasible, 1);
  spec.uavs[0].lost_s = end0 - 1e-6;  // lost a microsecond before the first quench would end
  EXPECT_EQ(evaluate(Scenario(spec), {{0, 1}}).metrics.infeasible, 2);
  spec.uavs[0].lost_s.reset();
  EXPECT_EQ(evaluate(Scenario(spec), {{0, 1}}).metrics.infeasible, 0);
}

// The flight legs (docs/model.md#schedules), by hand. Under skip, three_fires' UAV flies to fire
// 0 (100 m, 10 s) and then from fire 0 to fire 2 (100 m, 10 s) when its quench there ends: fire
// 1, reached too late, is not flown to.
TEST(EvaluatorLegs, UnderSkipTheLateFireIsNotFlownTo) {
  const Scenario s = three_fires();
  const Evaluation e = evaluate(s, {{0, 1, 2}});
  const double q0 = hand_quench(hand_area(10, 10));
  ASSERT_EQ(e.legs.size(), 2u);
  const Leg& first = e.legs[0];
  EXPECT_EQ(first.uav, 0);
  EXPECT_TRUE(first.from.is_start());
  EXPECT_EQ(first.to, Place::at_fire(0));
  EXPECT_EQ(first.depart_s, 0.0);
  EXPECT_NEAR(first.arrive_s, 10, 1e-12);
  EXPECT_EQ(first.task, 0);
  const Leg& second = e.legs[1];
  EXPECT_EQ(second.from, Place::at_fire(0));
  EXPECT_EQ(second.to, Place::at_fire(2));
  EXPECT_NEAR(second.depart_s, 10 + q0, 1e-9);
  EXPECT_NEAR(second.arrive_s, 10 + q0 + 10, 1e-9);
  EXPECT_EQ(second.task, 2);
  EXPECT_EQ(e.legs_of(0).size(), 2u);
}

// Under visit the UAV flies to fire 1 (50 m, 5 s), does nothing there and leaves for fire 2
// (50 m, 5 s) on arrival.
TEST(EvaluatorLegs, UnderVisitTheLateFireIsFlownTo) {
  const Scenario s = three_fires();
  const Evaluation e = evaluate(s, {{0, 1, 2}}, {InfeasiblePolicy::visit, 1e6});
  const double q0 = hand_quench(hand_area(10, 10));
  ASSERT_EQ(e.legs.size(), 3u);
  EXPECT_EQ(e.legs[1].from, Place::at_fire(0));
  EXPECT_EQ(e.legs[1].to, Place::at_fire(1));
  EXPECT_NEAR(e.legs[1].depart_s, 10 + q0, 1e-9);
  EXPECT_NEAR(e.legs[1].arrive_s, 10 + q0 + 5, 1e-9);
  EXPECT_EQ(e.legs[1].task, 1);
  EXPECT_EQ(e.legs[2].from, Place::at_fire(1));
  EXPECT_NEAR(e.legs[2].depart_s, 10 + q0 + 5, 1e-9);
  EXPECT_NEAR(e.legs[2].arrive_s, 10 + q0 + 10, 1e-9);
  EXPECT_EQ(e.legs[2].task, 2);
}

// Release times: the UAV leaves its start when it becomes available (30 s), not at t = 0, and
// a fire reported (200 s) after the UAV arrives there makes it wait: the leg ends at the
// arrival, the task starts at the report.
TEST(EvaluatorLegs, StartAtTheReleaseAndEndOnArrivalBeforeAReport) {
  const Evaluation e = evaluate(released_and_reported(), {{0, 1}});
  ASSERT_EQ(e.legs.size(), 2u);
  EXPECT_EQ(e.legs[0].depart_s, 30.0);
  EXPECT_NEAR(e.legs[0].arrive_s, 40, 1e-12);
  const double end0 = 40 + hand_quench(hand_area(10, 40));
  EXPECT_NEAR(e.legs[1].depart_s, end0, 1e-9);
  EXPECT_NEAR(e.legs[1].arrive_s, end0 + 10, 1e-9);  // 100 m at 10 m/s
  ASSERT_LT(e.legs[1].arrive_s, 200.0);
  EXPECT_EQ(e.schedule[e.legs[1].task].start_s, 200.0);
}

// Two UAVs, release times for both and for some fires, both policies: every leg agrees with the
// schedule, checked with distances computed here. A UAV's first leg leaves its start at its
// release, each later one the fire of the previous leg when that task ended; it arrives after
// dist/speed and its task starts then or at the report; the legs are the tasks flown to.
TEST(EvaluatorLegs, AgreeWithTheTasksAndTheDistances) {
  ScenarioSpec spec = one_uav(0);
  UavSpec second{600, 0, {}, {}};
  second.available_s = 45;
  second.speed = 7;
  spec.uavs.push_back(second);
  const std::vector<std::tuple<double, double, double, double>> fires = {
      {100, 0, 10, 0}, {100, 50, 50, 0}, {300, 80, 8, 120}, {500, 20, 12, 0}, {420, 300, 6, 400}};
  for (const auto& [x, y, r, appears] : fires) {
    FireSpec f{x, y, kPi * r * r, r, {}};
    f.appears_s = appears;
    spec.fires.push_back(f);
  }
  const Scenario s(spec);
  const Routes routes = {{0, 1, 2}, {3, 4}};
  for (const InfeasiblePolicy policy : {InfeasiblePolicy::skip, InfeasiblePolicy::visit}) {
    const Evaluation e = evaluate(s, routes, {policy, 1e6});
    std::size_t next = 0;
    for (int u = 0; u < 2; ++u) {
      double free = spec.uavs[u].available_s;
      double x = spec.uavs[u].x, y = spec.uavs[u].y;
      Place at = Place::start();
      const double speed = spec.uavs[u].speed.value_or(kSpeed);
      std::size_t flown = 0;
      for (; next < e.schedule.size() && e.schedule[next].uav == u; ++next) {
        const Task& t = e.schedule[next];
        if (!t.feasible && policy == InfeasiblePolicy::skip) continue;
        ASSERT_LT(flown, e.legs_of(u).size());
        const Leg& leg = e.legs_of(u)[flown++];
        const FireSpec& f = spec.fires[t.fire];
        EXPECT_EQ(leg.task, static_cast<int>(next));
        EXPECT_EQ(leg.uav, u);
        EXPECT_EQ(leg.from, at);
        EXPECT_EQ(leg.to, Place::at_fire(t.fire));
        EXPECT_NEAR(leg.depart_s, free, 1e-9);
        EXPECT_NEAR(leg.arrive_s, free + std::hypot(f.x - x, f.y - y) / speed, 1e-9);
        EXPECT_NEAR(t.start_s, std::max(leg.arrive_s, f.appears_s), 1e-9);
        free = t.end_s, x = f.x, y = f.y, at = Place::at_fire(t.fire);
      }
      EXPECT_EQ(flown, e.legs_of(u).size());
    }
    // Both policies see the too-late fire 1 in this plan, so the check covers both branches.
    EXPECT_FALSE(e.schedule[1].feasible);
    EXPECT_EQ(e.legs.size(), policy == InfeasiblePolicy::skip ? 4u : 5u);
  }
}

}  // namespace
}  // namespace garst
