#pragma once
// The robot as the replay page (io/replay_html.hpp) sees it, for htamp-plan --html and htamp-view
// (through instances::viewer_robot, programs.hpp): viewer_robot() converts any kin::Model and its
// collision::RobotGeometry, viewer_robot_of() any humanoid_robot.

#include <memory>
#include <string>
#include <string_view>

#include "htamp/collision/robot_geometry.hpp"
#include "htamp/io/replay_html.hpp"
#include "htamp/io/scenario.hpp"
#include "htamp/kinematics/floating_base.hpp"
#include "htamp/kinematics/model.hpp"
#include "htamp/humanoid/concepts.hpp"
#include "htamp/humanoid/plan_export.hpp"

namespace htamp::tools {

using humanoid::pose_array;

/// The page's robot from a kinematic model and its collision shapes. `rest_q` is the walking
/// posture (a full configuration of `model`), `base_T_root` the root body relative to the walking
/// base, `left_hand` / `right_hand` the hands' frame names in `model`.
inline io::ViewerRobot viewer_robot(const kin::Model& model, const collision::RobotGeometry& geometry,
                                    const VectorX& rest_q, const Isometry3& base_T_root,
                                    std::string left_hand, std::string right_hand) {
  io::ViewerRobot r;
  r.name = model.name();
  for (const kin::Joint& j : model.joints()) {
    io::ViewerBody b;
    b.name = j.name;
    b.parent = static_cast<int>(j.parent);
    b.origin = pose_array(j.parent_T_joint);
    b.axis = {j.axis.x(), j.axis.y(), j.axis.z()};
    switch (j.type) {
      case kin::JointType::Floating: b.type = io::ViewerBody::Type::Floating; break;
      case kin::JointType::Fixed: b.type = io::ViewerBody::Type::Fixed; break;
      case kin::JointType::Revolute: b.type = io::ViewerBody::Type::Revolute; break;
      case kin::JointType::Prismatic: b.type = io::ViewerBody::Type::Prismatic; break;
    }
    if (j.nq == 1 && j.idx_q < rest_q.size()) b.rest = rest_q[j.idx_q];
    r.bodies.push_back(std::move(b));
  }
  for (const kin::Frame& f : model.frames())
    r.frames.push_back({f.name, static_cast<std::size_t>(f.parent), pose_array(f.joint_T_frame)});
  for (const collision::LinkGeometry& l : geometry.links) {
    const kin::Frame& f = model.frame(l.frame);
    io::ViewerShape s;
    s.body = static_cast<std::size_t>(f.parent);
    s.origin = pose_array(f.joint_T_frame * l.frame_T_shape);
    s.name = l.name;
    std::visit(
        [&s](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, collision::Box>) {
            s.kind = io::ViewerShape::Kind::Box;
            s.size = {x.size.x(), x.size.y(), x.size.z()};
          } else if constexpr (std::is_same_v<T, collision::Sphere>) {
            s.kind = io::ViewerShape::Kind::Sphere;
            s.size = {x.radius, 0, 0};
          } else if constexpr (std::is_same_v<T, collision::Capsule>) {
            s.kind = io::ViewerShape::Kind::Capsule;
            s.size = {x.radius, x.length, 0};
          } else if constexpr (std::is_same_v<T, collision::Cylinder>) {
            s.kind = io::ViewerShape::Kind::Cylinder;
            s.size = {x.radius, x.length, 0};
          } else {
            s.kind = io::ViewerShape::Kind::Hull;
            for (const Vector3& v : x.hull->vertices) s.vertices.push_back({v.x(), v.y(), v.z()});
            s.faces = x.hull->faces;
          }
        },
        l.shape);
    r.shapes.push_back(std::move(s));
  }
  r.base_T_root = pose_array(base_T_root);
  r.left_hand = std::move(left_hand);
  r.right_hand = std::move(right_hand);
  return r;
}

/// The page's robot of any humanoid: its model and link geometry in the walk-ready posture, the
/// root placed relative to the walking base as walk_ready_q has it (base at the origin).
template <humanoid::humanoid_robot R>
io::ViewerRobot viewer_robot_of(const R& robot) {
  const VectorX& q = robot.walk_ready_q;
  const Isometry3 base_T_root = kin::base_placement(q);
  return viewer_robot(robot.model, robot.geometry, q, base_T_root, std::string(robot.palm_name(Side::left)),
                      std::string(robot.palm_name(Side::right)));
}

}  // namespace htamp::tools
