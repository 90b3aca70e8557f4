#pragma once
// The definitions of ik/limb/chain_urdf.hpp's HTAMP_DECL functions (config.hpp: inline through the
// header, or compiled once by src/robots.cpp).
#include "htamp/ik/limb/chain_urdf.hpp"

namespace htamp::ik {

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

HTAMP_DECL LimbChain limb_chain_from_urdf(const urdf::ModelInterface& urdf, std::string_view base_link,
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

}  // namespace htamp::ik
