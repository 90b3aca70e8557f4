#pragma once
// The definitions of collision/robot_geometry.hpp's HTAMP_DECL functions (config.hpp: inline
// through the
// header, or compiled once by src/robots.cpp).
#include "htamp/collision/robot_geometry.hpp"

namespace htamp::collision {

HTAMP_DECL void allow_adjacent_bodies(RobotGeometry& g, const kin::Model& model) {
  std::vector<Index> frames;
  for (const LinkGeometry& l : g.links)
    if (std::find(frames.begin(), frames.end(), l.frame) == frames.end()) frames.push_back(l.frame);
  // True when `ancestor` is the parent of `child`, or is reached from it through joints that sit
  // at their parent's joint origin.
  const auto neighbours = [&model](kin::JointId child, kin::JointId ancestor) {
    for (kin::JointId k = child;;) {
      const kin::JointId p = model.joint(k).parent;
      if (p == ancestor) return true;
      if (p <= 0 || model.joint(k).parent_T_joint.translation().norm() > 1e-9) return false;
      k = p;
    }
  };
  for (std::size_t i = 0; i < frames.size(); ++i)
    for (std::size_t j = i + 1; j < frames.size(); ++j) {
      const kin::JointId a = model.frame(frames[i]).parent, b = model.frame(frames[j]).parent;
      if (a == b || neighbours(a, b) || neighbours(b, a)) g.allowed.allow(frames[i], frames[j]);
    }
}

HTAMP_DECL std::size_t allow_pairs_colliding_at(RobotGeometry& g,
                                                std::span<const Isometry3> world_T_frame) {
  std::vector<PlacedShape> placed;
  placed.reserve(g.links.size());
  for (const LinkGeometry& l : g.links) {
    HTAMP_CHECK(l.frame >= 0 && static_cast<std::size_t>(l.frame) < world_T_frame.size(),
                "allow_pairs_colliding_at: world_T_frame does not cover frame of '" + l.name + "'");
    placed.push_back(place(l.shape, world_T_frame[static_cast<std::size_t>(l.frame)] * l.frame_T_shape));
  }
  std::size_t added = 0;
  for (std::size_t i = 0; i < placed.size(); ++i)
    for (std::size_t j = i + 1; j < placed.size(); ++j) {
      const Index a = g.links[i].frame, b = g.links[j].frame;
      if (g.allowed.allowed(a, b)) continue;
      if (overlaps(placed[i].aabb, placed[j].aabb) && exact::intersect(placed[i], placed[j])) {
        g.allowed.allow(a, b);
        ++added;
      }
    }
  return added;
}

}  // namespace htamp::collision
