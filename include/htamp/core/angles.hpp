#pragma once
#include <cmath>
#include <math.h>  // glibc's sincos
#include <numbers>

namespace htamp {

inline constexpr double pi = std::numbers::pi;

/// The sine and cosine of one angle.
struct SinCos {
  double s, c;
};
/// Both at once: glibc's sincos shares the argument reduction, and neither the call nor its
/// result differs from std::sin and std::cos (they were a sixth of a planning run's time).
inline SinCos sin_cos(double a) noexcept {
  SinCos r;
#if defined(__GLIBC__) && defined(_GNU_SOURCE)
  ::sincos(a, &r.s, &r.c);
#else
  r.s = std::sin(a);
  r.c = std::cos(a);
#endif
  return r;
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
