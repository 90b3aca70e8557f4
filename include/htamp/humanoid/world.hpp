#pragma once
// The world of a scenario in a collision backend, as the humanoid samplers test against it: the
// fixed world (room walls, obstacles, tables, force fields nothing can switch off), the fixed world
// with every switchable field, and a probe world whose objects and fields start disabled so that a
// lazy test enables just the one it asks about. Built once per planner; never shared between them.

#include <algorithm>
#include <string>
#include <vector>

#include "htamp/collision/concepts.hpp"
#include "htamp/collision/robot_geometry.hpp"
#include "htamp/collision/shapes.hpp"
#include "htamp/core/pose.hpp"
#include "htamp/io/scenario.hpp"
#include "htamp/walking/footsteps.hpp"

namespace htamp::humanoid {

template <collision::collision_backend Backend>
class ScenarioWorld {
 public:
  /// `prototype` carries the backend's own parameters (e.g. FCL's pair policy) to all three worlds.
  ScenarioWorld(const io::Scenario& scenario, const collision::RobotGeometry& robot, const Backend& prototype)
      : sc_(&scenario), statics(prototype), with_fields(prototype), probe(prototype) {
    // Walls: the room's edges, 0.2 m thick, outside it.
    const double t = 0.2, h = 2.0;
    const Vector2 lo = scenario.room.min, hi = scenario.room.max;
    const Vector2 mid = 0.5 * (lo + hi), ext = hi - lo;
    const auto wall = [&](const char* name, double cx, double cy, double sx, double sy) {
      Isometry3 T = Isometry3::Identity();
      T.translation() = Vector3(cx, cy, h / 2);
      statics.add_object(name, collision::Box{Vector3(sx, sy, h)}, T);
    };
    // Names no scenario part can take (a scenario may well call its own box "wall_west").
    wall("htamp.room.west", lo.x() - t / 2, mid.y(), t, ext.y() + 2 * t);
    wall("htamp.room.east", hi.x() + t / 2, mid.y(), t, ext.y() + 2 * t);
    wall("htamp.room.south", mid.x(), lo.y() - t / 2, ext.x() + 2 * t, t);
    wall("htamp.room.north", mid.x(), hi.y() + t / 2, ext.x() + 2 * t, t);
    const auto box = [](const io::BoxSpec& b) { return b.pose.to_isometry(0.5 * b.size.z()); };
    for (const auto& o : scenario.obstacles) statics.add_object(o.name, collision::Box{o.size}, box(o));
    for (const auto& tb : scenario.tables) statics.add_object(tb.name, collision::Box{tb.size}, box(tb));
    // A field that no button switches and that starts on stays on: a wall like the others, so
    // that no route through it is ever sampled on a condition nothing can make true.
    for (const auto& f : scenario.force_fields)
      if (f.enabled && !switched_by_some_button(f.name))
        statics.add_object("htamp.permanent." + f.name, collision::Box{f.size}, f.pose.to_isometry(0.5 * f.size.z()));
    statics.set_robot_geometry(robot);
    with_fields = statics;
    for (const auto& f : scenario.force_fields)
      field_ids.push_back(with_fields.add_object(f.name, collision::Box{f.size}, f.pose.to_isometry(0.5 * f.size.z())));
    probe.set_robot_geometry(robot);
    for (const auto& o : scenario.objects) {
      const auto id = probe.add_object(o.name, collision::Box{o.size}, Isometry3::Identity());
      probe.set_object_enabled(id, false);
      probe_objects.push_back(id);
    }
    for (const auto& f : scenario.force_fields) {
      const auto id = probe.add_object(f.name, collision::Box{f.size}, f.pose.to_isometry(0.5 * f.size.z()));
      probe.set_object_enabled(id, false);
      probe_fields.push_back(id);
    }
  }
  ScenarioWorld(const ScenarioWorld&) = delete;  // route planners keep pointers to the worlds
  ScenarioWorld& operator=(const ScenarioWorld&) = delete;

  /// Whether some button's press or release switches the field.
  bool switched_by_some_button(const std::string& field) const {
    for (const auto& w : sc_->wiring)
      for (const io::WiringEffect* e : {&w.press_down, &w.press_release})
        for (const auto* names : {&e->enable, &e->disable})
          if (std::find(names->begin(), names->end(), field) != names->end()) return true;
    return false;
  }

  /// A sole rectangle at `sole` is inside the room and clear of obstacles, tables and the fields
  /// that are on.
  bool footprint_clear(const walking::FootstepParams& steps, walking::Foot foot, const Pose2& sole,
                       const std::vector<bool>& fields_on) const {
    const walking::SoleBox sb = walking::sole_box(steps, foot);
    const Pose2 c = walking::sole_box_pose(steps, foot, sole);
    for (const double sx : {-1.0, 1.0})
      for (const double sy : {-1.0, 1.0}) {
        const Pose2 corner = c * Pose2{sx * sb.hx, sy * sb.hy, 0};
        if (corner.x < sc_->room.min.x() || corner.x > sc_->room.max.x() || corner.y < sc_->room.min.y() ||
            corner.y > sc_->room.max.y())
          return false;
      }
    std::vector<collision::ObjectId> ignore;
    for (std::size_t m = 0; m < field_ids.size(); ++m)
      if (!fields_on[m]) ignore.push_back(field_ids[m]);
    return !with_fields.shape_hits_world(collision::Box{Vector3(2 * sb.hx, 2 * sb.hy, 0.02)}, c.to_isometry(0.011),
                                         ignore);
  }

 private:
  const io::Scenario* sc_;

 public:
  Backend statics;      ///< the fixed world (and, while a sampler holds it, the held object)
  Backend with_fields;  ///< the fixed world and every switchable field (deferred: one state's)
  Backend probe;        ///< one disabled box per object and per field; a lazy test enables one
  std::vector<collision::ObjectId> field_ids;      ///< the fields in `with_fields`, scenario order
  std::vector<collision::ObjectId> probe_objects;  ///< the objects in `probe`, scenario order
  std::vector<collision::ObjectId> probe_fields;   ///< the fields in `probe`, scenario order
};

}  // namespace htamp::humanoid
