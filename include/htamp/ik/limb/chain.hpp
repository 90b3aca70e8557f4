#pragma once
// A limb as a plain serial chain of revolute joints: the data the closed-form limb solvers
// (ik/limb/spherical_leg.hpp, ik/limb/spherical_arm.hpp) are derived from, read from a kinematic
// model (here) or straight from a URDF (ik/limb/chain_urdf.hpp).

#include <array>
#include <cmath>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "htamp/config.hpp"
#include "htamp/core/types.hpp"
#include "htamp/kinematics/model.hpp"

namespace htamp::ik {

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

}  // namespace htamp::ik
