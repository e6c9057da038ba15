// Fire physics of docs/model.md: circular fire growth, critical area, deadline, quench time.
//
// Notation: A area (m²), φs spread rate (m/s), φq quench rate (m²/s), K = 2·sqrt(pi).
// Everything is expressed through the dimensionless "load" x = K·φs·sqrt(A)/φq = sqrt(A/A_c):
// a UAV can shrink the fire iff x < 1, and x grows linearly in time while the fire is free.
#pragma once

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

// The load x whose quench_shape is `shape` (≥ 0): the inverse of F on [0, 1), by bisection.
// F is increasing (F'(x) = x/(1 − x) > 0), and F(x) ≥ x²/2, so the root lies in
// [0, min(1, sqrt(2·shape))]: an interval of the root's own size, which the halvings narrow to
// adjacent doubles (about 55 of them) for tiny and large loads alike.
inline double quench_shape_inverse(double shape) {
  if (!(shape > 0)) return 0.0;
  double lo = 0.0, hi = 1.0;
  const double guess = std::sqrt(2.0 * shape);  // F(x) ≥ x²/2, so the root is at most this
  if (guess < 1.0) hi = guess;
  for (int i = 0; i < 200 && lo < hi; ++i) {
    const double mid = lo + (hi - lo) / 2;
    if (mid <= lo || mid >= hi) break;  // no double strictly between: converged
    (quench_shape(mid) < shape ? lo : hi) = mid;
  }
  return hi;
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
inline double area_under_weak_spray(double initial_area, double quench_rate, double spread_rate,
                                    double elapsed) {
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
  double lo = s0, hi = s0 + c * elapsed / 2;
  for (int i = 0; i < 200 && lo < hi; ++i) {
    const double mid = lo + (hi - lo) / 2;
    if (mid <= lo || mid >= hi) break;
    (time_to(mid) < elapsed ? lo : hi) = mid;
  }
  return hi * hi;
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
