#pragma once
// Pose <-> [x, y, z, roll, pitch, yaw]: the coordinates in which a Task Space Region's bounds Bw are
// written (Berenson, Srinivasa, Kuffner, IJRR 2011). Rotation convention, as in Berenson's code:
//   R = Rz(yaw) * Ry(pitch) * Rx(roll)   (roll about x, then pitch about the fixed y, then yaw about
//   the fixed z), so a change of yaw always rotates about the parent frame's +z.
// Also the interval arithmetic on those coordinates, angles with wrap-around.

#include <cmath>
#include <limits>

#include "htamp/core/angles.hpp"
#include "htamp/core/types.hpp"

namespace htamp::constraints {

inline constexpr double two_pi = 2.0 * pi;
inline constexpr double infinity = std::numeric_limits<double>::infinity();

/// Coordinate indices of a 6-vector of TSR coordinates (the rows of Bw).
namespace axis {
inline constexpr int x = 0, y = 1, z = 2, roll = 3, pitch = 4, yaw = 5;
}

/// Rz(yaw) * Ry(pitch) * Rx(roll), written out (the IK calls it in its inner loop).
inline Matrix3 rotation_from_rpy(double roll, double pitch, double yaw) noexcept {
  const auto [sr, cr] = sin_cos(roll);
  const auto [sp, cp] = sin_cos(pitch);
  const auto [sy, cy] = sin_cos(yaw);
  Matrix3 R;
  R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return R;
}

/// The transform of coordinates c = [x, y, z, roll, pitch, yaw].
inline Isometry3 isometry_from_xyzrpy(const Vector6& c) {
  Isometry3 T = Isometry3::Identity();
  T.linear() = rotation_from_rpy(c[axis::roll], c[axis::pitch], c[axis::yaw]);
  T.translation() = c.head<3>();
  return T;
}

/// [roll, pitch, yaw] of R with pitch in [-pi/2, pi/2]. At the gimbal lock (cos pitch ~ 0) only
/// yaw -/+ roll is defined; yaw is then set to 0.
inline Vector3 rpy_from_rotation(const Matrix3& R) noexcept {
  const double cp = std::hypot(R(0, 0), R(1, 0));
  if (cp > 1e-10) {
    return {std::atan2(R(2, 1), R(2, 2)), std::atan2(-R(2, 0), cp), std::atan2(R(1, 0), R(0, 0))};
  }
  // R = Ry(+-pi/2) Rx(roll): R(0,1) = +-sin(roll), R(1,1) = cos(roll).
  if (R(2, 0) < 0) return {std::atan2(R(0, 1), R(1, 1)), pi / 2, 0.0};
  return {std::atan2(-R(0, 1), R(1, 1)), -pi / 2, 0.0};
}

/// The other rpy triple of the same rotation: (roll + pi, pi - pitch, yaw + pi), wrapped to [-pi, pi).
/// TSR bounds are intervals on one triple; checking both makes e.g. roll in [pi - a, pi + a] work.
inline Vector3 alternate_rpy(const Vector3& rpy) noexcept {
  return {wrap_angle(rpy[0] + pi), wrap_angle(pi - rpy[1]), wrap_angle(rpy[2] + pi)};
}

/// [x, y, z, roll, pitch, yaw] of T (rpy from rpy_from_rotation).
inline Vector6 xyzrpy_from_isometry(const Isometry3& T) noexcept {
  Vector6 c;
  c.head<3>() = T.translation();
  c.tail<3>() = rpy_from_rotation(T.linear());
  return c;
}

/// True when the angular interval [lo, hi] covers the whole circle (width >= 2 pi, or infinite).
inline bool is_full_circle(double lo, double hi) noexcept { return !(hi - lo < two_pi); }

/// Signed amount by which c lies outside [lo, hi]: c - hi above it, c - lo below it, 0 inside.
/// Infinite bounds work (nothing lies beyond them).
inline double interval_displacement(double c, double lo, double hi) noexcept {
  if (c > hi) return c - hi;
  if (c < lo) return c - lo;
  return 0.0;
}

/// The same for an angle a and an arc [lo, hi] (lo <= hi, either may lie outside [-pi, pi]: [3.0, 3.3]
/// is the arc across pi). Goes the shorter way round: positive past hi, negative short of lo.
inline double angle_interval_displacement(double a, double lo, double hi) noexcept {
  if (is_full_circle(lo, hi)) return 0.0;
  double t = std::fmod(a - lo, two_pi);  // a's offset from lo, in [0, 2 pi)
  if (t < 0) t += two_pi;
  const double width = hi - lo;
  if (t <= width) return 0.0;
  const double above = t - width;  // past hi, counter-clockwise
  const double below = two_pi - t; // short of lo, clockwise
  return above <= below ? above : -below;
}

/// The representative of angle a in the arc [lo, hi] nearest to a (a itself for a full circle):
/// a value inside [lo, hi], so clamped coordinates stay inside the bounds numerically too.
inline double angle_interval_clamp(double a, double lo, double hi) noexcept {
  if (is_full_circle(lo, hi)) return a;
  double t = std::fmod(a - lo, two_pi);
  if (t < 0) t += two_pi;
  const double width = hi - lo;
  if (t <= width) return lo + t;
  return (t - width <= two_pi - t) ? hi : lo;
}

}  // namespace htamp::constraints
