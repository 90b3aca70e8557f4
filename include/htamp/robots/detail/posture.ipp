#pragma once
// The definitions of robots/detail/posture.hpp's HTAMP_DECL functions (config.hpp: inline through
// the header, or compiled once by src/robots.cpp).
#include "htamp/robots/detail/posture.hpp"

namespace htamp::robots::detail {

HTAMP_DECL void stand_on_floor(const kin::Model& model, VectorX& q, std::string_view left_sole, std::string_view right_sole) {
  kin::Data data(model);
  kin::forward_kinematics(model, data, q);
  const double zl = kin::frame_placement(model, data, model.frame_id(left_sole)).translation().z();
  const double zr = kin::frame_placement(model, data, model.frame_id(right_sole)).translation().z();
  q[2] -= 0.5 * (zl + zr);
}

}  // namespace htamp::robots::detail
