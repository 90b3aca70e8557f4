#pragma once
// A limb as a plain serial chain of revolute joints: the data the closed-form limb IK is derived
// from, read either straight from a URDF (urdfdom) or from a kinematic model.

#include <array>
#include <cmath>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <urdf_model/model.h>

#include "htamp/config.hpp"
#include "htamp/core/types.hpp"
#include "htamp/kinematics/model.hpp"
#include "htamp/robots/drchubo/model.hpp"

namespace htamp::drchubo {

/// One revolute joint of a limb.
struct LimbJoint {
  std::string name;
  /// Previous joint's frame (the limb base for the first joint) to this joint's frame at q = 0.
  Isometry3 parent_T_joint = Isometry3::Identity();
  Vector3 axis = Vector3::UnitZ();  ///< unit, in this joint's frame
  double lower = 0, upper = 0;      ///< joint limits [rad]
  Index q_index = -1;               ///< index in the full model's q; -1 when built from a URDF alone
};

/// The serial chain base -> joints -> tip. Value type: copy it freely.
struct LimbChain {
  std::string base_frame;
  std::string tip_frame;
  std::vector<LimbJoint> joints;
  Isometry3 last_T_tip = Isometry3::Identity();  ///< last joint's frame to the tip frame

  int size() const noexcept { return static_cast<int>(joints.size()); }
};

/// Rotation by `angle` about the unit `axis`.
inline Matrix3 axis_rotation(const Vector3& axis, double angle) noexcept {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

/// Forward kinematics of the chain: base_T_tip at joint values `q` (q.size() == chain.size()).
template <class Derived>
Isometry3 limb_forward(const LimbChain& chain, const Eigen::MatrixBase<Derived>& q) {
  HTAMP_CHECK(q.size() == chain.size(), "limb_forward: q has the wrong size");
  Isometry3 T = Isometry3::Identity();
  for (int i = 0; i < chain.size(); ++i) {
    const LimbJoint& j = chain.joints[static_cast<std::size_t>(i)];
    T = T * j.parent_T_joint;
    T.linear() = T.linear() * axis_rotation(j.axis, q[i]);
  }
  return T * chain.last_T_tip;
}

/// True when every q[i] lies inside its joint's limits (widened by `tolerance`).
template <class Derived>
bool within_limits(const LimbChain& chain, const Eigen::MatrixBase<Derived>& q,
                   double tolerance = 0.0) noexcept {
  for (int i = 0; i < chain.size(); ++i) {
    const LimbJoint& j = chain.joints[static_cast<std::size_t>(i)];
    if (!(q[i] >= j.lower - tolerance && q[i] <= j.upper + tolerance)) return false;
  }
  return true;
}

namespace detail {
inline Isometry3 isometry_of(const urdf::Pose& p) {
  Isometry3 T = Isometry3::Identity();
  T.linear() = Quaternion(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  T.translation() = Vector3(p.position.x, p.position.y, p.position.z);
  return T;
}
}  // namespace detail

/// Reads a limb from a parsed URDF: `joint_names` in order from `base_link`, each joint revolute
/// and the child of the previous one's child link; the tip frame is `last_T_tip` in the last
/// joint's child link. Throws htamp::Error naming the joint when the chain is not like that.
inline LimbChain limb_chain_from_urdf(const urdf::ModelInterface& urdf, std::string_view base_link,
                                      std::span<const std::string_view> joint_names,
                                      std::string_view tip_frame, const Isometry3& last_T_tip) {
  LimbChain chain;
  chain.base_frame = std::string(base_link);
  chain.tip_frame = std::string(tip_frame);
  chain.last_T_tip = last_T_tip;
  std::string parent(base_link);
  for (const std::string_view name : joint_names) {
    const auto j = urdf.getJoint(std::string(name));
    HTAMP_CHECK(j != nullptr, "limb_chain_from_urdf: no joint '" + std::string(name) + "'");
    HTAMP_CHECK(j->type == urdf::Joint::REVOLUTE,
                "limb_chain_from_urdf: joint '" + std::string(name) + "' is not revolute");
    HTAMP_CHECK(j->parent_link_name == parent, "limb_chain_from_urdf: joint '" + std::string(name) +
                                                   "' does not hang from link '" + parent + "'");
    HTAMP_CHECK(j->limits != nullptr,
                "limb_chain_from_urdf: joint '" + std::string(name) + "' has no limits");
    LimbJoint lj;
    lj.name = std::string(name);
    lj.parent_T_joint = detail::isometry_of(j->parent_to_joint_origin_transform);
    const Vector3 axis(j->axis.x, j->axis.y, j->axis.z);
    HTAMP_CHECK(axis.norm() > 0.5,
                "limb_chain_from_urdf: joint '" + std::string(name) + "' has a zero axis");
    lj.axis = axis.normalized();
    lj.lower = j->limits->lower;
    lj.upper = j->limits->upper;
    HTAMP_CHECK(lj.lower <= lj.upper,
                "limb_chain_from_urdf: joint '" + std::string(name) + "' has lower > upper");
    chain.joints.push_back(std::move(lj));
    parent = j->child_link_name;
  }
  return chain;
}

/// Reads a limb from a kinematic model: `joint_names` in order, the first a child of the joint
/// that carries `base_frame`, each next one a child of the previous; `tip_frame` on the last
/// joint's body. The joints' q indices are those of the model. Throws htamp::Error otherwise.
inline LimbChain limb_chain_from_model(const kin::Model& model, std::string_view base_frame,
                                       std::span<const std::string_view> joint_names,
                                       std::string_view tip_frame) {
  HTAMP_CHECK(!joint_names.empty(), "limb_chain_from_model: no joints");
  LimbChain chain;
  chain.base_frame = std::string(base_frame);
  chain.tip_frame = std::string(tip_frame);
  const kin::Frame& base = model.frame(model.frame_id(base_frame));
  kin::JointId parent = base.parent;
  Isometry3 parent_T = base.joint_T_frame.inverse();  // base frame -> its joint's frame
  for (const std::string_view name : joint_names) {
    const kin::JointId id = model.joint_id(name);
    const kin::Joint& j = model.joint(id);
    HTAMP_CHECK(j.type == kin::JointType::Revolute,
                "limb_chain_from_model: joint '" + std::string(name) + "' is not revolute");
    HTAMP_CHECK(j.parent == parent, "limb_chain_from_model: joint '" + std::string(name) +
                                        "' does not follow the previous joint (or the base frame)");
    LimbJoint lj;
    lj.name = std::string(name);
    lj.parent_T_joint = parent_T * j.parent_T_joint;
    lj.axis = j.axis;
    lj.lower = j.lower;
    lj.upper = j.upper;
    lj.q_index = j.idx_q;
    chain.joints.push_back(std::move(lj));
    parent = id;
    parent_T = Isometry3::Identity();
  }
  const kin::Frame& tip = model.frame(model.frame_id(tip_frame));
  HTAMP_CHECK(tip.parent == parent, "limb_chain_from_model: frame '" + std::string(tip_frame) +
                                        "' is not on the last joint's body");
  chain.last_T_tip = tip.joint_T_frame;
  return chain;
}

// --- DRC-HUBO limbs (joint names, frames and offsets from robots/drchubo/model.hpp) ---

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
  return limb_chain_from_urdf(urdf, pelvis_frame, leg_joint_names(s), sole_frame(s),
                              detail::below(sole_offset));
}
/// The leg Body_TSY -> sole of a DRC-HUBO kin::Model (drchubo::load_model()).
inline LimbChain leg_chain(const kin::Model& model, Side s) {
  return limb_chain_from_model(model, pelvis_frame, leg_joint_names(s), sole_frame(s));
}
/// The arm Body_Torso -> palm of a DRC-HUBO kin::Model (drchubo::load_model()).
inline LimbChain arm_chain(const kin::Model& model, Side s) {
  return limb_chain_from_model(model, torso_frame, arm_joint_names(s), palm_frame(s));
}
/// The arm Body_Torso -> palm of the reference URDF.
inline LimbChain arm_chain_from_urdf(const urdf::ModelInterface& urdf, Side s) {
  return limb_chain_from_urdf(urdf, torso_frame, arm_joint_names(s), palm_frame(s),
                              detail::below(palm_offset));
}

}  // namespace htamp::drchubo
