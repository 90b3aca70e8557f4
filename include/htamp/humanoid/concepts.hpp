#pragma once
// The humanoid_robot concept: what the humanoid planner (the six action samplers of section IV)
// and the plan validator need to know of a humanoid, beyond what walking needs. A bundled robot
// (robots/<name>/) models it and says so with a static_assert beside its type;
// docs/adding-a-robot.md walks through each requirement with a worked example.

#include <concepts>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "htamp/constraints/tsr.hpp"
#include "htamp/core/pose.hpp"
#include "htamp/core/types.hpp"
#include "htamp/ik/analytic_limb_ik.hpp"
#include "htamp/ik/seed_store.hpp"
#include "htamp/ik/stance_check.hpp"
#include "htamp/ik/whole_body_ik.hpp"
#include "htamp/kinematics/data.hpp"
#include "htamp/walking/concepts.hpp"

namespace htamp::humanoid {

/// A family of grasps of a box as a Task Space Region in the box's frame (origin at its centre,
/// +z up): every pose of `region` (world_T_w read as box_T_w) is a hand pose box_T_hand that holds
/// the box. `kind` is "side" (the hand beside the box, fingers in along the robot's heading) or
/// "top" (from above). The planner samples a grasp from a region and lets the IK's hand move
/// anywhere in it (the TSR distance); constraints/tsr_factories.hpp builds the usual ones.
struct GraspRegion {
  std::string kind;
  constraints::TaskSpaceRegion region;
};
using GraspRegions = std::vector<GraspRegion>;

/// How a hand frame is laid out, in that frame: `fingers` is the way the fingers point (into the
/// box in a side grasp, the way the robot then faces); `top_facing` the axis the robot faces along
/// in a top grasp (fingers down); `side_up` the axis that points up in the hand's side-grasp seeds
/// (a side grasp rolled the other way needs the wrist turned half a circle from every seed).
struct HandLayout {
  Vector3 fingers = -Vector3::UnitZ();
  Vector3 top_facing = Vector3::UnitX();
  Vector3 side_up = Vector3::UnitY();
};

/// A type R (const r) models humanoid_robot when it models walking::walking_robot and:
///  1. `R::ArmIk` models ik::analytic_limb_ik, and `r.limbs` is the ik::HumanoidLimbs<R::LegIk,
///     R::ArmIk> of Algorithms 1 and 2: two legs and two arms, left then right; each arm places
///     its hand frame relative to the torso.
///  2. `r.pelvis` is the frame Algorithm 2 moves (the floating base's link).
///  3. `r.palm(Side)` is that hand's frame (the plan file's hand_pose frame), `r.palm_name(Side)`
///     its name (the seed file's hand_frame).
///  4. `r.box_grasp_regions(size)`: how the hand holds an upright box of that full size (x, y, z),
///     as grasp regions (GraspRegions, at least one);
///     `r.hand_layout(Side)`: that hand frame's layout (HandLayout).
///  5. `r.press_pose(point, yaw)`: the hand pose that presses a button at `point` downward.
///  6. `r.seeds`: the grasp seeds of Algorithm 2 (ik::SeedStore), for both hands.
///  7. `r.fixed_feet(base)` and `r.free_feet()`: the stance constraints of the IK with both soles
///     at the walk-ready stance at `base`, or anywhere flat on the floor (x, y, yaw free).
///  8. `r.stance_of(data, q)`: the walking base (soles' midpoint, heading) of configuration q;
///     `r.walk_ready_at(base)`: walk_ready_q standing at `base`.
///  9. `r.walking_height()`: the height of the walking volume above the floor (m) that the
///     validator extrudes a plan's planar walking geometry to.
/// 10. `r.name()`: the name the plan file gives the robot (its `robot` field).
/// The pairs of links that may touch are part of `r.geometry` (walking_robot, requirement 6).
template <class R>
concept humanoid_robot =
    walking::walking_robot<R> && ik::analytic_limb_ik<typename R::ArmIk> &&
    requires(const R& r, Side s, const Vector3& size, const Vector3& point, double yaw, const Pose2& base, kin::Data& d,
             const VectorX& q) {
      { r.limbs } -> std::convertible_to<const ik::HumanoidLimbs<typename R::LegIk, typename R::ArmIk>&>;
      { r.pelvis } -> std::convertible_to<Index>;
      { r.palm(s) } -> std::convertible_to<Index>;
      { r.palm_name(s) } -> std::convertible_to<std::string_view>;
      { r.box_grasp_regions(size) } -> std::convertible_to<GraspRegions>;
      { r.hand_layout(s) } -> std::convertible_to<HandLayout>;
      { r.press_pose(point, yaw) } -> std::convertible_to<Isometry3>;
      { r.seeds } -> std::convertible_to<const ik::SeedStore&>;
      { r.fixed_feet(base) } -> std::convertible_to<ik::StanceConstraints>;
      { r.free_feet() } -> std::convertible_to<ik::StanceConstraints>;
      { r.stance_of(d, q) } -> std::convertible_to<Pose2>;
      { r.walk_ready_at(base) } -> std::convertible_to<VectorX>;
      { r.walking_height() } -> std::convertible_to<double>;
      { r.name() } -> std::convertible_to<std::string_view>;
    };

}  // namespace htamp::humanoid
