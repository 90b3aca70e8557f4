#pragma once
// The floating base's layout in a configuration vector, in one place: q = [p (3), quaternion x y z w
// (4), joints...] (docs/kinematics.md). Everything that reads or writes a root pose in a q (the
// standing projection, the validator, the robots, the plan export, the viewer) goes through these.

#include <array>

#include "htamp/core/types.hpp"

namespace htamp::kin {

/// Entries of q taken by a floating base: position 3, quaternion 4.
inline constexpr Index floating_base_nq = 7;

/// The base orientation as stored in q (not normalised).
inline Quaternion base_quaternion(const Eigen::Ref<const VectorX>& q) {
  return Quaternion(q[6], q[3], q[4], q[5]);  // Eigen's constructor order is (w, x, y, z)
}

/// The world placement of the floating base at q (its quaternion normalised).
inline Isometry3 base_placement(const Eigen::Ref<const VectorX>& q) {
  Isometry3 T = Isometry3::Identity();
  T.linear() = base_quaternion(q).normalized().toRotationMatrix();
  T.translation() = q.head<3>();
  return T;
}

/// Writes the floating base's placement T into q (a unit quaternion; the joints untouched).
inline void set_base_placement(Eigen::Ref<VectorX> q, const Isometry3& T) {
  const Quaternion r(T.linear());
  q.head<3>() = T.translation();
  q[3] = r.x();
  q[4] = r.y();
  q[5] = r.z();
  q[6] = r.w();
}

/// The base as [x, y, z, qw, qx, qy, qz] (the order of the plan file's `base`).
inline std::array<double, 7> base_xyz_wxyz(const Eigen::Ref<const VectorX>& q) {
  return {q[0], q[1], q[2], q[6], q[3], q[4], q[5]};
}

}  // namespace htamp::kin
