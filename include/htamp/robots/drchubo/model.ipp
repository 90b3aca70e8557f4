#pragma once
// The definitions of robots/drchubo/model.hpp's HTAMP_DECL functions (config.hpp: inline through
// the header, or compiled once by src/robots.cpp).
#include "htamp/robots/drchubo/model.hpp"

namespace htamp::drchubo {

HTAMP_DECL kin::Model add_named_frames(kin::Model model) {
  kin::ModelBuilder b(std::move(model));
  const auto down = [](double d) {
    Isometry3 T = Isometry3::Identity();
    T.translation() = Vector3(0, 0, -d);
    return T;
  };
  const kin::Model& m = b.current();
  b.add_frame_relative(std::string(left_sole_frame), m.frame_id("Body_LAR"), down(sole_offset));
  b.add_frame_relative(std::string(right_sole_frame), m.frame_id("Body_RAR"), down(sole_offset));
  b.add_frame_relative(std::string(left_palm_frame), m.frame_id("Body_LWR"), down(palm_offset));
  b.add_frame_relative(std::string(right_palm_frame), m.frame_id("Body_RWR"), down(palm_offset));
  return b.build();
}

HTAMP_DECL void require_drchubo_structure(const kin::Model& model, const std::string& path) {
  const auto joints = [&](const auto& names) {
    for (const std::string_view n : names)
      if (!model.has_joint(n))
        throw kin::UrdfError(path + ": joint '" + std::string(n) + "': missing (a DRC-HUBO model needs it)");
  };
  joints(left_leg_joints);
  joints(right_leg_joints);
  joints(left_arm_joints);
  joints(right_arm_joints);
  joints(torso_joints);
  joints(neck_joints);
  for (const std::string_view link : {pelvis_frame, torso_frame, std::string_view("Body_LAR"), std::string_view("Body_RAR"),
                                      std::string_view("Body_LWR"), std::string_view("Body_RWR")})
    if (!model.has_frame(link))
      throw kin::UrdfError(path + ": link '" + std::string(link) + "': missing (a DRC-HUBO model needs it)");
}

HTAMP_DECL kin::Model load_model_from(const std::string& path, kin::RootJoint root) {
  kin::Model m = kin::load_urdf(path, root);
  require_drchubo_structure(m, path);
  return add_named_frames(std::move(m));
}

HTAMP_DECL kin::Model load_model(kin::RootJoint root) {
  return load_model_from(urdf_path(), root);
}

HTAMP_DECL VectorX walk_ready(const kin::Model& model) {
  HTAMP_CHECK(model.has_floating_base(), "drchubo::walk_ready needs a floating-base model");
  VectorX q = kin::neutral(model);
  set_joints<6>(model, q, left_leg_joints, {0, 0, -0.4, 0.8, -0.4, 0});
  set_joints<6>(model, q, right_leg_joints, {0, 0, -0.4, 0.8, -0.4, 0});
  set_joints<7>(model, q, left_arm_joints, {0.5, 0, 0, -2, 0, 0, 0});
  set_joints<7>(model, q, right_arm_joints, {0.5, 0, 0, -2, 0, 0, 0});
  robots::detail::stand_on_floor(model, q, left_sole_frame, right_sole_frame);
  return q;
}

}  // namespace htamp::drchubo
