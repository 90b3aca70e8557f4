#pragma once
// The bundled JVRC-1, ready for planning: the kinematic model, the closed-form limb IK bound to the
// model's frames (spherical hip and two-axis ankle; spherical shoulder and wrist with 4 mm elbow
// offsets: the generic solvers of ik/limb/ take those offsets exactly), the links' convex hulls,
// the walk-ready stance, stance constraints for the whole-body IK, the gripper's grasps and the seeds.

#include <algorithm>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "htamp/collision/qhull_file.hpp"
#include "htamp/collision/robot_geometry.hpp"
#include "htamp/collision/urdf.hpp"
#include "htamp/config.hpp"
#include "htamp/constraints/support_polygon.hpp"
#include "htamp/constraints/tsr_factories.hpp"
#include "htamp/humanoid/concepts.hpp"
#include "htamp/ik/limb/chain.hpp"
#include "htamp/ik/limb/spherical_arm.hpp"
#include "htamp/ik/limb/spherical_leg.hpp"
#include "htamp/ik/seed_store.hpp"
#include "htamp/ik/stance_check.hpp"
#include "htamp/ik/whole_body_ik.hpp"
#include "htamp/kinematics/kinematics.hpp"
#include "htamp/robots/detail/biped_stance.hpp"
#include "htamp/robots/jvrc1/model.hpp"
#include "htamp/walking/concepts.hpp"

namespace htamp::jvrc1 {

/// Where a gripped box's centre lies along the gripper frame's z (out along the fingers): the
/// fingers, fixed open as a parallel jaw 6 cm wide, hold a 5 cm block 3.5 cm beyond the gripper
/// surface, clear of the palm.
inline constexpr double grip_depth = 0.035;

/// How far a side grasp may slide along a box's vertical axis from its centre (the side grasp
/// TSR's height band): none. Bands of +-2 cm and of 0 to +2 cm were measured slower on the
/// blocks and puzzle scenarios (docs/humanoid.md): the grasps are no easier to reach there, and
/// fewer samples share a grasp.
inline constexpr double side_grasp_band = 0.0;

/// The gripper's grasps of an upright box of full size `size`, as Task Space Regions in the box's
/// frame: side grasps (the fingers horizontal into the box, the jaw closing horizontally, the box
/// centre grip_depth beyond the gripper surface, any yaw about the box's vertical axis, at
/// its centre, side_grasp_band), in the two rolls of the gripper about the fingers; and top
/// grasps (the fingers down, the box's top 1 cm beyond the gripper surface, so the fingertips reach
/// 5.5 cm down its sides; any yaw).
HTAMP_DECL humanoid::GraspRegions box_grasp_regions(const Vector3& size);

/// The gripper frame's axes: the fingers point along +z; in a side grasp the hands' seeds keep x
/// up (right) or down (left), the thumbs toward the body; in a top grasp the robot faces along x.
inline humanoid::HandLayout hand_layout(Side s) {
  return {Vector3::UnitZ(), Vector3::UnitX(), s == Side::left ? Vector3(-Vector3::UnitX()) : Vector3(Vector3::UnitX())};
}

/// The gripper pose that presses a button at `world_p` downward, fingers down, facing `yaw`: the
/// gripper surface at the point, the open fingers straddling it.
HTAMP_DECL Isometry3 press_pose(const Vector3& world_p, double yaw);

/// The JVRC-1's step limits: its stance width is twice the 0.096 m hip offset; steps as short as
/// the DRC-HUBO's keep the walking volume shallow; the 0.08 m wide soles keep a 1 cm gap when the
/// trailing foot closes in by max_lateral. Validation bounds are looser than the generation limits.
/// A step takes 0.8 s, a chosen figure for a dynamic walker of its size (its plans' execution
/// time; no walking controller is bundled).
inline walking::FootstepParams footstep_params() {
  walking::FootstepParams p;
  p.step_duration = 0.8;
  p.stance_width = 0.192;
  p.max_forward = 0.15;
  p.max_backward = 0.12;
  p.max_lateral = 0.025;
  p.max_turn = 0.20;
  p.sole_x_min = sole_rectangle.x_min;
  p.sole_x_max = sole_rectangle.x_max;
  p.sole_y_min = sole_rectangle.y_min;
  p.sole_y_max = sole_rectangle.y_max;
  p.rel_x_min = -0.26;
  p.rel_x_max = 0.52;
  p.rel_y_min = 0.12;
  p.rel_y_max = 0.40;
  p.rel_yaw_max = 0.62;
  return p;
}

/// The height of the walking volume as the validator extrudes a plan's walking geometry (m):
/// above the head at walk-ready.
inline constexpr double walking_height = 1.8;

/// The links' collision geometry: each mesh of the URDF replaced by its convex hull
/// (`<hull_dir>/<mesh name>-ch.txt`, placed by the <collision> origin); adjacent bodies allowed to
/// touch, and the pairs that touch at walk-ready (joint housings) allowed.
HTAMP_DECL collision::RobotGeometry load_geometry(const std::string& urdf, const kin::Model& m, const VectorX& walk_ready_q);

/// Everything the planners need of the JVRC-1. Build once (loads the URDF and the hulls, generates
/// seeds); immutable afterwards. `Robot(path)` reads a variant of the model and throws
/// kin::UrdfError naming the file and what does not fit.
// The numbers in the comments are the requirements of walking::walking_robot (w) and
// humanoid::humanoid_robot (h).
struct Robot {
  using LegIk = ik::SphericalLegIk;  // w1
  using ArmIk = ik::SphericalArmIk;  // h1

  kin::Model model;  // w2
  std::unique_ptr<LegIk> left_leg, right_leg;
  std::unique_ptr<ArmIk> left_arm, right_arm;
  ik::HumanoidLimbs<LegIk, ArmIk> limbs;  // w3, h1
  collision::RobotGeometry geometry;      // w6
  VectorX walk_ready_q;                   // w5
  Index l_sole = 0, r_sole = 0, l_hand = 0, r_hand = 0, pelvis = 0, torso = 0;  // pelvis: h2
  ik::SeedStore seeds;                    // h6

  Robot() : Robot(urdf_path()) {}
  explicit Robot(const std::string& urdf);

  static std::string_view name() { return "jvrc1"; }                                    // h10
  Index sole_frame(Side s) const { return s == Side::left ? l_sole : r_sole; }           // w4
  static constraints::SoleRectangle sole_rectangle(Side) {                               // w4
    return {jvrc1::sole_rectangle.x_min, jvrc1::sole_rectangle.x_max, jvrc1::sole_rectangle.y_min, jvrc1::sole_rectangle.y_max};
  }
  static walking::FootstepParams footstep_params() { return jvrc1::footstep_params(); }  // w7
  Index palm(Side s) const { return s == Side::left ? l_hand : r_hand; }                 // h3
  std::string_view palm_name(Side s) const { return s == Side::left ? left_hand_frame : right_hand_frame; }  // h3
  static humanoid::GraspRegions box_grasp_regions(const Vector3& size) { return jvrc1::box_grasp_regions(size); }  // h4
  static humanoid::HandLayout hand_layout(Side s) { return jvrc1::hand_layout(s); }                            // h4
  static Isometry3 press_pose(const Vector3& p, double yaw) { return jvrc1::press_pose(p, yaw); }        // h5
  static double walking_height() { return jvrc1::walking_height; }                                      // h9

  VectorX at_base(const Pose2& base, const VectorX& q) const { return stance_.at_base(base, q); }
  VectorX walk_ready_at(const Pose2& base) const { return stance_.at_base(base, walk_ready_q); }    // h8
  ik::StanceConstraints fixed_feet(const Pose2& base) const { return stance_.fixed_feet(base); }    // h7
  ik::StanceConstraints free_feet() const { return stance_.free_feet(); }                           // h7
  Pose2 stance_of(kin::Data& d, const VectorX& q) const { return stance_.stance_of(model, d, q); }  // h8

 private:
  robots::detail::BipedStance stance_;

  void build(const std::string& urdf);

  // Seeds like the paper's Fig. 5: for each hand, side grasps (fingers forward, the jaw closing
  // horizontally) and top grasps (fingers down) at table heights 0.6 to 1.1 m, solved once from
  // walk-ready by Algorithm 1.
  void make_seeds();
};

static_assert(walking::walking_robot<Robot>);
static_assert(humanoid::humanoid_robot<Robot>);

}  // namespace htamp::jvrc1

#if HTAMP_HEADER_ONLY
#include "htamp/robots/jvrc1/robot.ipp"
#endif
