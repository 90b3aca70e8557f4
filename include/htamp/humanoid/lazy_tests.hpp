#pragma once
// The lazy collision tests of the humanoid domain (section III): "o_i in collision-free-poses(tau)"
// asked of a sampled motion only when the search needs it, against the probe world where just the
// one object asked about is enabled. The task layer caches each answer, so a motion's forward
// kinematics is run again once per object pose asked about, and only up to the first contact.

#include <algorithm>
#include <optional>
#include <span>

#include "htamp/collision/concepts.hpp"
#include "htamp/humanoid/records.hpp"
#include "htamp/humanoid/world.hpp"
#include "htamp/io/scenario.hpp"
#include "htamp/kinematics/algorithms.hpp"

namespace htamp::humanoid {

/// Whether `object` might touch motion m at all: some table top it may rest on is within m's
/// reach sphere (objects only ever rest on tables).
inline bool may_touch(const io::Scenario& sc, const Manipulation& m, std::size_t object) {
  const io::ObjectSpec& o = sc.objects[object];
  const double r = m.reach_radius + 0.5 * o.size.norm();
  for (const io::TableSpec& t : sc.tables) {
    const Vector3 c = m.reach_center;
    const Pose2 local = t.pose.inverse() * Pose2{c.x(), c.y(), 0};
    const double dx = std::max(0.0, std::abs(local.x) - 0.5 * t.size.x());
    const double dy = std::max(0.0, std::abs(local.y) - 0.5 * t.size.y());
    const double dz = std::max(0.0, t.size.z() - c.z());
    if (dx * dx + dy * dy + dz * dz <= r * r) return true;
  }
  return false;
}

/// o_i in collision-free-poses(m): object p.object resting at p touches neither the robot's links
/// nor the held object (`held`, when m holds one) anywhere along m's trajectory, nor (for a place)
/// the placed object.
template <collision::collision_backend Backend>
bool object_clear_of(const io::Scenario& sc, ScenarioWorld<Backend>& world, const Records& rec, const Manipulation& m,
                     const ObjectPose& p, const std::optional<collision::HeldObject>& held, const kin::Model& model,
                     kin::Data& data) {
  const io::ObjectSpec& o = sc.objects[p.object];
  if (m.type == Manipulation::Type::Place) {
    const ObjectPose& placed = rec.poses[m.pose];
    const io::ObjectSpec& po = sc.objects[placed.object];
    if (io::overlaps(io::footprint(o.size, planar_of(p.world_T_object)),
                     io::footprint(po.size, planar_of(placed.world_T_object)), -0.005))
      return false;
  }
  if ((p.world_T_object.translation() - m.reach_center).norm() > m.reach_radius + 0.5 * o.size.norm()) return true;
  Backend& probe = world.probe;
  const collision::ObjectId id = world.probe_objects[p.object];
  probe.set_object_pose(id, p.world_T_object);
  probe.set_object_enabled(id, true);
  if (held) probe.attach_object(*held);
  bool hit = false;
  const std::span<const Isometry3> frames(data.world_T_frame);
  for (const VectorX& q : m.trajectory) {
    kin::forward_kinematics(model, data, q);
    if (probe.robot_hits_world(frames) || (held && probe.held_hits_world(frames))) {
      hit = true;
      break;
    }
  }
  if (held) probe.detach_object();
  probe.set_object_enabled(id, false);
  return !hit;
}

}  // namespace htamp::humanoid
