// The walking swept volume derived from the DRC-HUBO model.
#include <catch2/catch.hpp>

#include "htamp/backends/primitive/backend.hpp"
#include "htamp/collision/robot_geometry.hpp"
#include "htamp/collision/urdf.hpp"
#include "htamp/robots/drchubo/robot.hpp"
#include "htamp/walking/walking_volume.hpp"
#include "support/drchubo.hpp"

using namespace htamp;
using namespace htamp::walking;

TEST_CASE("the walking volume covers the walk-ready body and the gait's reach", "[walking][volume]") {
  const kin::Model model = drchubo::load_model();
  const collision::RobotGeometry g = collision::load_robot_geometry(drchubo::urdf_path(), model);
  const VectorX q = drchubo::walk_ready(model);
  // Step length 0.15 m (the DRC-HUBO's): no fore-aft sway is needed, the depth is the walk-ready
  // hands and back plus the margin. docs/walking.md states the figures.
  WalkingVolumeSource p{model.frame_id(drchubo::left_sole_frame), model.frame_id(drchubo::right_sole_frame),
                        model.frame_id(drchubo::pelvis_frame), drchubo::footstep_params()};
  p.steps.max_forward = 0.15;
  const WalkingVolume v = derive_walking_volume(model, q, g, p);
  const Vector3 size = v.body.box.size;
  INFO("volume " << size.transpose() << " centre " << v.body.base_T_shape.translation().transpose());
  CHECK(size.y() > size.x());  // wider than deep
  CHECK(size.x() == Approx(0.613).margin(0.01));
  CHECK(size.y() == Approx(0.842).margin(0.01));
  CHECK(size.z() == Approx(1.400).margin(0.01));
  CHECK(v.body.base_T_shape.translation().x() == Approx(0.110).margin(0.01));
  const double bottom = v.body.base_T_shape.translation().z() - 0.5 * size.z();
  CHECK(bottom <= 0.0);  // from the floor (or the sole boxes' bottom) up
  CHECK(bottom > -0.005);

  // Every link shape at walk-ready, placed about the base, lies inside the box.
  kin::Data data(model);
  kin::forward_kinematics(model, data, q);
  const Isometry3 world_T_box = WalkingVolume::world_T(Pose2{}, v.body);
  for (const collision::LinkGeometry& l : g.links) {
    const auto placed = collision::place(l.shape, data.world_T_frame[static_cast<std::size_t>(l.frame)] * l.frame_T_shape);
    const Vector3 lo = world_T_box.inverse() * placed.aabb.lo, hi = world_T_box.inverse() * placed.aabb.hi;
    INFO(l.name);
    CHECK((lo.array().abs() <= 0.5 * size.array() + 1e-6).all());
    CHECK((hi.array().abs() <= 0.5 * size.array() + 1e-6).all());
  }
  // The gait's parts: sway and step reach are positive and the swept extents contain walk-ready.
  const WalkingVolumeDerivation& d = v.derivation;
  CHECK(d.lateral_sway > 0);
  CHECK(d.upper_mass_fraction > 0.3);
  CHECK(d.upper_mass_fraction < 1.0);
  CHECK(d.foot_forward == Approx(0.5 * p.steps.max_forward));
  CHECK((d.swept_legs.lo.array() <= d.walk_ready_legs.lo.array()).all());
  CHECK((d.swept_legs.hi.array() >= d.walk_ready_legs.hi.array()).all());
  // Longer steps (0.25 m) need fore-aft sway and a deeper volume: it follows the step limits.
  WalkingVolumeSource longer = p;
  longer.steps.max_forward = 0.25;
  const WalkingVolume vl = derive_walking_volume(model, q, g, longer);
  CHECK(vl.body.box.size.x() == Approx(0.754).margin(0.01));
  CHECK(vl.body.box.size.y() == Approx(0.842).margin(0.01));
  CHECK(vl.derivation.forward_sway > 0.03);
}

// The volume the planner walks in: HumanoidGeometry derives it with derive_walking_volume(robot),
// from the robot's own walk-ready posture (not the bench stance above) and step limits.
TEST_CASE("the planner's walking volume covers the robot's walk-ready body, from the floor up", "[walking][volume]") {
  const drchubo::Robot& robot = test::drchubo_robot();
  const WalkingVolume v = derive_walking_volume(robot);
  const Vector3 size = v.body.box.size;
  INFO("volume " << size.transpose() << " centre " << v.body.base_T_shape.translation().transpose());
  const double bottom = v.body.base_T_shape.translation().z() - 0.5 * size.z();
  CHECK(bottom <= 0.0);
  CHECK(bottom > -0.005);
  CHECK(size.y() > size.x());  // wider than deep
  // walk_ready_q stands with its walking base at the origin: every link shape lies in the box.
  kin::Data data(robot.model);
  kin::forward_kinematics(robot.model, data, robot.walk_ready_q);
  const Isometry3 box_T_world = WalkingVolume::world_T(Pose2{}, v.body).inverse();
  for (const collision::LinkGeometry& l : robot.geometry.links) {
    const auto placed = collision::place(l.shape, data.world_T_frame[static_cast<std::size_t>(l.frame)] * l.frame_T_shape);
    const Vector3 lo = box_T_world * placed.aabb.lo, hi = box_T_world * placed.aabb.hi;
    INFO(l.name);
    CHECK((lo.array().abs() <= 0.5 * size.array() + 1e-6).all());
    CHECK((hi.array().abs() <= 0.5 * size.array() + 1e-6).all());
  }
  // Its steps are the robot's: the gait's forward reach is half the robot's longest step.
  CHECK(v.derivation.foot_forward == Approx(0.5 * robot.footstep_params().max_forward));
}

TEST_CASE("holding adds the held object's box", "[walking][volume]") {
  const WalkingVolume v = derive_walking_volume(drchubo::Robot{});
  CHECK_FALSE(v.held);
  Isometry3 base_T_obj = Isometry3::Identity();
  base_T_obj.translation() = Vector3(0.55, 0.0, 0.9);
  const WalkingVolume h = with_held_object(v, base_T_obj, collision::Box{Vector3(0.1, 0.1, 0.2)});
  REQUIRE(h.held);
  CHECK(h.held->box.size.x() > 0.1);
  CHECK(h.planar_radius() > v.planar_radius());
  CHECK_FALSE(without_held_object(h).held);
}
