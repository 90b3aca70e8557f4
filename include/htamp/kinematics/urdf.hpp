#pragma once
// URDF loading through urdfdom into a kin::Model.
//
// Mapping: revolute -> Revolute; continuous -> Revolute limited to [-pi, pi] (htamp has no wrapping
// joints); prismatic -> Prismatic; fixed -> merged into the parent body, its child link kept as a frame.
// Every link becomes a frame named after the link. Mimic tags are ignored (the joint stays independent).
// Joint ids (and so the q layout) follow a depth-first walk from the root link, children in
// urdfdom's order (alphabetical by joint name).
// Rejected with kin::UrdfError: a missing/unreadable file, malformed XML or URDF, planar or floating
// joints, kinematic loops (a link with two parent joints, links not connected to the root), a
// moving joint with a zero axis, lower > upper. A moving link without <inertial> is fine (massless).

#include <string>

#include "htamp/config.hpp"
#include "htamp/core/types.hpp"
#include "htamp/kinematics/model.hpp"

namespace htamp::kin {

/// A URDF that cannot be loaded. The message starts with the file name and says what is wrong.
class UrdfError : public htamp::Error {
 public:
  using htamp::Error::Error;
};

/// Loads a URDF file into a Model whose root joint is floating (q starts with the 7-vector base pose)
/// or fixed (the root link is the world). Throws kin::UrdfError naming the file and the problem.
HTAMP_DECL Model load_urdf(const std::string& path, RootJoint root = RootJoint::Floating);

}  // namespace htamp::kin

#if HTAMP_HEADER_ONLY
#include "htamp/kinematics/urdf.ipp"
#endif
