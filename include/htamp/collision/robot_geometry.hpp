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
HTAMP_DECL void allow_adjacent_bodies(RobotGeometry& g, const kin::Model& model);

/// Allows every pair of frames whose shapes intersect at the placement `world_T_frame` (exact
/// tests; cylinders as their enclosing capsules). Returns how many pairs it added.
HTAMP_DECL std::size_t allow_pairs_colliding_at(RobotGeometry& g,
                                                std::span<const Isometry3> world_T_frame);

}  // namespace htamp::collision

#if HTAMP_HEADER_ONLY
#include "htamp/collision/robot_geometry.ipp"
#endif
