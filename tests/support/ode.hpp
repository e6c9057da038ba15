// Numerical integration of the fire's area under a quench, independent of the closed forms of
// model/physics.hpp: the oracle of the physics tests and of the missions that stop a quench.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace garst::test {

// A after `elapsed` s of dA/dt = φs·2·sqrt(pi)·sqrt(A) − φq (a circle whose radius grows at φs,
// sprayed at φq), by classic RK4 in `steps` steps.
inline double rk4_area_after(double area, double quench_rate, double spread_rate, double elapsed,
                             int steps) {
  const double c = 2.0 * std::sqrt(std::numbers::pi) * spread_rate;
  auto rate = [&](double a) { return c * std::sqrt(std::max(a, 0.0)) - quench_rate; };
  const double h = elapsed / steps;
  double a = area;
  for (int i = 0; i < steps; ++i) {
    const double k1 = rate(a), k2 = rate(a + h / 2 * k1), k3 = rate(a + h / 2 * k2),
                 k4 = rate(a + h * k3);
    a += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return a;
}

}  // namespace garst::test
