#pragma once
// RobotRef: any humanoid_robot with the limb solvers Leg and Arm, seen through one type (type
// erasure, as std::function does for callables). The planner and the validator instantiated for
// RobotRef<Leg, Arm> serve every robot with those limb solvers: a project with several robots
// compiles them once instead of once per robot type. The data the planner reads often (model,
// limbs, geometry, posture, seeds) are references into the robot; the rest goes through a table of
// functions, called a few times per sample. The robot must outlive the RobotRef.

#include <concepts>
#include <string_view>

#include "htamp/collision/robot_geometry.hpp"
#include "htamp/constraints/support_polygon.hpp"
#include "htamp/core/pose.hpp"
#include "htamp/core/types.hpp"
#include "htamp/humanoid/concepts.hpp"
#include "htamp/ik/analytic_limb_ik.hpp"
#include "htamp/ik/limb/spherical_arm.hpp"
#include "htamp/ik/limb/spherical_leg.hpp"
#include "htamp/ik/seed_store.hpp"
#include "htamp/ik/stance_check.hpp"
#include "htamp/ik/whole_body_ik.hpp"
#include "htamp/kinematics/model.hpp"
#include "htamp/walking/concepts.hpp"

namespace htamp::humanoid {

template <ik::analytic_limb_ik Leg, ik::analytic_limb_ik Arm>
class RobotRef {
 public:
  using LegIk = Leg;
  using ArmIk = Arm;

  /// Refers to `robot`, which must outlive this and every copy of it.
  template <humanoid_robot R>
    requires std::same_as<typename R::LegIk, Leg> && std::same_as<typename R::ArmIk, Arm>
  explicit RobotRef(const R& robot)
      : model(robot.model),
        limbs(robot.limbs),
        geometry(robot.geometry),
        walk_ready_q(robot.walk_ready_q),
        seeds(robot.seeds),
        pelvis(robot.pelvis),
        robot_(&robot),
        ops_(&ops_of<R>) {}

  // --- data of walking::walking_robot and humanoid_robot, by reference into the robot ---
  const kin::Model& model;
  const ik::HumanoidLimbs<Leg, Arm>& limbs;
  const collision::RobotGeometry& geometry;
  const VectorX& walk_ready_q;
  const ik::SeedStore& seeds;
  Index pelvis;

  // --- their functions, forwarded to the robot ---
  std::string_view name() const { return ops_->name(robot_); }
  Index sole_frame(Side s) const { return ops_->sole_frame(robot_, s); }
  constraints::SoleRectangle sole_rectangle(Side s) const { return ops_->sole_rectangle(robot_, s); }
  walking::FootstepParams footstep_params() const { return ops_->footstep_params(robot_); }
  Index palm(Side s) const { return ops_->palm(robot_, s); }
  std::string_view palm_name(Side s) const { return ops_->palm_name(robot_, s); }
  GraspRegions box_grasp_regions(const Vector3& size) const { return ops_->box_grasp_regions(robot_, size); }
  HandLayout hand_layout(Side s) const { return ops_->hand_layout(robot_, s); }
  Isometry3 press_pose(const Vector3& point, double yaw) const { return ops_->press_pose(robot_, point, yaw); }
  ik::StanceConstraints fixed_feet(const Pose2& base) const { return ops_->fixed_feet(robot_, base); }
  ik::StanceConstraints free_feet() const { return ops_->free_feet(robot_); }
  Pose2 stance_of(kin::Data& d, const VectorX& q) const { return ops_->stance_of(robot_, d, q); }
  VectorX walk_ready_at(const Pose2& base) const { return ops_->walk_ready_at(robot_, base); }
  double walking_height() const { return ops_->walking_height(robot_); }

 private:
  struct Ops {
    std::string_view (*name)(const void*);
    Index (*sole_frame)(const void*, Side);
    constraints::SoleRectangle (*sole_rectangle)(const void*, Side);
    walking::FootstepParams (*footstep_params)(const void*);
    Index (*palm)(const void*, Side);
    std::string_view (*palm_name)(const void*, Side);
    GraspRegions (*box_grasp_regions)(const void*, const Vector3&);
    HandLayout (*hand_layout)(const void*, Side);
    Isometry3 (*press_pose)(const void*, const Vector3&, double);
    ik::StanceConstraints (*fixed_feet)(const void*, const Pose2&);
    ik::StanceConstraints (*free_feet)(const void*);
    Pose2 (*stance_of)(const void*, kin::Data&, const VectorX&);
    VectorX (*walk_ready_at)(const void*, const Pose2&);
    double (*walking_height)(const void*);
  };

  template <class R>
  static const R& as(const void* p) { return *static_cast<const R*>(p); }

  template <class R>
  static constexpr Ops ops_of{
      [](const void* r) -> std::string_view { return as<R>(r).name(); },
      [](const void* r, Side s) -> Index { return as<R>(r).sole_frame(s); },
      [](const void* r, Side s) -> constraints::SoleRectangle { return as<R>(r).sole_rectangle(s); },
      [](const void* r) -> walking::FootstepParams { return as<R>(r).footstep_params(); },
      [](const void* r, Side s) -> Index { return as<R>(r).palm(s); },
      [](const void* r, Side s) -> std::string_view { return as<R>(r).palm_name(s); },
      [](const void* r, const Vector3& size) -> GraspRegions { return as<R>(r).box_grasp_regions(size); },
      [](const void* r, Side s) -> HandLayout { return as<R>(r).hand_layout(s); },
      [](const void* r, const Vector3& p, double yaw) -> Isometry3 { return as<R>(r).press_pose(p, yaw); },
      [](const void* r, const Pose2& base) -> ik::StanceConstraints { return as<R>(r).fixed_feet(base); },
      [](const void* r) -> ik::StanceConstraints { return as<R>(r).free_feet(); },
      [](const void* r, kin::Data& d, const VectorX& q) -> Pose2 { return as<R>(r).stance_of(d, q); },
      [](const void* r, const Pose2& base) -> VectorX { return as<R>(r).walk_ready_at(base); },
      [](const void* r) -> double { return as<R>(r).walking_height(); },
  };

  const void* robot_;
  const Ops* ops_;
};

/// Both bundled robots' limb solvers: the RobotRef the project's programs plan with.
using SphericalRobotRef = RobotRef<ik::SphericalLegIk, ik::SphericalArmIk>;
static_assert(walking::walking_robot<SphericalRobotRef>);
static_assert(humanoid_robot<SphericalRobotRef>);

}  // namespace htamp::humanoid
