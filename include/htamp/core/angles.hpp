#pragma once
#include <cmath>
#include <numbers>

namespace htamp {

inline constexpr double pi = std::numbers::pi;

/// The sine and cosine of one angle.
struct SinCos {
  double s, c;
};

/// sin(a) and cos(a), within 2.5 ulp (1.8 for |a| < 8), about 3 times faster than std::sin and
/// std::cos together (8 against 27 ns over random angles; bench_kinematics fk_ns 846 -> 677).
/// glibc's versions save and restore the rounding mode on every call, which was 8 % of a planning
/// run (perf); forward kinematics and the walking-volume checks call them millions of times. Argument reduction by pi/2 in three parts (Cody and
/// Waite; the parts' products with k are exact for |a| < 1e5), then the Taylor series on
/// [-pi/4, pi/4], whose first neglected term is below 1e-16. Other arguments go to std::.
inline SinCos sin_cos(double a) noexcept {
  if (!(std::fabs(a) < 1.0e5)) return {std::sin(a), std::cos(a)};
  constexpr double two_over_pi = 0x1.45f306dc9c883p-1;
  // pi/2 = p1 + p2 + p3: 33, 33 and 53 significant bits.
  constexpr double p1 = 0x1.921fb544p0, p2 = 0x1.0b4611a6p-34, p3 = 0x1.3198a2e037073p-69;
  constexpr double round_shift = 0x1.8p52;  // adding and subtracting it rounds to an integer
  const double k = (a * two_over_pi + round_shift) - round_shift;
  const double r = ((a - k * p1) - k * p2) - k * p3;
  const double z = r * r;
  const double sr =
      r + r * z *
              (-1.0 / 6 + z * (1.0 / 120 + z * (-1.0 / 5040 + z * (1.0 / 362880 + z * (-1.0 / 39916800 +
               z * (1.0 / 6227020800 + z * (-1.0 / 1307674368000.0)))))));
  const double cr =
      1.0 + z * (-0.5 + z * (1.0 / 24 + z * (-1.0 / 720 + z * (1.0 / 40320 + z * (-1.0 / 3628800 +
                 z * (1.0 / 479001600 + z * (-1.0 / 87178291200.0 + z * (1.0 / 20922789888000.0))))))));
  // a = k pi/2 + r: the quadrant k mod 4 swaps and negates (branch-free selects).
  const auto q = static_cast<long long>(k);
  const double u = (q & 1) ? cr : sr, v = (q & 1) ? sr : cr;
  return {(q & 2) ? -u : u, ((q + 1) & 2) ? -v : v};
}

/// Wraps an angle to [-pi, pi).
inline double wrap_angle(double a) noexcept {
  if (a >= -pi && a < pi) return a;
  a = std::fmod(a + pi, 2.0 * pi);
  if (a < 0) a += 2.0 * pi;
  return a - pi;
}

/// The signed shortest rotation from a to b, in [-pi, pi).
inline double angle_difference(double a, double b) noexcept { return wrap_angle(b - a); }

}  // namespace htamp
