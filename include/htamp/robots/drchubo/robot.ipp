#pragma once
// The definitions of robots/drchubo/robot.hpp's HTAMP_DECL functions (config.hpp: inline through
// the header, or compiled once by src/robots.cpp).
#include "htamp/robots/drchubo/robot.hpp"
#include "htamp/ik/grasp_seeds.hpp"

namespace htamp::drchubo {

HTAMP_DECL humanoid::GraspRegions box_grasp_regions(const Vector3& size) {
  humanoid::GraspRegions out;
  const Vector3 d = Vector3::UnitX();  // the fingers' direction at yaw 0, into the box
  for (const double s : {1.0, -1.0}) {
    const Vector3 x = s * Vector3::UnitY(), z = -d;
    Isometry3 box_T_palm = Isometry3::Identity();
    box_T_palm.linear() << x, z.cross(x), z;
    box_T_palm.translation() = -grip_depth * d;
    out.push_back({"side", constraints::box_side_grasp_tsr(box_T_palm, 0.0, side_grasp_band)});
  }
  Isometry3 box_T_palm = Isometry3::Identity();
  const Vector3 x = Vector3::UnitX(), z = Vector3::UnitZ();  // the palm's z up: fingers down
  box_T_palm.linear() << x, z.cross(x), z;
  box_T_palm.translation() = Vector3(0, 0, 0.5 * size.z() + 0.02);
  out.push_back({"top", constraints::box_top_grasp_tsr(box_T_palm)});
  return out;
}

HTAMP_DECL Isometry3 press_pose(const Vector3& world_p, double yaw) {
  Isometry3 T = Isometry3::Identity();
  const Vector3 x(std::cos(yaw), std::sin(yaw), 0), z(0, 0, 1);
  T.linear() << x, z.cross(x), z;
  // The palm (the plan file's hand frame) comes down onto the point, within the validator's
  // 1 cm; the fingers reach below it, so a button stands clear of anything under it.
  T.translation() = world_p + Vector3(0, 0, 0.005);
  return T;
}

HTAMP_DECL VectorX walking_posture(const kin::Model& model) {
  VectorX q = walk_ready(model);
  set_joints<7>(model, q, left_arm_joints, {0.15, 0.05, 0, -0.3, 0, 0, 0});
  set_joints<7>(model, q, right_arm_joints, {0.15, -0.05, 0, -0.3, 0, 0, 0});
  return q;
}

HTAMP_DECL Robot::Robot(const std::string& urdf) : model(load_model_from(urdf)) {
  try {
    build(urdf);
  } catch (const kin::UrdfError&) {
    throw;
  } catch (const Error& e) {
    throw kin::UrdfError(urdf + ": not usable as a DRC-HUBO: " + e.what());
  }
}

HTAMP_DECL void Robot::build(const std::string& urdf) {
  const auto& m = model;
  l_sole = m.frame_id(left_sole_frame);
  r_sole = m.frame_id(right_sole_frame);
  l_palm = m.frame_id(left_palm_frame);
  r_palm = m.frame_id(right_palm_frame);
  pelvis = m.frame_id(pelvis_frame);
  torso = m.frame_id(torso_frame);
  left_leg = std::make_unique<LegIk>(leg_chain(m, Side::left));
  right_leg = std::make_unique<LegIk>(leg_chain(m, Side::right));
  left_arm = std::make_unique<ArmIk>(arm_chain(m, Side::left));
  right_arm = std::make_unique<ArmIk>(arm_chain(m, Side::right));
  limbs.legs = {{left_leg.get(), pelvis, l_sole}, {right_leg.get(), pelvis, r_sole}};
  limbs.arms = {{left_arm.get(), torso, l_palm}, {right_arm.get(), torso, r_palm}};

  // The walk-ready stance, re-expressed so that the walking base (sole midpoint) is the origin.
  stance_ = robots::detail::BipedStance::from_posture(m, walking_posture(m), l_sole, r_sole,
                                                      {sole(left_sole_rectangle), sole(right_sole_rectangle)});
  walk_ready_q = stance_.walk_ready_q;

  // Link geometry: the URDF boxes, adjacent bodies allowed to touch, and the pairs that touch at
  // drchubo::walk_ready (the bundled housings; docs/collision.md). The same allowed set as
  // htamp-validate's, so that what the planner accepts the validator accepts.
  geometry = collision::load_robot_geometry(urdf, m);
  kin::Data d(m);
  kin::forward_kinematics(m, d, walk_ready(m));
  collision::allow_pairs_colliding_at(geometry, d.world_T_frame);
  make_seeds();
}

HTAMP_DECL void Robot::make_seeds() {
  std::vector<ik::GraspSeedSpec> specs;
  for (const Side s : {Side::left, Side::right}) {
    const double y = s == Side::left ? 0.22 : -0.22;
    for (int k = 0; k <= 5; ++k) {
      const double z = 1.1 - 0.1 * k;
      const std::string h = std::to_string(static_cast<int>(std::lround(z * 100)));
      Isometry3 side = Isometry3::Identity();
      side.linear() << Vector3(0, s == Side::left ? 1 : -1, 0), Vector3(0, 0, s == Side::left ? -1 : 1), Vector3(-1, 0, 0);
      for (const double reach : {0.60, 0.52, 0.42}) {  // longest first: tables keep the robot back
        side.translation() = Vector3(reach, y, z);
        specs.push_back({std::string(s == Side::left ? "left" : "right") + "_side_" + h + "_" +
                             std::to_string(static_cast<int>(reach * 100)),
                         std::string(palm_frame(s)), side});
      }
      for (const double reach : {0.58, 0.50, 0.40}) {
        const Isometry3 top = press_pose(Vector3(reach, y, z - 0.005), 0.0);
        specs.push_back({std::string(s == Side::left ? "left" : "right") + "_top_" + h + "_" +
                             std::to_string(static_cast<int>(reach * 100)),
                         std::string(palm_frame(s)), top});
      }
    }
  }
  ik::WholeBodyIkData<kin::Model> d(model);
  seeds = ik::make_grasp_seeds(model, limbs, free_feet(), pelvis, walk_ready_q, specs, d);
  // The walk-ready stance itself is a seed of last resort for either hand.
  seeds.add({"left_walk_ready", std::string(left_palm_frame), walk_ready_q});
  seeds.add({"right_walk_ready", std::string(right_palm_frame), walk_ready_q});
}

}  // namespace htamp::drchubo
