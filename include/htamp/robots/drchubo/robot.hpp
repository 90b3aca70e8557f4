#pragma once
// The bundled DRC-HUBO, ready for planning: the kinematic model, its analytic limb IK bound to the
// model's frames, the link collision geometry, the walk-ready stance, stance constraints for the
// whole-body IK, the hands' grasp frames and the seed configurations of the paper's Fig. 5.

#include <algorithm>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "htamp/collision/robot_geometry.hpp"
#include "htamp/collision/urdf.hpp"
#include "htamp/config.hpp"
#include "htamp/humanoid/concepts.hpp"
#include "htamp/constraints/support_polygon.hpp"
#include "htamp/constraints/tsr_factories.hpp"
#include "htamp/constraints/tsr.hpp"
#include "htamp/ik/localized_ik.hpp"
#include "htamp/ik/seed_store.hpp"
#include "htamp/ik/stance_check.hpp"
#include "htamp/ik/whole_body_ik.hpp"
#include "htamp/kinematics/kinematics.hpp"
#include "htamp/robots/drchubo/arm_ik.hpp"
#include "htamp/robots/drchubo/leg_ik.hpp"
#include "htamp/robots/drchubo/limb_chain.hpp"
#include "htamp/robots/detail/biped_stance.hpp"
#include "htamp/robots/drchubo/model.hpp"
#include "htamp/walking/concepts.hpp"

namespace htamp::drchubo {

/// The palm frame's axes (from the reference URDF's finger joints): the fingers extend along the
/// palm's -z, and close along its x (fingers at +x, thumbs at -x). An object held between them
/// sits `grip_depth` along -z.
inline constexpr double grip_depth = 0.03;

/// How far a side grasp may slide along a box's vertical axis from its centre (the side grasp
/// TSR's height band): none. Bands of +-2 cm and of 0 to +2 cm were measured slower on the
/// blocks and puzzle scenarios (docs/humanoid.md): the grasps are no easier to reach there, and
/// fewer samples share a grasp.
inline constexpr double side_grasp_band = 0.0;

/// The palm's grasps of an upright box of full size `size`, as Task Space Regions in the box's
/// frame: side grasps (the fingers horizontal into the box, the box centre grip_depth ahead of the
/// palm, any yaw about the box's vertical axis, at its centre (side_grasp_band)), in the two
/// rolls of the palm about the fingers; and top grasps (the fingers down, the palm 2 cm above the
/// box's top, any yaw).
HTAMP_DECL humanoid::GraspRegions box_grasp_regions(const Vector3& size);

/// The palm frame's layout: the fingers along -z; in a top grasp the robot faces along x (fingers
/// away from it, the thumbs toward it); in the bundled side-grasp seeds the left palm's y axis
/// points down, the right's up.
inline humanoid::HandLayout hand_layout(Side s) {
  return {-Vector3::UnitZ(), Vector3::UnitX(), s == Side::left ? Vector3(-Vector3::UnitY()) : Vector3(Vector3::UnitY())};
}

/// The palm pose that presses a button at `world_p` downward, fingers down, turned `yaw`.
HTAMP_DECL Isometry3 press_pose(const Vector3& world_p, double yaw);

/// The walk-ready posture for walking and standing: the crouched legs of drchubo::walk_ready, the
/// arms hanging a little out from the hips (shoulder roll 0.12 rad, elbows bent 0.3 rad), so that
/// nothing reaches far ahead of the feet (the bench stance's forearms point 0.41 m forward, which
/// would make the walking volume 0.75 m deep), and the hands, or a held block, clear the thighs
/// when the knees come forward.
HTAMP_DECL VectorX walking_posture(const kin::Model& model);

/// The DRC-HUBO's step limits (a slow quasi-static walker): its stance width is twice the
/// 0.0885 m hip offset; steps are short so the walking volume stays shallow (it covers half a
/// step either way); the soles (0.134 m wide) keep a 1 cm gap when the trailing foot closes in by
/// max_lateral. The validation bounds are looser than the generation limits so rounding never
/// trips them. A step takes 1 s, a chosen figure for a quasi-static walker of the DRC-HUBO's
/// class (its plans' execution time; no walking controller is bundled).
inline walking::FootstepParams footstep_params() {
  walking::FootstepParams p;
  p.step_duration = 1.0;
  p.stance_width = 0.177;
  p.max_forward = 0.15;
  p.max_backward = 0.12;
  p.max_lateral = 0.025;
  p.max_turn = 0.20;
  p.sole_x_min = sole_x_min;
  p.sole_x_max = sole_x_max;
  p.sole_y_min = sole_y_min;
  p.sole_y_max = sole_y_max;
  p.rel_x_min = -0.26;
  p.rel_x_max = 0.52;
  p.rel_y_min = 0.12;
  p.rel_y_max = 0.40;
  p.rel_yaw_max = 0.62;
  return p;
}

/// The height of the DRC-HUBO's walking volume as the validator extrudes a plan's planar walking
/// geometry (m): above the head at walk-ready.
inline constexpr double walking_height = 1.8;

/// Everything the planners need of the DRC-HUBO. Build once (loads the URDF, generates seeds);
/// the members are immutable afterwards, so one Robot serves any number of planners.
/// `Robot()` is the bundled model; `Robot(path)` reads a variant of it (its own limits, inertias,
/// link boxes, limb lengths) and throws kin::UrdfError naming the file and what does not fit: a
/// broken URDF, a missing DRC-HUBO joint or link, limbs whose axes the closed-form IK cannot solve.
// The numbers in the comments (w1..w7, h1..h10) are the requirements of walking::walking_robot
// and humanoid::humanoid_robot that each member meets.
struct Robot {
  using LegIk = drchubo::LegIk;  // w1
  using ArmIk = drchubo::ArmIk;  // h1

  kin::Model model;  // w2
  std::unique_ptr<LegIk> left_leg, right_leg;
  std::unique_ptr<ArmIk> left_arm, right_arm;
  ik::HumanoidLimbs<LegIk, ArmIk> limbs;  // w3, h1
  collision::RobotGeometry geometry;      // w6
  VectorX walk_ready_q;           ///< walk-ready with the walking base at the origin (w5)
  Index l_sole = 0, r_sole = 0, l_palm = 0, r_palm = 0, pelvis = 0, torso = 0;  // pelvis: h2
  ik::SeedStore seeds;  // h6

  Robot() : Robot(urdf_path()) {}
  explicit Robot(const std::string& urdf);

 private:
  void build(const std::string& urdf);

 public:

  // --- walking::walking_robot and humanoid::humanoid_robot (their requirements, by number) ---
  static std::string_view name() { return "drchubo"; }                                   // h10
  Index sole_frame(Side s) const { return s == Side::left ? l_sole : r_sole; }            // w4
  static constraints::SoleRectangle sole_rectangle(Side s) {                              // w4
    return sole(s == Side::left ? left_sole_rectangle : right_sole_rectangle);
  }
  static walking::FootstepParams footstep_params() { return drchubo::footstep_params(); }  // w7
  Index palm(Side s) const { return s == Side::left ? l_palm : r_palm; }                  // h3
  std::string_view palm_name(Side s) const { return palm_frame(s); }                      // h3
  static humanoid::GraspRegions box_grasp_regions(const Vector3& size) { return drchubo::box_grasp_regions(size); }  // h4
  static humanoid::HandLayout hand_layout(Side s) { return drchubo::hand_layout(s); }             // h4
  static Isometry3 press_pose(const Vector3& p, double yaw) { return drchubo::press_pose(p, yaw); }  // h5
  static double walking_height() { return drchubo::walking_height; }                      // h9

  VectorX at_base(const Pose2& base, const VectorX& q) const { return stance_.at_base(base, q); }
  VectorX walk_ready_at(const Pose2& base) const { return stance_.at_base(base, walk_ready_q); }    // h8
  ik::StanceConstraints fixed_feet(const Pose2& base) const { return stance_.fixed_feet(base); }    // h7
  ik::StanceConstraints free_feet() const { return stance_.free_feet(); }                           // h7
  Pose2 stance_of(kin::Data& d, const VectorX& q) const { return stance_.stance_of(model, d, q); }  // h8

 private:
  robots::detail::BipedStance stance_;

  static constraints::SoleRectangle sole(const SoleRectangle& r) { return {r.x_min, r.x_max, r.y_min, r.y_max}; }

  // Seeds like the paper's Fig. 5: for each hand, side grasps (fingers forward) and top grasps
  // (fingers down) at table heights 0.6 to 1.1 m, solved once from walk-ready by Algorithm 1.
  void make_seeds();
};

static_assert(walking::walking_robot<Robot>);
static_assert(humanoid::humanoid_robot<Robot>);

}  // namespace htamp::drchubo

#if HTAMP_HEADER_ONLY
#include "htamp/robots/drchubo/robot.ipp"
#endif
