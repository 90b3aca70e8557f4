#pragma once
// The default allowed-collision set of a robot's link geometry. Reading the geometry from a URDF's
// <collision> elements is collision/urdf.hpp (urdfdom, the htamp::urdf component).
//
// Default allowed pairs: frames whose bodies are the same or joined by one moving joint (this
// covers URDF-adjacent links, also across fixed joints, which kin merges into one body).
// Pairs that overlap in a reference configuration are NOT allowed by default: that would hide
// real collisions of those pairs everywhere else. Call allow_pairs_colliding_at() with a pose the
// robot is known to be free in (coarse link boxes may touch at joint housings) when the
// geometry is too coarse for that pose; docs/collision.md says more.

#include <algorithm>
#include <span>
#include <string>
#include <vector>

#include "htamp/collision/exact.hpp"
#include "htamp/collision/link_geometry.hpp"
#include "htamp/collision/placed_shape.hpp"
#include "htamp/config.hpp"
#include "htamp/kinematics/model.hpp"

namespace htamp::collision {

/// Allows every pair of the geometry's frames whose bodies (kin joints) are equal, parent and
/// child, or turn about one point: a body and the bodies below it through joints placed at the
/// same point as the first (a spherical hip, shoulder or wrist: pelvis and thigh are neighbours).
inline void allow_adjacent_bodies(RobotGeometry& g, const kin::Model& model) {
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

/// Allows every pair of frames whose shapes intersect at the placement `world_T_frame` (exact
/// tests; cylinders as their enclosing capsules). Returns how many pairs it added.
inline std::size_t allow_pairs_colliding_at(RobotGeometry& g,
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
