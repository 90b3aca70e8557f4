#pragma once
// Planar poses (x, y, yaw) and spatial helpers: screw error between poses, yaw extraction.

#include <cmath>

#include "htamp/core/angles.hpp"
#include "htamp/core/types.hpp"

namespace htamp {

/// A planar pose on the floor: position (x, y) and heading yaw about +z.
struct Pose2 {
  double x = 0, y = 0, yaw = 0;

  friend bool operator==(const Pose2&, const Pose2&) = default;

  /// This pose as a 3-D transform at height z.
  Isometry3 to_isometry(double z = 0.0) const {
    Isometry3 T = Isometry3::Identity();
    T.linear() = Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix();
    T.translation() = Vector3(x, y, z);
    return T;
  }
  /// Composition this * other (other expressed in this pose's frame).
  Pose2 operator*(const Pose2& o) const {
    const auto [s, c] = sin_cos(yaw);
    return {x + c * o.x - s * o.y, y + s * o.x + c * o.y, wrap_angle(yaw + o.yaw)};
  }
  Pose2 inverse() const {
    const auto [s, c] = sin_cos(yaw);
    return {-c * x - s * y, s * x - c * y, wrap_angle(-yaw)};
  }
};

/// Yaw of a rotation about world +z (ZYX convention).
inline double yaw_of(const Matrix3& R) noexcept { return std::atan2(R(1, 0), R(0, 0)); }

/// The planar projection of a spatial pose: (x, y, yaw).
inline Pose2 planar_of(const Isometry3& T) noexcept {
  return {T.translation().x(), T.translation().y(), yaw_of(T.linear())};
}

/// log of a rotation matrix as a rotation vector (axis * angle), robust near 0 and pi.
inline Vector3 log_so3(const Matrix3& R) noexcept {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

/// The 6-D error that moves `current` toward `goal`, in world coordinates:
/// [linear (goal.p - current.p); angular log(goal.R * current.R^T)].
/// This is the "ComputeScrew" of the paper's Algorithm 1 for a geometric (world-aligned) Jacobian.
inline Vector6 pose_error(const Isometry3& goal, const Isometry3& current) noexcept {
  Vector6 e;
  e.head<3>() = goal.translation() - current.translation();
  e.tail<3>() = log_so3(goal.linear() * current.linear().transpose());
  return e;
}

/// Position and angular distance between two poses.
struct PoseDistance {
  double position = 0, angle = 0;
};
inline PoseDistance pose_distance(const Isometry3& a, const Isometry3& b) noexcept {
  const Eigen::AngleAxisd aa(a.linear().transpose() * b.linear());
  return {(a.translation() - b.translation()).norm(), std::abs(aa.angle())};
}

/// Builds a transform from [x, y, z, qw, qx, qy, qz] (the plan and benchmark file order).
inline Isometry3 isometry_from_xyz_wxyz(double x, double y, double z, double qw, double qx,
                                        double qy, double qz) {
  Isometry3 T = Isometry3::Identity();
  T.linear() = Quaternion(qw, qx, qy, qz).normalized().toRotationMatrix();
  T.translation() = Vector3(x, y, z);
  return T;
}

}  // namespace htamp
