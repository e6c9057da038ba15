// The fire physics a mission test derives again, not from garst's code (docs/model.md#fire-growth):
// free growth in closed form, and an RK4 integration of the mitigation equation.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "garst/model/scenario.hpp"

namespace garst::test {

inline const double kSqrtPi = std::sqrt(std::numbers::pi);

// A free fire's radius grows at φs, so sqrt(A) grows by sqrt(pi)·φs per second.
inline double grown(double area, double spread_rate, double dt) {
  const double root = std::sqrt(area) + kSqrtPi * spread_rate * dt;
  return root * root;
}

// Under one UAV: dA/dt = φs·P(A) − φq with the perimeter P(A) = 2·sqrt(pi)·sqrt(A).
struct Mitigation {
  double spread_rate, quench_rate;

  double rate(double area) const {
    return 2 * kSqrtPi * spread_rate * std::sqrt(std::max(area, 0.0)) - quench_rate;
  }
  double rk4_step(double a, double h) const {
    const double k1 = rate(a), k2 = rate(a + 0.5 * h * k1), k3 = rate(a + 0.5 * h * k2);
    const double k4 = rate(a + h * k3);
    return a + h * (k1 + 2 * k2 + 2 * k3 + k4) / 6;
  }
  // The area after `elapsed` seconds of mitigation from `area`, in `steps` equal RK4 steps.
  double area_after(double area, double elapsed, int steps) const {
    double a = area;
    for (int i = 0; i < steps; ++i) a = rk4_step(a, elapsed / steps);
    return std::max(a, 0.0);
  }
  // The time to take `area` to 0: RK4 steps of (A/φq)/steps (the fire shrinks at most at φq);
  // a step that would end at or below 0 is not taken but halved, so the last steps close in on
  // the moment the fire is out.
  double time_to_out(double area, int steps) const {
    double a = area, t = 0, h = area / quench_rate / steps;
    const double h_min = 1e-13 * h * steps;
    while (h > h_min) {
      const double next = rk4_step(a, h);
      if (next > 0) {
        a = next;
        t += h;
      } else {
        h /= 2;
      }
    }
    return t;
  }
};

inline Mitigation mitigation(const Scenario& s, int uav, int fire) {
  return {s.spread_rate(fire), s.quench_rate(uav)};
}

}  // namespace garst::test
