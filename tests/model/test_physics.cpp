// Fire physics against independent derivations: an RK4 integration of the mitigation ODE, the
// series of the quench time for tiny fires, and the definitions of A_c and T_d.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "garst/model/physics.hpp"
#include "support/ode.hpp"

namespace garst::physics {
namespace {

constexpr double kQuench = 20.0;  // φq, m²/s (the paper's)
constexpr double kSpread = 0.07;  // φs, m/s

// Time for dA/dt = φs·K·sqrt(A) − φq to take A from `area` to 0, by classic RK4 in time with a
// fixed step; the last step is cut by bisection on its length so that it lands on A = 0.
double rk4_quench_time(double area, double quench_rate, double spread_rate, int steps) {
  const double c = 2.0 * std::sqrt(std::numbers::pi) * spread_rate;
  auto rate = [&](double a) { return c * std::sqrt(std::max(a, 0.0)) - quench_rate; };
  auto step = [&](double a, double h) {
    const double k1 = rate(a), k2 = rate(a + h / 2 * k1), k3 = rate(a + h / 2 * k2),
                 k4 = rate(a + h * k3);
    return a + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  };
  // The fire always shrinks at least at the rate φq − c·sqrt(A0) and at most at φq; a step of
  // (A0/φq)/steps gives about `steps` steps for small fires and more near A_c.
  const double h = area / quench_rate / steps;
  double t = 0, a = area;
  while (step(a, h) > 0) {
    a = step(a, h);
    t += h;
  }
  double lo = 0, hi = h;  // step(a, lo) > 0 ≥ step(a, hi)
  for (int i = 0; i < 80; ++i) {
    const double mid = (lo + hi) / 2;
    (step(a, mid) > 0 ? lo : hi) = mid;
  }
  return t + (lo + hi) / 2;
}

TEST(Physics, CriticalAreaIsWherePerimeterGrowthEqualsQuenchRate) {
  const double ac = critical_area(kQuench, kSpread);
  // At A_c, dA/dt = φs·K·sqrt(A_c) − φq = 0.
  EXPECT_NEAR(kSpread * 2 * std::sqrt(std::numbers::pi) * std::sqrt(ac) - kQuench, 0.0, 1e-12);
  // By hand: 2·1.7724539·0.07 = 0.2481436; 20 / 0.2481436 = 80.59850; squared = 6496.12 m².
  EXPECT_NEAR(ac, 6496.12, 0.01);
}

TEST(Physics, DeadlineIsWhenFreeGrowthReachesCriticalArea) {
  const double ac = critical_area(kQuench, kSpread);
  for (double r0 : {1.0, 5.0, 10.0, 15.0, 40.0}) {
    const double a0 = std::numbers::pi * r0 * r0;
    const double td = deadline(a0, ac, kSpread);
    // Radius grows at φs: r(T_d) = sqrt(A_c/π).
    EXPECT_NEAR(r0 + kSpread * td, std::sqrt(ac / std::numbers::pi), 1e-9);
    EXPECT_NEAR(area_at(a0, kSpread, td), ac, 1e-8 * ac);
  }
}

TEST(Physics, GrowthIsCircleWithLinearRadius) {
  const double r0 = 7.0;
  const double a = area_at(std::numbers::pi * r0 * r0, kSpread, 100.0);
  EXPECT_NEAR(a, std::numbers::pi * (r0 + 7.0) * (r0 + 7.0), 1e-9);
}

TEST(Physics, QuenchTimeMatchesRk4IntegrationOverTheWholeRange) {
  const double ac = critical_area(kQuench, kSpread);
  // Areas from 1e-6·A_c to 0.999·A_c, log-spaced.
  for (int k = 0; k <= 24; ++k) {
    const double fraction = k == 24 ? 0.999 : std::pow(10.0, -6.0 + 0.25 * k);
    const double area = fraction * ac;
    const double closed = quench_time(area, kQuench, kSpread);
    const double numeric = rk4_quench_time(area, kQuench, kSpread, 20000);
    EXPECT_NEAR(closed, numeric, 1e-6 * numeric) << "A/A_c = " << fraction;
  }
}

TEST(Physics, PaperFormulaWithAInsteadOfSqrtAIsWrong) {
  // The printed formula would put K·φs·A inside the log; for a 10 m fire that exceeds φq and
  // the log is undefined, while the ODE plainly quenches it in ~18 s.
  const double area = std::numbers::pi * 100;
  const double c = 2 * std::sqrt(std::numbers::pi) * kSpread;
  EXPECT_GT(c * area, kQuench);
  EXPECT_NEAR(quench_time(area, kQuench, kSpread), rk4_quench_time(area, kQuench, kSpread, 20000),
              1e-5);
}

TEST(Physics, TinyFiresHaveNoCancellation) {
  // Q = A/φq·(1 + 2x/3 + x²/2 + 2x³/5 + …) with x = sqrt(A/A_c), from Q = (2φq/c²)·Σ x^k/k.
  // Four terms leave a relative error below x⁴/3 ≤ 4e-13 for x ≤ 1e-3.
  const double ac = critical_area(kQuench, kSpread);
  for (double fraction : {1e-16, 1e-12, 1e-9, 1e-6}) {
    const double area = fraction * ac;
    const double x = std::sqrt(fraction);
    const double series = area / kQuench * (1 + 2 * x / 3 + x * x / 2 + 2 * x * x * x / 5);
    EXPECT_NEAR(quench_time(area, kQuench, kSpread), series, 1e-12 * series) << fraction;
  }
  // Beyond, against the closed form in long double (11 more bits than the cancellation costs).
  for (double fraction : {1e-5, 1e-4, 1e-3, 1e-2, 0.1}) {
    const long double x = std::sqrt(static_cast<long double>(fraction));
    const long double c = 2 * std::sqrt(std::numbers::pi_v<long double>) * kSpread;
    const long double q = 2.0L * kQuench / (c * c) * (-std::log1p(-x) - x);
    const double closed = static_cast<double>(q);
    EXPECT_NEAR(quench_time(fraction * ac, kQuench, kSpread), closed, 1e-13 * closed) << fraction;
  }
}

TEST(Physics, QuenchShapeIsContinuousAtSeriesSwitch) {
  const double below = quench_shape(std::nextafter(0.1, 0.0));
  const double at = quench_shape(0.1);
  EXPECT_NEAR(below, at, 1e-15);
  EXPECT_NEAR(at, -std::log(0.9) - 0.1, 1e-16);
}

TEST(Physics, QuenchTimeGrowsWithStartTime) {
  const double ac = critical_area(kQuench, kSpread);
  const double a0 = std::numbers::pi * 10 * 10;
  const double td = deadline(a0, ac, kSpread);
  double previous = 0;
  for (int k = 0; k < 1000; ++k) {
    const double q = quench_time(area_at(a0, kSpread, td * k / 1000.0), kQuench, kSpread);
    EXPECT_GT(q, previous);
    previous = q;
  }
}

TEST(Physics, AtOrAboveCriticalAreaIsInfeasible) {
  const double ac = critical_area(kQuench, kSpread);
  EXPECT_TRUE(std::isinf(quench_time(ac, kQuench, kSpread)));
  EXPECT_TRUE(std::isinf(quench_time(2 * ac, kQuench, kSpread)));
  EXPECT_LT(deadline(ac, ac, kSpread), 1e-12);
  EXPECT_LT(deadline(2 * ac, ac, kSpread), 0.0);
  // Q → ∞ as A → A_c, like −(φq/(2π φs²))·ln(1 − sqrt(A/A_c)).
  double previous = quench_time(0.9 * ac, kQuench, kSpread);
  for (double eps : {1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12}) {
    const double q = quench_time((1 - eps) * ac, kQuench, kSpread);
    EXPECT_GT(q, previous);
    previous = q;
  }
  EXPECT_GT(previous, 10 * quench_time(0.9 * ac, kQuench, kSpread));
}

// A(τ) under mitigation against an RK4 integration of dA/dt = φs·K·sqrt(A) − φq over τ, from
// small to near-critical fires and at several fractions of the quench time.
using test::rk4_area_after;

TEST(Physics, AreaUnderMitigationMatchesRk4) {
  const double ac = critical_area(kQuench, kSpread);
  for (const double fraction_of_ac : {1e-4, 0.01, 0.1, 0.5, 0.9}) {
    const double a0 = fraction_of_ac * ac;
    const double q = quench_time(a0, kQuench, kSpread);
    for (const double part : {0.0, 0.1, 0.5, 0.9, 0.99}) {
      const double tau = part * q;
      const double numeric = rk4_area_after(a0, kQuench, kSpread, tau, 20000);
      EXPECT_NEAR(area_under_mitigation(a0, kQuench, kSpread, tau), numeric, 1e-6 * a0)
          << "A0 = " << fraction_of_ac << "·A_c, τ = " << part << "·Q";
    }
    EXPECT_EQ(area_under_mitigation(a0, kQuench, kSpread, q), 0.0);
    EXPECT_EQ(area_under_mitigation(a0, kQuench, kSpread, 2 * q), 0.0);
  }
  // At or above A_c nothing shrinks.
  EXPECT_EQ(area_under_mitigation(ac, kQuench, kSpread, 100.0), ac);
}

// A spray too weak to shrink the fire (a crew waiting for its next member) slows its growth:
// against the same RK4 integration, from just past the critical area to far past it, and at
// rates from a tenth of what the fire needs to almost all of it.
TEST(Physics, AreaUnderWeakSprayMatchesRk4) {
  const double ac = critical_area(kQuench, kSpread);
  for (const double times_ac : {1.0001, 1.5, 4.0, 50.0}) {
    const double a0 = times_ac * ac;
    for (const double rate_share : {0.1, 0.5, 0.99}) {
      const double rate = rate_share * kQuench;
      if (a0 < critical_area(rate, kSpread)) continue;
      for (const double tau : {1.0, 60.0, 1800.0}) {
        const double numeric = rk4_area_after(a0, rate, kSpread, tau, 20000);
        EXPECT_NEAR(area_under_weak_spray(a0, rate, kSpread, tau), numeric, 1e-7 * numeric)
            << "A0 = " << times_ac << "·A_c, rate " << rate_share << "·φq, τ = " << tau;
        EXPECT_NEAR(area_under_spray(a0, rate, kSpread, tau), numeric, 1e-7 * numeric);
      }
    }
  }
  // At A_c exactly the spray holds the fire; without a spray it is free growth.
  EXPECT_DOUBLE_EQ(area_under_weak_spray(ac, kQuench, kSpread, 100.0), ac);
  EXPECT_EQ(area_under_weak_spray(2 * ac, 0.0, kSpread, 100.0), area_at(2 * ac, kSpread, 100.0));
  // A rate that can shrink the fire is mitigation.
  EXPECT_EQ(area_under_spray(0.5 * ac, kQuench, kSpread, 10.0),
            area_under_mitigation(0.5 * ac, kQuench, kSpread, 10.0));
}

// quench_shape_inverse and area_under_weak_spray skip the evaluations of their bisection whose
// outcome a certified window decides, never the result: against the same bisection with every
// step evaluated (certify = false), bit for bit, over shapes from 1e-200 to past F's range (and
// at F's branch point 0.1), and weak sprays from a rounding past A_c to 100 times it, at rates,
// spread rates and times far beyond the model's.
TEST(Physics, CertifiedInversesAreThePlainBisectionToTheBit) {
  std::mt19937_64 gen(21);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto same = [](double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
  };
  for (int k = 0; k < 200000; ++k) {
    double shape = 0;
    switch (k % 4) {
      case 0: shape = std::pow(10.0, -200.0 + 202.0 * unit(gen)); break;
      case 1: shape = quench_shape(unit(gen)); break;
      case 2:
        shape = quench_shape(std::nextafter(0.1, k % 8 < 4 ? 0.0 : 1.0) + 1e-15 * unit(gen));
        break;
      default: shape = 40 * unit(gen); break;
    }
    const double certified = quench_shape_inverse(shape),
                 plain = quench_shape_inverse(shape, false);
    ASSERT_TRUE(same(certified, plain))
        << std::hexfloat << "shape " << shape << ": " << certified << " vs " << plain;
  }
  for (int k = 0; k < 100000; ++k) {
    const double spread = std::pow(10.0, -2.0 + 2.0 * unit(gen));
    const double rate = std::pow(10.0, -1.0 + 3.0 * unit(gen));
    const double past = k % 3 == 0 ? std::pow(10.0, -15.0 + 13.0 * unit(gen)) : 100 * unit(gen);
    const double a0 = critical_area(rate, spread) * (1 + past);
    const double tau = std::pow(10.0, -4.0 + 9.0 * unit(gen));
    const double certified = area_under_weak_spray(a0, rate, spread, tau);
    const double plain = area_under_weak_spray(a0, rate, spread, tau, false);
    ASSERT_TRUE(same(certified, plain)) << std::hexfloat << "A0 " << a0 << ", rate " << rate
                                        << ", spread " << spread << ", tau " << tau;
  }
}

// The inverse of the quench time: the area left after τ needs exactly Q(A0) − τ more.
TEST(Physics, AreaUnderMitigationInvertsTheQuenchTime) {
  const double ac = critical_area(kQuench, kSpread);
  for (const double fraction_of_ac : {1e-9, 1e-3, 0.3, 0.999}) {
    const double a0 = fraction_of_ac * ac;
    const double q = quench_time(a0, kQuench, kSpread);
    for (const double part : {0.25, 0.75}) {
      const double left = area_under_mitigation(a0, kQuench, kSpread, part * q);
      EXPECT_NEAR(quench_time(left, kQuench, kSpread), (1 - part) * q, 1e-9 * q);
    }
  }
}

}  // namespace
}  // namespace garst::physics
