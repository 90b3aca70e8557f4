#pragma once
// The definitions of kinematics/model.hpp's HTAMP_DECL functions (config.hpp: inline through the
// header, or compiled once by src/robots.cpp).
#include "htamp/kinematics/model.hpp"

namespace htamp::kin {

HTAMP_DECL ModelBuilder::ModelBuilder(RootJoint root, std::string model_name, std::string root_joint_name) {
  m_.name_ = std::move(model_name);
  Joint j;
  j.name = std::move(root_joint_name);
  j.type = root == RootJoint::Floating ? JointType::Floating : JointType::Fixed;
  j.parent = -1;
  j.nq = root == RootJoint::Floating ? 7 : 0;
  j.nv = root == RootJoint::Floating ? 6 : 0;
  push_joint(std::move(j));
}

HTAMP_DECL JointId ModelBuilder::add_joint(std::string name, JointType type, JointId parent,
                                           const Isometry3& parent_T_joint, const Vector3& axis, double lower,
                                           double upper, double velocity) {
  HTAMP_CHECK(type == JointType::Revolute || type == JointType::Prismatic,
              "ModelBuilder: joint '" + name + "' must be revolute or prismatic");
  HTAMP_CHECK(parent >= 0 && parent < m_.njoints(), "ModelBuilder: joint '" + name + "' has an invalid parent");
  HTAMP_CHECK(!m_.has_joint(name), "ModelBuilder: duplicate joint name '" + name + "'");
  const double n = axis.norm();
  HTAMP_CHECK(std::isfinite(n) && n > 1e-12, "ModelBuilder: joint '" + name + "' has a zero axis");
  HTAMP_CHECK(!(lower > upper), "ModelBuilder: joint '" + name + "' has lower limit > upper limit");
  Joint j;
  j.name = std::move(name);
  j.type = type;
  j.parent = parent;
  j.parent_T_joint = parent_T_joint;
  j.axis = axis / n;
  j.nq = 1;
  j.nv = 1;
  j.lower = lower;
  j.upper = upper;
  j.velocity = velocity;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(std::abs(j.axis[k]) - 1.0) < 1e-15) {
      j.axis_index = k;
      j.axis_sign = j.axis[k] > 0 ? 1.0 : -1.0;
      j.axis = Vector3::Unit(k) * j.axis_sign;
    }
  }
  return push_joint(std::move(j));
}

HTAMP_DECL void ModelBuilder::add_inertia(JointId joint, const Inertia& body_in_joint_frame) {
  HTAMP_CHECK(joint >= 0 && joint < m_.njoints(), "ModelBuilder: add_inertia to an invalid joint");
  HTAMP_CHECK(body_in_joint_frame.mass >= 0.0, "ModelBuilder: negative mass");
  Inertia& b = m_.joints_[static_cast<std::size_t>(joint)].body;
  b = b + body_in_joint_frame;
}

HTAMP_DECL FrameId ModelBuilder::add_frame(std::string name, JointId joint, const Isometry3& joint_T_frame) {
  HTAMP_CHECK(joint >= 0 && joint < m_.njoints(), "ModelBuilder: frame '" + name + "' on an invalid joint");
  HTAMP_CHECK(!m_.has_frame(name), "ModelBuilder: duplicate frame name '" + name + "'");
  Frame f;
  f.name = std::move(name);
  f.parent = joint;
  f.joint_T_frame = joint_T_frame;
  f.identity = joint_T_frame.matrix() == Eigen::Matrix4d::Identity();
  const FrameId id = m_.nframes();
  m_.frame_ids_.emplace(f.name, id);
  m_.frames_.push_back(std::move(f));
  return id;
}

HTAMP_DECL FrameId ModelBuilder::add_frame_relative(std::string name, FrameId base, const Isometry3& base_T_frame) {
  HTAMP_CHECK(base >= 0 && base < m_.nframes(), "ModelBuilder: frame '" + name + "' on an invalid frame");
  const Frame& b = m_.frame(base);
  return add_frame(std::move(name), b.parent, b.joint_T_frame * base_T_frame);
}

HTAMP_DECL Model ModelBuilder::build() const {
  Model m = m_;
  const auto nq = static_cast<Index>(m.nq_), nv = static_cast<Index>(m.nv_);
  m.lower_ = VectorX::Constant(nq, -infinity);
  m.upper_ = VectorX::Constant(nq, infinity);
  m.velocity_ = VectorX::Constant(nv, infinity);
  m.subtree_mass_.assign(m.joints_.size(), 0.0);
  for (const Joint& j : m.joints_) {
    if (j.nq == 1) {
      m.lower_[j.idx_q] = j.lower;
      m.upper_[j.idx_q] = j.upper;
      m.velocity_[j.idx_v] = j.velocity;
    }
  }
  for (auto j = static_cast<std::size_t>(m.njoints()); j-- > 0;) {
    m.subtree_mass_[j] += m.joints_[j].body.mass;
    if (m.joints_[j].parent >= 0) m.subtree_mass_[static_cast<std::size_t>(m.joints_[j].parent)] += m.subtree_mass_[j];
  }
  m.total_mass_ = m.subtree_mass_[0];
  m.fk_.resize(m.joints_.size());
  for (std::size_t i = 0; i < m.joints_.size(); ++i) {
    const Joint& j = m.joints_[i];
    detail::FkJoint& f = m.fk_[i];
    const Matrix3 R = j.parent_T_joint.linear();
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) f.R[3 * c + r] = R(r, c);
    for (int k = 0; k < 3; ++k) {
      f.t[k] = j.parent_T_joint.translation()[k];
      f.axis[k] = j.axis[k];
    }
    f.axis_sign = j.axis_sign;
    f.parent = static_cast<std::int32_t>(j.parent);
    f.idx_q = static_cast<std::int32_t>(j.idx_q);
    f.type = static_cast<std::int8_t>(j.type);
    f.axis_index = static_cast<std::int8_t>(j.axis_index);
    f.rotation_identity = R == Matrix3::Identity();
  }
  return m;
}

HTAMP_DECL JointId ModelBuilder::push_joint(Joint j) {
  j.idx_q = m_.nq_;
  j.idx_v = m_.nv_;
  m_.nq_ += j.nq;
  m_.nv_ += j.nv;
  const JointId id = m_.njoints();
  m_.joint_ids_.emplace(j.name, id);
  m_.joints_.push_back(std::move(j));
  return id;
}

}  // namespace htamp::kin
