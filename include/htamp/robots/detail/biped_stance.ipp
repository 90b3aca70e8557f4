#pragma once
// The definitions of robots/detail/biped_stance.hpp's HTAMP_DECL functions (config.hpp: inline
// through the header, or compiled once by src/robots.cpp).
#include "htamp/robots/detail/biped_stance.hpp"

namespace htamp::robots::detail {

HTAMP_DECL BipedStance BipedStance::from_posture(const kin::Model& m, const VectorX& posture, Index l_sole, Index r_sole,
                                                 std::array<constraints::SoleRectangle, 2> rects) {
  BipedStance b;
  b.l_sole = l_sole;
  b.r_sole = r_sole;
  b.sole_rect = rects;
  kin::Data d(m);
  kin::forward_kinematics(m, d, posture);
  const Isometry3 wl = kin::frame_placement(m, d, l_sole), wr = kin::frame_placement(m, d, r_sole);
  Isometry3 world_T_base = Isometry3::Identity();
  world_T_base.translation() = 0.5 * (wl.translation() + wr.translation());
  const Isometry3 base_T_world = world_T_base.inverse();
  b.base_T_root = base_T_world * kin::base_placement(posture);
  b.base_T_sole = {base_T_world * wl, base_T_world * wr};
  b.walk_ready_q = b.at_base(Pose2{}, posture);
  return b;
}

}  // namespace htamp::robots::detail
