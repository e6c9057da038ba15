// Fire physics of docs/model.md: circular fire growth, critical area, deadline, quench time.
//
// Notation: A area (m²), φs spread rate (m/s), φq quench rate (m²/s), K = 2·sqrt(pi).
// Everything is expressed through the dimensionless "load" x = K·φs·sqrt(A)/φq = sqrt(A/A_c):
// a UAV can shrink the fire iff x < 1, and x grows linearly in time while the fire is free.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace garst::physics {

inline constexpr double kSqrtPi = 1.7724538509055160273;  // sqrt(pi)
inline constexpr double kK = 2.0 * kSqrtPi;               // K = 2·sqrt(pi): perimeter = K·sqrt(A)

// A_c = (φq / (K·φs))²: the largest area whose perimeter growth one UAV can still outpace.
inline double critical_area(double quench_rate, double spread_rate) {
  const double r = quench_rate / (kK * spread_rate);
  return r * r;
}

// Free growth: sqrt(A(t)) = sqrt(A0) + sqrt(pi)·φs·t (the radius grows linearly at φs).
inline double area_at(double initial_area, double spread_rate, double t) {
  const double s = std::sqrt(initial_area) + kSqrtPi * spread_rate * t;
  return s * s;
}

// T_d = (sqrt(A_c) − sqrt(A0)) / (sqrt(pi)·φs); negative when A0 > A_c (infeasible from t = 0).
inline double deadline(double initial_area, double critical, double spread_rate) {
  return (std::sqrt(critical) - std::sqrt(initial_area)) / (kSqrtPi * spread_rate);
}

// F(x) = −ln(1 − x) − x = Σ_{k≥2} x^k / k, for 0 ≤ x < 1.
// For small x the closed form subtracts two nearly equal numbers; the series is exact to
// rounding there. For x < 0.1 the 18-term series truncation is below 2·x^16/18 relative < 1e-17.
inline double quench_shape(double x) {
  if (x < 0.1) {
    double sum = 0.0;  // Horner on Σ_{k=2}^{19} x^(k-2)/k, then times x²
    for (int k = 19; k >= 2; --k) sum = sum * x + 1.0 / k;
    return sum * x * x;
  }
  return -std::log1p(-x) - x;
}

// Quench time from area A at the start of mitigation, solving dA/dt = φs·K·sqrt(A) − φq to A = 0.
//
// Derivation: with s = sqrt(A), dA = 2s ds, so dt = 2s ds / (c·s − φq) with c = K·φs. Integrating
// s from sqrt(A) down to 0:  Q = ∫_0^{sqrt A} 2s/(φq − c s) ds
//                              = (2φq/c²)·ln(φq/(φq − c·sqrt A)) − 2·sqrt(A)/c.
// (The paper prints A instead of sqrt(A) inside the logarithm: a typo, the units do not match.)
// With x = c·sqrt(A)/φq this is Q = (2φq/c²)·F(x); Q ≈ A/φq·(1 + 2x/3 + …) and Q → ∞ as A → A_c.
// Returns +inf when A ≥ A_c.
inline double quench_time(double area, double quench_rate, double spread_rate) {
  const double c = kK * spread_rate;
  const double x = c * std::sqrt(area) / quench_rate;
  if (!(x < 1.0)) return INFINITY;
  return 2.0 * quench_rate / (c * c) * quench_shape(x);
}

// The bisection both inverses below run, by halving [lo, hi] (mid = lo + (hi − lo)/2) while a
// double lies strictly between, mid going to lo when less(mid) (the function at mid is below its
// target), else to hi; returns hi. `below` and `above` say where less() is known without
// evaluating it: true at every double ≤ below, false at every double ≥ above. With below = −inf
// and above = +inf every step evaluates less(); with a certified window the steps outside it
// only compare, and the result is the same double, since every step goes the same way.
template <class Less>
double bisect(double lo, double hi, double below, double above, Less less) {
  for (int i = 0; i < 200 && lo < hi; ++i) {
    const double mid = lo + (hi - lo) / 2;
    if (mid <= lo || mid >= hi) break;  // no double strictly between: converged
    const bool goes_low = mid <= below ? true : mid >= above ? false : less(mid);
    (goes_low ? lo : hi) = mid;
  }
  return hi;
}

// A bound on quench_shape's relative error at loads x ≥ `at`, |F̃(x) − F(x)| ≤ ρ·F(x), three
// times the rounding analysis (u = 2^-53): the series adds positive terms, each step's rounding
// carried on multiplied by x ≤ 0.1, about 6u in all; the closed form's log1p (within an ulp, 2u)
// returns x + F, so its error over F is at most 2u·(1 + x/F) + u ≤ 2u·(1 + 2/x) + u (F ≥ x²/2).
inline double quench_shape_error(double at) {
  constexpr double u = 0x1.0p-53;
  if (at < 0.1) return 3 * 6 * u;  // the series below 0.1 (the closed form above is ≤ 129u)
  return 3 * std::max(6 * u, u * (3 + 4 / at));
}

// The load x whose quench_shape is `shape` (≥ 0): the inverse of F on [0, 1), by bisection.
// F is increasing (F'(x) = x/(1 − x) > 0), and F(x) ≥ x²/2, so the root lies in
// [0, min(1, sqrt(2·shape))]: an interval of the root's own size, which the halvings narrow to
// adjacent doubles (about 55 of them) for tiny and large loads alike.
//
// `certify` = false evaluates F at every step (the reference); true gives the same double in
// about 14 evaluations of F instead of 55. Halley's method finds the root r first (2 or 3 steps);
// F is then evaluated at r·(1 ∓ 1e-13), and where F̃ there is below (above) shape by more than
// its error, every double below (above) that point has F̃ below (at or above) shape too, since F
// is increasing: for x ≤ a, F̃(x) ≤ (1 + ε)·F(x) ≤ (1 + ε)·F(a) ≤ (1 + ε)/(1 − ε)·F̃(a). The
// bisection then evaluates F only inside that window (about 10 steps: 2e-13 relative is some
// 10 halvings above adjacent doubles). A point that does not certify leaves its side evaluated.
inline double quench_shape_inverse(double shape, bool certify = true) {
  if (!(shape > 0)) return 0.0;
  const double guess = std::sqrt(2.0 * shape);  // F(x) ≥ x²/2, so the root is at most this
  const double hi = guess < 1.0 ? guess : 1.0;
  const auto less = [&](double x) { return quench_shape(x) < shape; };
  if (!certify) return bisect(0.0, hi, -INFINITY, INFINITY, less);
  // Away from the ends of F's range (subnormal shapes, loads within rounding of 1) the plain
  // bisection, whose cost matters less than its care.
  if (!(shape > 1e-250 && shape < 20)) return bisect(0.0, hi, -INFINITY, INFINITY, less);
  // Halley's method from the inverted series g − g²/3 + g³/36 (g = sqrt(2y)) for small loads,
  // else from 1 − e^(−y−1) (F there is y + e^(−y−1)); cubic, so a step below 1e-6 leaves an
  // error far below a double's.
  double x = guess < 0.5 ? guess * (1.0 - guess / 3.0 + guess * guess / 36.0)
                         : 1.0 - std::exp(-shape - 1.0);
  for (int i = 0; i < 5; ++i) {  // f = F − y, f' = x/(1 − x), f'' = 1/(1 − x)²
    const double f = quench_shape(x) - shape, one_minus = 1.0 - x;
    const double d1 = x / one_minus, d2 = 1.0 / (one_minus * one_minus);
    const double step = 2.0 * f * d1 / (2.0 * d1 * d1 - f * d2);
    const double next = x - step;
    if (!(next > 0 && next < 1)) break;
    x = next;
    if (std::abs(step) < 1e-6 * x) break;
  }
  // The window: where F̃ is off shape by 4 times its error bound ρ, on each side (x·F'/F =
  // x²/((1 − x)·F) converts F's relative change to x's).
  const double rho = quench_shape_error(x * 0.999);
  const double width = 4 * rho * shape * (1.0 - x) / (x * x) + 0x1.0p-50;
  const double a = x * (1.0 - width), b = x * (1.0 + width);
  if (!(a > 0)) return bisect(0.0, hi, -INFINITY, INFINITY, less);
  // For x ≤ a: F̃(x) ≤ F(x) + err(x) ≤ F(a) + err(a) ≤ F̃(a) + 2·err(a), the absolute error
  // 2u·(x + F) + u·F (or the series' 6u·F) growing with x; for x ≥ b: F̃(x) ≥ (1 − ρ(b))·F(x).
  const double rho_a = quench_shape_error(a), fa = quench_shape(a);
  const double err_a = a < 0.1 ? rho_a * fa : 3 * (2 * 0x1.0p-53 * (a + fa) + 0x1.0p-53 * fa);
  const double below = fa + 2.5 * err_a < shape ? a : -INFINITY;
  const double above =
      b < 1.0 && quench_shape(b) * (1.0 - 3 * quench_shape_error(b)) >= shape ? b : INFINITY;
  return bisect(0.0, hi, below, above, less);
}

// The area of a fire under mitigation τ seconds after one UAV started on it at area A0 < A_c:
// the solution of dA/dt = φs·K·sqrt(A) − φq. With the quench time measured as Q(A) = scale·F(x)
// (quench_time above), the time to go from A0 to A is Q(A0) − Q(A), so A(τ) is the area whose
// remaining quench time is Q(A0) − τ: x = F⁻¹((Q(A0) − τ)/scale), A = (x·φq/c)². 0 once τ ≥ Q(A0);
// A0 itself (growth, not mitigation, is another formula) when A0 ≥ A_c.
inline double area_under_mitigation(double initial_area, double quench_rate, double spread_rate,
                                    double elapsed) {
  const double c = kK * spread_rate;
  const double x0 = c * std::sqrt(initial_area) / quench_rate;
  if (!(x0 < 1.0)) return initial_area;
  if (!(elapsed > 0)) return initial_area;
  const double scale = 2.0 * quench_rate / (c * c);
  const double remaining = scale * quench_shape(x0) - elapsed;
  if (!(remaining > 0)) return 0.0;
  const double s = quench_shape_inverse(remaining / scale) * quench_rate / c;
  return s * s;
}

// The area of a fire τ seconds after a spray of total rate φq too weak to shrink it
// (A0 ≥ A_c of that rate) began on area A0: the crew present is waiting for another member
// (docs/model.md#crews). dA/dt = c·sqrt(A) − φq ≥ 0 with c = K·φs; with s = sqrt(A) the time to
// grow from s0 to s is
//   t(s) = (2/c)·(s − s0) + (2φq/c²)·ln((c·s − φq)/(c·s0 − φq)),
// increasing in s, and ds/dt = (c·s − φq)/(2s) ≤ c/2 puts the root in [s0, s0 + c·τ/2]; bisection
// narrows it to adjacent doubles. A fire exactly at A_c stays there; rate 0 is free growth.
// `certify` = false evaluates t at every step (the reference); true gives the same double with
// fewer logarithms, as quench_shape_inverse does: Newton's method finds the root, t is evaluated
// on each side of it, and a side whose value is off τ by more than t's rounding error (bounded
// below) is known without evaluating t. t̃'s error: the terms (2/c)(s − s0) and the coefficient
// take a few roundings each (relative 6.2u, u = 2^-53, of t), and the ratio's rounding
// ((c·s − φq) and c·s0 − φq lose u·c·s0/(c·s0 − φq) each, since c·s/(c·s − φq) falls as s grows)
// adds (2φq/c²)·(2u·c·s0/(c·s0 − φq) + 3u) to the logarithm's error at most; the bound takes 3
// times both.
inline double area_under_weak_spray(double initial_area, double quench_rate, double spread_rate,
                                    double elapsed, bool certify = true) {
  if (!(elapsed > 0)) return initial_area;
  const double c = kK * spread_rate;
  const double s0 = std::sqrt(initial_area);
  if (!(quench_rate > 0)) return area_at(initial_area, spread_rate, elapsed);
  const double margin0 = c * s0 - quench_rate;
  if (!(margin0 > 0)) return initial_area;  // at A_c the spray just holds the fire
  const auto time_to = [&](double s) {
    return 2.0 / c * (s - s0) +
           2.0 * quench_rate / (c * c) * std::log((c * s - quench_rate) / margin0);
  };
  const auto less = [&](double s) { return time_to(s) < elapsed; };
  const double hi = s0 + c * elapsed / 2;
  double below = -INFINITY, above = INFINITY;
  if (certify) {
    // Newton's method from s0 + τ·ds/dt(s0), left of the root (s(t) is convex: ds/dt grows with
    // s); t is concave (t'(s) = 2s/(c·s − φq) falls), so the steps stay left of the root.
    double s = std::min(s0 + elapsed * margin0 / (2.0 * s0), hi);
    for (int i = 0; i < 8; ++i) {
      const double f = time_to(s) - elapsed;
      const double next = s - f * (c * s - quench_rate) / (2.0 * s);
      if (!(next > s0 && next < hi)) break;
      const double step = next - s;
      s = next;
      if (std::abs(step) < 1e-9 * s) break;  // quadratic: the next error is far below a double
    }
    // t̃(x) is within ρ·t(x) + α of t(x) for every x in [s0, hi]: α the ratio's share, ρ = 3
    // times 6.2u. The window: 4 times that, converted to s by t'(s).
    constexpr double u = 0x1.0p-53, rho = 3 * 6.2 * u;
    const double alpha =
        3 * 2.0 * quench_rate / (c * c) * (2.0 * u * c * s0 / margin0 + 3.0 * u) * 1.01;
    const double width = 4 * (alpha + rho * elapsed) * (c * s - quench_rate) / (2.0 * s);
    const double a = s - width, b = s + width;
    if (a > s0 && (time_to(a) + alpha) * (1.0 + 3.0 * rho) + alpha < elapsed) below = a;
    if (b < hi && (time_to(b) - alpha) * (1.0 - 3.0 * rho) - alpha >= elapsed) above = b;
  }
  const double root = bisect(s0, hi, below, above, less);
  return root * root;
}

// The area τ seconds after a spray of total rate φq (one UAV's, or a crew's summed) began on a
// fire of area A0: under mitigation when the rate shrinks it, else under a weak spray.
inline double area_under_spray(double initial_area, double quench_rate, double spread_rate,
                               double elapsed) {
  if (initial_area < critical_area(quench_rate, spread_rate))
    return area_under_mitigation(initial_area, quench_rate, spread_rate, elapsed);
  return area_under_weak_spray(initial_area, quench_rate, spread_rate, elapsed);
}

}  // namespace garst::physics
