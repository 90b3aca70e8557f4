#pragma once
// The limb in product-of-exponentials form and the Paden-Kahan subproblems the closed-form leg and
// arm solvers (spherical_leg.hpp, spherical_arm.hpp) are built from.
//
// Product of exponentials: base_T_tip(q) = E_0(q_0) ... E_{n-1}(q_{n-1}) * base_T_tip(0), where
// E_i is the rotation by q_i about joint i's axis line as it lies at q = 0, in base coordinates.
// Every fixed offset and rotation of the URDF lives in those axis lines and in base_T_tip(0), so
// the solvers handle them exactly instead of assuming a textbook geometry.

#include <algorithm>
#include <array>
#include <cmath>
#include <span>

#include "htamp/config.hpp"
#include "htamp/core/angles.hpp"
#include "htamp/core/types.hpp"
#include "htamp/ik/limb/chain.hpp"

namespace htamp::ik::poe {

/// A rigid motion x -> R x + t (cheaper to compose than a 4x4 Isometry3).
struct Rigid {
  Matrix3 R = Matrix3::Identity();
  Vector3 t = Vector3::Zero();

  Vector3 operator*(const Vector3& x) const noexcept { return R * x + t; }
  Rigid operator*(const Rigid& o) const noexcept { return {R * o.R, R * o.t + t}; }
  Rigid inverse() const noexcept {
    const Matrix3 Rt = R.transpose();
    return {Rt, -(Rt * t)};
  }
  static Rigid of(const Isometry3& T) noexcept { return {T.linear(), T.translation()}; }
  Isometry3 isometry() const noexcept {
    Isometry3 T = Isometry3::Identity();
    T.linear() = R;
    T.translation() = t;
    return T;
  }
};

/// A joint axis line at q = 0, in base coordinates, with its Rodrigues matrices.
struct AxisLine {
  Vector3 w = Vector3::UnitZ();  ///< unit direction
  Vector3 p = Vector3::Zero();   ///< a point on the line
  Matrix3 K = Matrix3::Zero();   ///< [w]x
  Matrix3 K2 = Matrix3::Zero();  ///< [w]x^2
  Vector3 n = Vector3::UnitX();  ///< a unit vector perpendicular to w

  AxisLine() = default;
  AxisLine(const Vector3& w_, const Vector3& p_) : w(w_.normalized()), p(p_) {
    K << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
    K2 = K * K;
    const Vector3 a = std::abs(w.x()) < 0.9 ? Vector3::UnitX() : Vector3::UnitY();
    n = w.cross(a).normalized();
  }

  Matrix3 rotation(double theta) const noexcept {
    return Matrix3::Identity() + std::sin(theta) * K + (1.0 - std::cos(theta)) * K2;
  }
  /// The rigid motion "rotate by theta about this line".
  Rigid motion(double theta) const noexcept {
    Rigid m;
    m.R = rotation(theta);
    m.t = p - m.R * p;
    return m;
  }
};

/// Subproblem 1: the angle about unit `w` that turns `u` onto `v` (both relative to a point on
/// the axis; only their parts perpendicular to `w` matter). 0 when either part vanishes.
inline double rotation_angle(const Vector3& w, const Vector3& u, const Vector3& v) noexcept {
  const Vector3 up = u - w * w.dot(u);
  const Vector3 vp = v - w * w.dot(v);
  return std::atan2(w.dot(up.cross(vp)), up.dot(vp));
}

/// Subproblem 2: angles (a1, a2) with Rot(w1, a1) Rot(w2, a2) u = v, for axes through one point
/// (u, v relative to it; w1, w2 not parallel). Writes up to 2 pairs; returns their count.
/// A small negative discriminant (round-off) is taken as 0; a clearly negative one gives 0 pairs.
inline int two_axis_rotation(const Vector3& w1, const Vector3& w2, const Vector3& u,
                             const Vector3& v, std::array<std::array<double, 2>, 2>& out) noexcept {
  const double c = w1.dot(w2);
  const double s2 = 1.0 - c * c;  // |w1 x w2|^2 > 0
  const double a = (w1.dot(v) - c * w2.dot(u)) / s2;
  const double b = (w2.dot(u) - c * w1.dot(v)) / s2;
  const double uu = u.squaredNorm();
  const double g2 = (uu - a * a - b * b - 2.0 * a * b * c) / s2;
  const double scale = std::max(uu, v.squaredNorm()) / s2;
  if (!(g2 >= -1e-10 * scale - 1e-300)) return 0;
  const double g = std::sqrt(std::max(g2, 0.0));
  const Vector3 n = w1.cross(w2);
  int count = 0;
  for (const double sign : {1.0, -1.0}) {
    const Vector3 z = a * w1 + b * w2 + (sign * g) * n;
    out[static_cast<std::size_t>(count)] = {rotation_angle(w1, z, v), rotation_angle(w2, u, z)};
    ++count;
    if (g == 0.0) break;  // one double root
  }
  return count;
}

/// Subproblem 3: angles a with |Rot(axis, a) p - q| = delta (p, q absolute points).
/// Writes up to 2 angles; returns their count (0 when no angle reaches that distance).
inline int rotation_to_distance(const AxisLine& axis, const Vector3& p, const Vector3& q,
                                double delta, std::array<double, 2>& out) noexcept {
  const Vector3 u = p - axis.p, v = q - axis.p;
  const Vector3 up = u - axis.w * axis.w.dot(u);
  const Vector3 vp = v - axis.w * axis.w.dot(v);
  const double along = axis.w.dot(u - v);
  const double dp2 = delta * delta - along * along;
  const double nu = up.norm(), nv = vp.norm();
  const double theta0 = std::atan2(axis.w.dot(up.cross(vp)), up.dot(vp));
  const double den = 2.0 * nu * nv;
  const double scale = nu * nu + nv * nv + delta * delta;
  if (den <= 1e-12 * scale) {
    // The distance does not depend on the angle: any angle works or none does.
    if (std::abs(nu * nu + nv * nv - dp2) <= 1e-10 * scale) {
      out[0] = 0.0;
      return 1;
    }
    return 0;
  }
  const double cos_arg = (nu * nu + nv * nv - dp2) / den;
  if (!(std::abs(cos_arg) <= 1.0 + 1e-10)) return 0;
  const double phi = std::acos(std::clamp(cos_arg, -1.0, 1.0));
  out[0] = wrap_angle(theta0 - phi);
  if (phi == 0.0 || phi == pi) return 1;
  out[1] = wrap_angle(theta0 + phi);
  return 2;
}

/// Maps `angle` to the representative (angle + 2 pi k) inside [lower, upper] (widened by a
/// round-off tolerance, then clamped); false when there is none.
inline bool fit_to_limits(double& angle, double lower, double upper) noexcept {
  constexpr double tol = 1e-10;
  const double lo = lower - tol;
  double d = std::fmod(angle - lo, 2.0 * pi);
  if (d < 0) d += 2.0 * pi;
  const double a = lo + d;
  if (!(a <= upper + tol)) return false;
  angle = std::clamp(a, lower, upper);
  return true;
}

/// The point nearest (least squares) to all the given axis lines, and the largest distance from
/// it to any of them.
inline Vector3 common_point(std::span<const AxisLine> lines, double& max_distance) {
  Matrix3 A = Matrix3::Zero();
  Vector3 b = Vector3::Zero();
  for (const AxisLine& l : lines) {
    const Matrix3 P = Matrix3::Identity() - l.w * l.w.transpose();
    A += P;
    b += P * l.p;
  }
  const Vector3 x = A.ldlt().solve(b);
  max_distance = 0;
  for (const AxisLine& l : lines) {
    const Vector3 d = x - l.p;
    max_distance = std::max(max_distance, (d - l.w * l.w.dot(d)).norm());
  }
  return x;
}

/// An N-joint limb in product-of-exponentials form, with its limits and model indices.
template <int N>
struct PoeLimb {
  using Configuration = Eigen::Matrix<double, N, 1>;

  std::array<AxisLine, N> axes{};
  Rigid zero_T_tip;  ///< base_T_tip(0)
  Rigid zero_T_tip_inverse;
  std::array<double, N> lower{}, upper{};
  std::array<Index, N> q_indices{};
  /// Largest position and rotation error a returned solution may have.
  double exact_tolerance = 1e-9;

  PoeLimb() = default;
  explicit PoeLimb(const LimbChain& chain) {
    HTAMP_CHECK(chain.size() == N, "limb IK: the chain '" + chain.base_frame + "' -> '" +
                                       chain.tip_frame + "' has " + std::to_string(chain.size()) +
                                       " joints, expected " + std::to_string(N));
    Isometry3 T = Isometry3::Identity();
    for (int i = 0; i < N; ++i) {
      const LimbJoint& j = chain.joints[static_cast<std::size_t>(i)];
      T = T * j.parent_T_joint;
      axes[static_cast<std::size_t>(i)] = AxisLine(T.linear() * j.axis, T.translation());
      lower[static_cast<std::size_t>(i)] = j.lower;
      upper[static_cast<std::size_t>(i)] = j.upper;
      q_indices[static_cast<std::size_t>(i)] = j.q_index;
    }
    zero_T_tip = Rigid::of(T * chain.last_T_tip);
    zero_T_tip_inverse = zero_T_tip.inverse();
  }

  const AxisLine& axis(int i) const noexcept { return axes[static_cast<std::size_t>(i)]; }
  bool fit(int i, double& angle) const noexcept {
    return fit_to_limits(angle, lower[static_cast<std::size_t>(i)],
                         upper[static_cast<std::size_t>(i)]);
  }

  Rigid forward_rigid(const Configuration& q) const noexcept {
    Rigid g;
    for (int i = 0; i < N; ++i) g = g * axis(i).motion(q[i]);
    return g * zero_T_tip;
  }

  /// True when q reproduces `target` to exact_tolerance.
  bool reproduces(const Configuration& q, const Rigid& target) const noexcept {
    return matches(forward_rigid(q), target);
  }
  /// True when the product of the joint motions E_0 ... E_{n-1} (the solver's own, reused to save
  /// the sines and cosines) reproduces `target` to exact_tolerance.
  bool motions_reproduce(const Rigid& motions, const Rigid& target) const noexcept {
    return matches(motions * zero_T_tip, target);
  }
  bool matches(const Rigid& T, const Rigid& target) const noexcept {
    const double tol2 = exact_tolerance * exact_tolerance;
    return (T.t - target.t).squaredNorm() <= tol2 && (T.R - target.R).squaredNorm() <= 2.0 * tol2;
  }

  /// Appends q unless an equal solution (to round-off) is already there.
  template <class Solutions>
  static void push_unique(Solutions& out, const Configuration& q) noexcept {
    for (int i = 0; i < out.count; ++i)
      if ((out[i] - q).cwiseAbs().maxCoeff() <= 1e-10) return;
    out.push(q);
  }
};

}  // namespace htamp::ik::poe
