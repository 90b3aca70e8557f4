#pragma once
// The definitions of robots/jvrc1/robot.hpp's HTAMP_DECL functions (config.hpp: inline through the
// header, or compiled once by src/robots.cpp).
#include "htamp/robots/jvrc1/robot.hpp"
#include "htamp/ik/grasp_seeds.hpp"

namespace htamp::jvrc1 {

HTAMP_DECL humanoid::GraspRegions box_grasp_regions(const Vector3& size) {
  humanoid::GraspRegions out;
  const Vector3 z = Vector3::UnitX();  // the fingers' direction at yaw 0, into the box
  for (const double s : {1.0, -1.0}) {
    const Vector3 y = s * Vector3::UnitY();
    Isometry3 box_T_hand = Isometry3::Identity();
    box_T_hand.linear() << y.cross(z), y, z;
    box_T_hand.translation() = -grip_depth * z;
    out.push_back({"side", constraints::box_side_grasp_tsr(box_T_hand, 0.0, side_grasp_band)});
  }
  const Vector3 x = Vector3::UnitX(), down = -Vector3::UnitZ();  // fingers down
  Isometry3 box_T_hand = Isometry3::Identity();
  box_T_hand.linear() << x, down.cross(x), down;
  box_T_hand.translation() = Vector3(0, 0, 0.5 * size.z() + 0.01);
  out.push_back({"top", constraints::box_top_grasp_tsr(box_T_hand)});
  return out;
}

HTAMP_DECL Isometry3 press_pose(const Vector3& world_p, double yaw) {
  Isometry3 T = Isometry3::Identity();
  const Vector3 x(std::cos(yaw), std::sin(yaw), 0), z(0, 0, -1);
  T.linear() << x, z.cross(x), z;
  T.translation() = world_p + Vector3(0, 0, 0.005);
  return T;
}

HTAMP_DECL collision::RobotGeometry load_geometry(const std::string& urdf, const kin::Model& m, const VectorX& walk_ready_q) {
  const std::string dir = hull_dir();
  collision::RobotGeometry g = collision::load_robot_geometry(urdf, m, nullptr, [&dir](const std::string& mesh) {
    const auto slash = mesh.find_last_of('/');
    std::string stem = mesh.substr(slash == std::string::npos ? 0 : slash + 1);
    stem = stem.substr(0, stem.find_last_of('.'));
    return collision::Shape(collision::read_qhull_hull(dir + "/" + stem + "-ch.txt"));
  });
  kin::Data d(m);
  kin::forward_kinematics(m, d, walk_ready_q);
  collision::allow_pairs_colliding_at(g, d.world_T_frame);
  return g;
}

HTAMP_DECL Robot::Robot(const std::string& urdf) : model(load_model_from(urdf)) {
  try {
    build(urdf);
  } catch (const kin::UrdfError&) {
    throw;
  } catch (const Error& e) {
    throw kin::UrdfError(urdf + ": not usable as a JVRC-1: " + e.what());
  }
}

HTAMP_DECL void Robot::build(const std::string& urdf) {
  const auto& m = model;
  l_sole = m.frame_id(left_sole_frame);
  r_sole = m.frame_id(right_sole_frame);
  l_hand = m.frame_id(left_hand_frame);
  r_hand = m.frame_id(right_hand_frame);
  pelvis = m.frame_id(pelvis_frame);
  torso = m.frame_id(torso_frame);
  left_leg = std::make_unique<LegIk>(ik::limb_chain_from_model(m, pelvis_frame, left_leg_joints, left_sole_frame));
  right_leg = std::make_unique<LegIk>(ik::limb_chain_from_model(m, pelvis_frame, right_leg_joints, right_sole_frame));
  left_arm = std::make_unique<ArmIk>(ik::limb_chain_from_model(m, torso_frame, left_arm_joints, left_hand_frame));
  right_arm = std::make_unique<ArmIk>(ik::limb_chain_from_model(m, torso_frame, right_arm_joints, right_hand_frame));
  limbs.legs = {{left_leg.get(), pelvis, l_sole}, {right_leg.get(), pelvis, r_sole}};
  limbs.arms = {{left_arm.get(), torso, l_hand}, {right_arm.get(), torso, r_hand}};
  const constraints::SoleRectangle rect = sole_rectangle(Side::left);
  stance_ = robots::detail::BipedStance::from_posture(m, walk_ready(m), l_sole, r_sole, {rect, rect});
  walk_ready_q = stance_.walk_ready_q;
  geometry = load_geometry(urdf, m, walk_ready_q);
  make_seeds();
}

HTAMP_DECL void Robot::make_seeds() {
  std::vector<ik::GraspSeedSpec> specs;
  for (const Side s : {Side::left, Side::right}) {
    const double y = s == Side::left ? 0.22 : -0.22;
    const std::string hand = s == Side::left ? "left" : "right";
    const humanoid::HandLayout layout = hand_layout(s);
    for (int k = 0; k <= 5; ++k) {
      const double z = 1.1 - 0.1 * k;
      const std::string h = std::to_string(static_cast<int>(std::lround(z * 100)));
      Isometry3 side = Isometry3::Identity();
      // Fingers forward, the seed's up axis (layout.side_up) up.
      const Vector3 fz = Vector3::UnitX(), up = Vector3::UnitZ();
      const Vector3 fx = layout.side_up.x() > 0 ? up : Vector3(-up);
      side.linear() << fx, fz.cross(fx), fz;
      for (const double reach : {0.60, 0.52, 0.42}) {
        side.translation() = Vector3(reach, y, z);
        specs.push_back({hand + "_side_" + h + "_" + std::to_string(static_cast<int>(reach * 100)), std::string(palm_name(s)), side});
      }
      for (const double reach : {0.58, 0.50, 0.40}) {
        const Isometry3 top = press_pose(Vector3(reach, y, z - 0.005), 0.0);
        specs.push_back({hand + "_top_" + h + "_" + std::to_string(static_cast<int>(reach * 100)), std::string(palm_name(s)), top});
      }
    }
  }
  ik::WholeBodyIkData<kin::Model> d(model);
  seeds = ik::make_grasp_seeds(model, limbs, fixed_feet(Pose2{}), pelvis, walk_ready_q, specs, d);
  seeds.add({"left_walk_ready", std::string(left_hand_frame), walk_ready_q});
  seeds.add({"right_walk_ready", std::string(right_hand_frame), walk_ready_q});
}

}  // namespace htamp::jvrc1
