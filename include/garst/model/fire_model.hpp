// One fire's growth law (docs/model.md#the-fire-model): the one place that says how a fire
// grows, how long a quench at a given total rate takes, and what it looks like. Every other
// part of garst asks these questions of the scenario's fire models (Scenario::fire_model()),
// never of the closed forms in physics.hpp.
//
// Two fires are modelled, one formula serves both. Without wind a fire is a circle whose radius
// grows at its spread rate φs. With a mid-flame wind it is the BehavePlus ellipse: the head runs
// downwind at R = φs, the back upwind at R_b = R·(1 − e)/(1 + e), and the shape (length-to-width
// LW = 1 + 0.25·U, U the wind speed in mph) stays the same as it grows, so sqrt(A) still grows
// linearly. Such an ellipse grows in area exactly as a circle spreading at the *equivalent spread
// rate* φe = (R + R_b)/(2·sqrt(LW)) does; the circle's closed forms (physics.hpp) apply with φs
// replaced by φe, and wind 0 gives φe = φs to the bit.
//
// THE MONOTONICITY RULE. For a fire model and a UAV, a later start never ends a task earlier:
// if t1 ≤ t2 then Q(t1) ≤ Q(t2) and t1 + Q(t1) ≤ t2 + Q(t2), where Q(t) is the quench time of a
// task started at t (Scenario::quench_time_from), +inf once the fire is past the critical area.
// It holds because the area at the start grows with t and the quench time grows with the area.
// exact's Pareto labels (src/solvers/exact.cpp, and the set DP memetic shares with it) and the
// lower bound (src/solvers/bound.cpp) rely on it; the route cache's pruning
// (search/route_cache.hpp) needs only Q ≥ 0. tests/model/test_fire_model.cpp checks the rule for
// every fire model. A new fire model must keep it, or change the places that rely on it.
#pragma once

namespace garst {

// An ellipse as drawn: centred (centre_dx, centre_dy) metres from the fire's point (the
// ignition point, at the ellipse's rear focus), with its major axis along the unit vector
// (heading_x, heading_y), the direction the head runs, in the scenario's frame (x east, y north).
struct FireEllipse {
  double centre_dx = 0, centre_dy = 0;
  double semi_major = 0, semi_minor = 0;  // m
  double heading_x = 1, heading_y = 0;
};

class FireModel {
 public:
  // A fire whose head spreads at `spread_rate` m/s, with a mid-flame wind of `wind_speed` m/s
  // (≥ 0) blowing from `wind_from_deg` (degrees clockwise from north, where the wind comes
  // from, as weather reports give it). Wind 0 is the circle.
  explicit FireModel(double spread_rate, double wind_speed = 0, double wind_from_deg = 0);

  double spread_rate() const { return head_rate_; }            // R: the head's rate, m/s
  double backing_rate() const { return backing_rate_; }        // R_b, m/s (= R without wind)
  double length_to_width() const { return length_to_width_; }  // LW (1 without wind)
  double eccentricity() const { return eccentricity_; }        // e (0 without wind)
  // φe: the spread rate of the circle whose area grows as this fire's does.
  double equivalent_spread_rate() const { return equivalent_rate_; }
  bool windless() const { return length_to_width_ == 1; }
  // The unit vector the head runs along, in the scenario's frame (x east, y north).
  double heading_x() const { return heading_x_; }
  double heading_y() const { return heading_y_; }

  // Free growth: the area `elapsed` s after the fire had `area` m².
  double area_after(double area, double elapsed) const;
  // How long free growth takes from `from_area` to `to_area` (negative when to < from).
  double growth_time(double from_area, double to_area) const;
  // The largest area a total quench rate (m²/s; one UAV's, or a team's summed) can still shrink.
  double critical_area(double quench_rate) const;
  // The time to put the fire out from `area` at a total quench rate; +inf at or past the
  // critical area.
  double quench_time(double area, double quench_rate) const;
  // The area `elapsed` s after a quench at `quench_rate` started on `area` (0 once it is out).
  double area_under_mitigation(double area, double quench_rate, double elapsed) const;
  // The area `elapsed` s after a spray at `quench_rate` began on `area`, whether that rate
  // shrinks the fire or only slows its growth (a crew waiting for its next member).
  double area_under_spray(double area, double quench_rate, double elapsed) const;
  // The fire's outline when its area is `area`.
  FireEllipse ellipse(double area) const;

 private:
  double head_rate_ = 0, backing_rate_ = 0, length_to_width_ = 1, eccentricity_ = 0;
  double equivalent_rate_ = 0;
  double heading_x_ = 1, heading_y_ = 0;
};

}  // namespace garst
