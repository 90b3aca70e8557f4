#pragma once
// From the planner's values to the plan file's (htamp-plan/1): joint names in model order,
// whole-body configurations, poses as [x, y, z, w, x, y, z], the planar walking geometry.

#include <array>
#include <string>
#include <vector>

#include "htamp/humanoid/records.hpp"
#include "htamp/io/plan.hpp"
#include "htamp/kinematics/floating_base.hpp"
#include "htamp/kinematics/model.hpp"
#include "htamp/walking/walking_volume.hpp"

namespace htamp::humanoid {

/// The plan file's joint_names: every one-dof joint after the floating base, in model order.
inline std::vector<std::string> plan_joint_names(const kin::Model& model) {
  std::vector<std::string> names;
  for (const auto& j : model.joints())
    if (j.idx_q >= 7 && j.nq == 1) names.push_back(j.name);
  return names;
}

/// The plan file's walking_geometry: the volume's planar box (centred on the base frame).
inline io::WalkingGeometry plan_walking_geometry(const walking::WalkingVolume& volume) {
  io::WalkingGeometry g;
  const Vector3 s = volume.body.box.size;
  g.box = std::array<double, 2>{s.x(), s.y()};
  return g;
}

inline io::PoseArray pose_array(const Isometry3& T) {
  const Quaternion r(T.linear());
  return {T.translation().x(), T.translation().y(), T.translation().z(), r.w(), r.x(), r.y(), r.z()};
}

/// A trajectory as plan-file configurations, forward or reversed.
inline std::vector<io::BodyConfiguration> body_configurations(const kin::Model& model, const std::vector<VectorX>& t,
                                                              bool reversed) {
  std::vector<io::BodyConfiguration> out;
  out.reserve(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    const VectorX& q = t[reversed ? t.size() - 1 - k : k];
    io::BodyConfiguration c;
    c.base = kin::base_xyz_wxyz(q);
    for (const auto& j : model.joints())
      if (j.idx_q >= 7 && j.nq == 1) c.joints.push_back(q[j.idx_q]);
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace htamp::humanoid
