#pragma once
// The DRC-HUBO's limbs as serial chains (ik/limb/chain.hpp): from its kinematic model or straight
// from its URDF, with the joint names, frames and offsets of robots/drchubo/model.hpp.

#include <span>
#include <string_view>

#include <urdf_model/model.h>

#include "htamp/core/types.hpp"
#include "htamp/ik/limb/chain.hpp"
#include "htamp/ik/limb/chain_urdf.hpp"
#include "htamp/kinematics/model.hpp"
#include "htamp/robots/drchubo/model.hpp"

namespace htamp::drchubo {

using ik::LimbChain;
using ik::LimbJoint;

using Side = htamp::Side;

inline std::span<const std::string_view, 6> leg_joint_names(Side s) noexcept {
  return s == Side::left ? std::span<const std::string_view, 6>(left_leg_joints)
                         : std::span<const std::string_view, 6>(right_leg_joints);
}
inline std::span<const std::string_view, 7> arm_joint_names(Side s) noexcept {
  return s == Side::left ? std::span<const std::string_view, 7>(left_arm_joints)
                         : std::span<const std::string_view, 7>(right_arm_joints);
}
inline std::string_view sole_frame(Side s) noexcept {
  return s == Side::left ? left_sole_frame : right_sole_frame;
}
inline std::string_view palm_frame(Side s) noexcept {
  return s == Side::left ? left_palm_frame : right_palm_frame;
}

namespace detail {
/// A translation of `d` along -z: the sole and palm frames relative to their links.
inline Isometry3 below(double d) noexcept {
  Isometry3 T = Isometry3::Identity();
  T.translation() = Vector3(0, 0, -d);
  return T;
}
}  // namespace detail

/// The leg Body_TSY -> sole of the reference URDF.
inline LimbChain leg_chain_from_urdf(const urdf::ModelInterface& urdf, Side s) {
  return ik::limb_chain_from_urdf(urdf, pelvis_frame, leg_joint_names(s), sole_frame(s),
                              detail::below(sole_offset));
}
/// The leg Body_TSY -> sole of a DRC-HUBO kin::Model (drchubo::load_model()).
inline LimbChain leg_chain(const kin::Model& model, Side s) {
  return ik::limb_chain_from_model(model, pelvis_frame, leg_joint_names(s), sole_frame(s));
}
/// The arm Body_Torso -> palm of a DRC-HUBO kin::Model (drchubo::load_model()).
inline LimbChain arm_chain(const kin::Model& model, Side s) {
  return ik::limb_chain_from_model(model, torso_frame, arm_joint_names(s), palm_frame(s));
}
/// The arm Body_Torso -> palm of the reference URDF.
inline LimbChain arm_chain_from_urdf(const urdf::ModelInterface& urdf, Side s) {
  return ik::limb_chain_from_urdf(urdf, torso_frame, arm_joint_names(s), palm_frame(s),
                              detail::below(palm_offset));
}

}  // namespace htamp::drchubo
