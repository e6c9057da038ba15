// The fire models (model/fire_model.hpp) against independent derivations: the wind-driven
// ellipse's geometry integrated numerically from the BehavePlus rates (written out here, not
// taken from the model), the circle recovered to the bit at wind 0, and the monotonicity rule
// (a later start never ends a task earlier) as a property over random fires of every model.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>

#include "garst/model/fire_model.hpp"
#include "garst/model/physics.hpp"
#include "garst/model/scenario.hpp"

namespace garst {
namespace {

constexpr double kPi = std::numbers::pi;

// The BehavePlus ellipse as its manual gives it: LW = 1 + 0.25·U (U in mph), e = sqrt(LW²−1)/LW,
// backing rate R·(1 − e)/(1 + e). The fire's length 2a grows at R + R_b; its width is 2a/LW.
struct Behave {
  double head, back, lw, e;
  Behave(double spread_rate, double wind_mps) : head(spread_rate) {
    const double mph = wind_mps * 3600.0 / 1609.344;
    lw = 1 + 0.25 * mph;
    e = std::sqrt(lw * lw - 1) / lw;
    back = head * (1 - e) / (1 + e);
  }
  double semi_major_rate() const { return (head + back) / 2; }
  double area_of(double semi_major) const { return kPi * semi_major * semi_major / lw; }
  double semi_major_of(double area) const { return std::sqrt(area * lw / kPi); }
  // dA/dt of the free ellipse with area A: A = π a²/LW, so dA/dt = 2π a a′/LW.
  double growth(double area) const {
    return 2 * kPi * semi_major_of(area) * semi_major_rate() / lw;
  }
};

// dA/dt = growth(A) − φq by classic RK4 from `area` for `duration` s (or to A = 0, whichever is
// first; then 0). Fixed steps of h.
double rk4_area(const Behave& f, double area, double quench_rate, double duration, double h) {
  auto rate = [&](double a) { return f.growth(std::max(a, 0.0)) - quench_rate; };
  double t = 0, a = area;
  while (t < duration && a > 0) {
    const double step = std::min(h, duration - t);
    const double k1 = rate(a), k2 = rate(a + step / 2 * k1), k3 = rate(a + step / 2 * k2),
                 k4 = rate(a + step * k3);
    a += step / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    t += step;
  }
  return std::max(a, 0.0);
}

// The time RK4 takes to bring the area to 0, to within the bisection of the last step.
double rk4_quench_time(const Behave& f, double area, double quench_rate, double h) {
  double lo = 0, hi = 1;
  while (rk4_area(f, area, quench_rate, hi, h) > 0) hi *= 2;
  for (int i = 0; i < 60; ++i) {
    const double mid = (lo + hi) / 2;
    (rk4_area(f, area, quench_rate, mid, h) > 0 ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

TEST(FireModel, WindZeroIsTheCircleToTheBit) {
  for (const double spread : {0.01, 0.07, 0.3}) {
    const FireModel m(spread, 0, 123);
    EXPECT_EQ(m.equivalent_spread_rate(), spread);
    EXPECT_EQ(m.backing_rate(), spread);
    EXPECT_TRUE(m.windless());
    for (const double area : {10.0, 500.0, 3000.0}) {
      EXPECT_EQ(m.area_after(area, 77), physics::area_at(area, spread, 77));
      EXPECT_EQ(m.quench_time(area, 20), physics::quench_time(area, 20, spread));
      EXPECT_EQ(m.critical_area(20), physics::critical_area(20, spread));
      EXPECT_EQ(m.area_under_mitigation(area, 20, 9),
                physics::area_under_mitigation(area, 20, spread, 9));
      const FireEllipse e = m.ellipse(area);
      EXPECT_DOUBLE_EQ(e.semi_major, std::sqrt(area / kPi));
      EXPECT_EQ(e.semi_major, e.semi_minor);
      EXPECT_EQ(e.centre_dx, 0);
      EXPECT_EQ(e.centre_dy, 0);
    }
  }
}

TEST(FireModel, ScenarioWithoutWindFieldsEqualsWindZero) {
  ScenarioSpec a;
  UavSpec uav;
  FireSpec fire;
  fire.x = 300, fire.y = 400, fire.initial_area = 200;
  a.uavs = {uav};
  a.fires = {fire};
  ScenarioSpec b = a;
  b.fires[0].wind_speed = 0;
  b.fires[0].wind_from_deg = 270;
  const Scenario sa(a), sb(b);
  EXPECT_EQ(sa.deadline(0, 0), sb.deadline(0, 0));
  EXPECT_EQ(sa.critical_area(0, 0), sb.critical_area(0, 0));
  for (const double t : {0.0, 10.0, 100.0})
    EXPECT_EQ(sa.quench_time_from(0, 0, t), sb.quench_time_from(0, 0, t));
  EXPECT_TRUE(sa.homogeneous());
  EXPECT_TRUE(sb.homogeneous());
}

TEST(FireModel, EllipseRatesAreBehavePlusByHand) {
  // 4.4704 m/s = 10 mph: LW = 3.5, e = sqrt(11.25)/3.5 = 0.958315, R_b = R·0.041685/1.958315.
  const FireModel m(0.1, 4.4704, 0);
  EXPECT_NEAR(m.length_to_width(), 3.5, 1e-12);
  EXPECT_NEAR(m.eccentricity(), 0.9583148, 1e-7);
  EXPECT_NEAR(m.backing_rate(), 0.1 * 0.0416852 / 1.9583148, 1e-8);
  // φe = (R + R_b)/(2·sqrt(LW)) = 0.1021286/3.7416574 = 0.0272951.
  EXPECT_NEAR(m.equivalent_spread_rate(), 0.0272951, 1e-7);
}

TEST(FireModel, EllipseHeadAndBackRunAtTheirRatesFromTheIgnitionPoint) {
  // Started from a point at t = 0, after t seconds the head is R·t downwind of the ignition point
  // and the back R_b·t upwind, the width (2a/LW) in between. Wind from the west (270°): the head
  // runs east, +x.
  const Behave b(0.08, 6.0);
  const FireModel m(0.08, 6.0, 270);
  for (const double t : {60.0, 600.0, 3600.0}) {
    const FireEllipse e = m.ellipse(m.area_after(0, t));
    EXPECT_NEAR(e.heading_x, 1, 1e-12);
    EXPECT_NEAR(e.heading_y, 0, 1e-12);
    EXPECT_NEAR(e.centre_dx + e.semi_major, b.head * t, 1e-9 * t);   // the head
    EXPECT_NEAR(e.centre_dx - e.semi_major, -b.back * t, 1e-9 * t);  // the back
    EXPECT_NEAR(e.semi_minor, e.semi_major / b.lw, 1e-12 * t);
    EXPECT_NEAR(e.centre_dy, 0, 1e-12);
  }
  // Wind from the north-east (45°): the head runs south-west.
  const FireEllipse sw = FireModel(0.08, 6.0, 45).ellipse(1000);
  EXPECT_NEAR(sw.heading_x, -std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(sw.heading_y, -std::sqrt(0.5), 1e-12);
}

TEST(FireModel, EllipseGrowthAndQuenchMatchANumericalIntegration) {
  const double quench = 20;
  for (const double wind : {0.0, 2.0, 5.0, 12.0}) {
    for (const double spread : {0.05, 0.15}) {
      const Behave b(spread, wind);
      const FireModel m(spread, wind, 90);
      // Free growth: the semi-major axis grows linearly, A = π a²/LW.
      const double a0 = 400;
      for (const double t : {100.0, 1000.0}) {
        const double expected = b.area_of(b.semi_major_of(a0) + b.semi_major_rate() * t);
        EXPECT_NEAR(m.area_after(a0, t), expected, 1e-9 * expected) << wind << " " << spread;
        EXPECT_NEAR(m.growth_time(a0, expected), t, 1e-7 * t);
      }
      // The critical area: growth(A_c) = φq.
      const double ac = m.critical_area(quench);
      EXPECT_NEAR(b.growth(ac), quench, 1e-9 * quench);
      // Quench time and the area under mitigation, for fires well below and near A_c.
      for (const double share : {0.05, 0.5, 0.9}) {
        const double area = share * ac;
        const double q = m.quench_time(area, quench);
        const double h = q / 4000;
        EXPECT_NEAR(rk4_quench_time(b, area, quench, h), q, 1e-5 * q) << wind << " " << share;
        for (const double part : {0.25, 0.75}) {
          const double expected = rk4_area(b, area, quench, part * q, h);
          EXPECT_NEAR(m.area_under_mitigation(area, quench, part * q), expected, 1e-5 * area);
        }
      }
      EXPECT_EQ(m.quench_time(ac * 1.0001, quench), INFINITY);
    }
  }
}

// THE MONOTONICITY RULE (model/fire_model.hpp), for circles and wind-driven ellipses, reported
// late or at once, through the scenario's precomputed per-pair quench time that the evaluator
// uses: for t1 ≤ t2, Q(t1) ≤ Q(t2) and t1 + Q(t1) ≤ t2 + Q(t2).
RC_GTEST_PROP(FireModel, ALaterStartNeverEndsATaskEarlier, ()) {
  ScenarioSpec spec;
  UavSpec uav;
  uav.quench_rate = *rc::gen::inRange(1, 200);
  spec.uavs = {uav};
  FireSpec fire;
  fire.x = 100, fire.y = 100, fire.initial_area = *rc::gen::inRange(1, 5000);
  fire.spread_rate = *rc::gen::inRange(1, 300) / 1000.0;
  if (*rc::gen::arbitrary<bool>()) {  // a wind-driven fire; else the circle
    fire.wind_speed = *rc::gen::inRange(0, 3000) / 100.0;
    fire.wind_from_deg = *rc::gen::inRange(0, 360);
  }
  fire.appears_s = *rc::gen::element(0.0, 250.0);
  spec.fires = {fire};
  const Scenario s(spec);
  const double horizon = std::max(2 * s.deadline(0, 0), 10.0);
  const double t1 = fire.appears_s + *rc::gen::inRange(0, 10000) / 10000.0 * horizon;
  const double t2 = t1 + *rc::gen::inRange(0, 10000) / 10000.0 * horizon;
  const double q1 = s.quench_time_from(0, 0, t1), q2 = s.quench_time_from(0, 0, t2);
  RC_ASSERT(q1 >= 0);
  RC_ASSERT(q1 <= q2);
  RC_ASSERT(t1 + q1 <= t2 + q2);
  // And the same through the fire model's own quench time from the area at the start.
  const FireModel& m = s.fire_model(0);
  const double r1 = m.quench_time(s.area_at(0, t1), s.quench_rate(0));
  const double r2 = m.quench_time(s.area_at(0, t2), s.quench_rate(0));
  RC_ASSERT(r1 <= r2);
  RC_ASSERT(t1 + r1 <= t2 + r2);
}

}  // namespace
}  // namespace garst
