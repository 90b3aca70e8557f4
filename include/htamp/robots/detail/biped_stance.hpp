#pragma once
// What every bundled biped derives the same way from its walk-ready posture: the walking base
// (the soles' midpoint) and the root and soles relative to it, the stance constraints of the
// whole-body IK, and the stance of a configuration. Shared by robots/<name>/robot.hpp.

#include <array>

#include "htamp/config.hpp"
#include "htamp/constraints/support_polygon.hpp"
#include "htamp/constraints/tsr.hpp"
#include "htamp/core/angles.hpp"
#include "htamp/core/pose.hpp"
#include "htamp/core/types.hpp"
#include "htamp/ik/stance_check.hpp"
#include "htamp/kinematics/algorithms.hpp"
#include "htamp/kinematics/floating_base.hpp"
#include "htamp/kinematics/model.hpp"

namespace htamp::robots::detail {

struct BipedStance {
  Index l_sole = 0, r_sole = 0;
  std::array<constraints::SoleRectangle, 2> sole_rect{};  ///< left, right, in their sole frames
  Isometry3 base_T_root = Isometry3::Identity();          ///< the root link relative to the walking base
  std::array<Isometry3, 2> base_T_sole{Isometry3::Identity(), Isometry3::Identity()};
  VectorX walk_ready_q;  ///< the posture with the walking base at the origin

  /// From a posture with both soles flat on the floor: the walking base is their midpoint, at
  /// their height, heading along the right sole's x axis.
  static BipedStance from_posture(const kin::Model& m, const VectorX& posture, Index l_sole, Index r_sole,
                                  std::array<constraints::SoleRectangle, 2> rects);

  /// `q`'s joints with its root placed so that the walking base is at `base`.
  VectorX at_base(const Pose2& base, const VectorX& q) const {
    VectorX out = q;
    kin::set_base_placement(out, base.to_isometry() * base_T_root);
    return out;
  }

  /// Both feet fixed at the soles of a stance at `base`.
  ik::StanceConstraints fixed_feet(const Pose2& base) const {
    const Isometry3 B = base.to_isometry();
    ik::StanceConstraints c;
    c.feet.push_back({l_sole, constraints::make_tsr(B * base_T_sole[0], Isometry3::Identity(), constraints::Bounds::Zero()), sole_rect[0]});
    c.feet.push_back({r_sole, constraints::make_tsr(B * base_T_sole[1], Isometry3::Identity(), constraints::Bounds::Zero()), sole_rect[1]});
    return c;
  }
  /// Both feet anywhere flat on z = 0 (x, y and yaw free): the paper's grasping configurations.
  ik::StanceConstraints free_feet() const {
    constraints::Bounds b = constraints::Bounds::Zero();
    for (int i : {0, 1, 5}) {
      b(i, 0) = -kin::infinity;
      b(i, 1) = kin::infinity;
    }
    ik::StanceConstraints c;
    c.feet.push_back({l_sole, constraints::make_tsr(Isometry3::Identity(), Isometry3::Identity(), b), sole_rect[0]});
    c.feet.push_back({r_sole, constraints::make_tsr(Isometry3::Identity(), Isometry3::Identity(), b), sole_rect[1]});
    return c;
  }

  /// The walking base of a configuration: the midpoint of its soles, heading along them.
  Pose2 stance_of(const kin::Model& m, kin::Data& d, const VectorX& q) const {
    kin::forward_kinematics(m, d, q);
    const Pose2 l = planar_of(kin::frame_placement(m, d, l_sole));
    const Pose2 r = planar_of(kin::frame_placement(m, d, r_sole));
    return {0.5 * (l.x + r.x), 0.5 * (l.y + r.y), wrap_angle(r.yaw + 0.5 * angle_difference(r.yaw, l.yaw))};
  }
};

}  // namespace htamp::robots::detail

#if HTAMP_HEADER_ONLY
#include "htamp/robots/detail/biped_stance.ipp"
#endif
