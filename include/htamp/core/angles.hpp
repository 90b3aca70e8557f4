#pragma once
#include <cmath>
#include <numbers>

namespace htamp {

inline constexpr double pi = std::numbers::pi;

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
