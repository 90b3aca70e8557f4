#pragma once
// The definitions of robots/jvrc1/model.hpp's HTAMP_DECL functions (config.hpp: inline through the
// header, or compiled once by src/robots.cpp).
#include "htamp/robots/jvrc1/model.hpp"

namespace htamp::jvrc1 {

HTAMP_DECL Isometry3 ankle_T_sole() {
  Isometry3 T = Isometry3::Identity();
  T.translation() = Vector3(0.030310330912470818, -0.001216750591993332, -0.10773589462041855);
  return T;
}

HTAMP_DECL Isometry3 wrist_T_gripper(Side s) {
  Isometry3 T = Isometry3::Identity();
  T.linear() = Eigen::AngleAxisd(3.14, Vector3::UnitX()).toRotationMatrix();
  T.translation() = Vector3(0, s == Side::left ? -0.0085 : 0.0085, -0.095);
  return T;
}

HTAMP_DECL void require_jvrc1_structure(const kin::Model& model, const std::string& path) {
  const auto joints = [&](const auto& names) {
    for (const std::string_view n : names)
      if (!model.has_joint(n)) throw kin::UrdfError(path + ": joint '" + std::string(n) + "': missing (a JVRC-1 model needs it)");
  };
  joints(left_leg_joints);
  joints(right_leg_joints);
  joints(left_arm_joints);
  joints(right_arm_joints);
  joints(torso_joints);
  joints(neck_joints);
  for (const std::string_view link : {pelvis_frame, torso_frame, std::string_view("L_ANKLE_P_S"), std::string_view("R_ANKLE_P_S"),
                                      std::string_view("L_WRIST_Y_S"), std::string_view("R_WRIST_Y_S")})
    if (!model.has_frame(link)) throw kin::UrdfError(path + ": link '" + std::string(link) + "': missing (a JVRC-1 model needs it)");
}

HTAMP_DECL kin::Model load_model_from(const std::string& path, kin::RootJoint root) {
  kin::Model m = kin::load_urdf(path, root);
  require_jvrc1_structure(m, path);
  kin::ModelBuilder b(std::move(m));
  const kin::Model& c = b.current();
  b.add_frame_relative(std::string(left_sole_frame), c.frame_id("L_ANKLE_P_S"), ankle_T_sole());
  b.add_frame_relative(std::string(right_sole_frame), c.frame_id("R_ANKLE_P_S"), ankle_T_sole());
  b.add_frame_relative(std::string(left_hand_frame), c.frame_id("L_WRIST_Y_S"), wrist_T_gripper(Side::left));
  b.add_frame_relative(std::string(right_hand_frame), c.frame_id("R_WRIST_Y_S"), wrist_T_gripper(Side::right));
  return b.build();
}

HTAMP_DECL kin::Model load_model(kin::RootJoint root) { return load_model_from(urdf_path(), root); }

HTAMP_DECL VectorX walk_ready(const kin::Model& model) {
  HTAMP_CHECK(model.has_floating_base(), "jvrc1::walk_ready needs a floating-base model");
  VectorX q = kin::neutral(model);
  // With the knee and ankle x offsets the shank is not along the knee-ankle line: the ankle pitch
  // that levels the sole is -(hip + knee), since all three pitch axes are parallel.
  set_joints<6>(model, q, left_leg_joints, {-0.35, 0, 0, 0.75, 0, -0.40});
  set_joints<6>(model, q, right_leg_joints, {-0.35, 0, 0, 0.75, 0, -0.40});
  set_joints<7>(model, q, left_arm_joints, {0, 0.15, 0, -0.35, 0, 0, 0});
  set_joints<7>(model, q, right_arm_joints, {0, -0.15, 0, -0.35, 0, 0, 0});
  robots::detail::stand_on_floor(model, q, left_sole_frame, right_sole_frame);
  return q;
}

}  // namespace htamp::jvrc1
