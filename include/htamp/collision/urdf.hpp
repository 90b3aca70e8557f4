#pragma once
// Robot link geometry from a URDF's <collision> elements (urdfdom), mapped onto a kin::Model's frames
// by link name (every URDF link is a frame of its name there), with the default allowed pairs of
// collision/robot_geometry.hpp. Part of the htamp::urdf component.

#include <urdf_parser/urdf_parser.h>

#include <functional>
#include <string>
#include <vector>

#include "htamp/collision/link_geometry.hpp"
#include "htamp/collision/robot_geometry.hpp"
#include "htamp/collision/shapes.hpp"
#include "htamp/config.hpp"
#include "htamp/kinematics/model.hpp"

namespace htamp::collision {

/// The shape that stands for a mesh of the URDF (given the <mesh filename="...">), e.g. the convex
/// hull a robot ships for it. A URDF's meshes are skipped without one.
using MeshShapes = std::function<Shape(const std::string& filename)>;

/// Shapes of every <collision> of every link: boxes, cylinders and spheres, and meshes as
/// `meshes` gives them; each on the frame `frame_of(link_name)` (a callable string -> Index), placed
/// by its <origin>. Meshes without `meshes` are skipped and their link names appended to `skipped`
/// when given. Adjacent URDF links (parent and child of one joint) are allowed to touch.
template <class FrameOf>
RobotGeometry robot_geometry_from_urdf(const urdf::ModelInterface& urdf, FrameOf&& frame_of,
                                       std::vector<std::string>* skipped = nullptr,
                                       const MeshShapes& meshes = {}) {
  RobotGeometry g;
  for (const auto& [name, link] : urdf.links_) {
    if (!link) continue;
    int k = 0;
    for (const urdf::CollisionSharedPtr& c : link->collision_array) {
      if (!c || !c->geometry) continue;
      Shape shape;
      switch (c->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& b = static_cast<const urdf::Box&>(*c->geometry);
          shape = Box{Vector3(b.dim.x, b.dim.y, b.dim.z)};
          break;
        }
        case urdf::Geometry::SPHERE:
          shape = Sphere{static_cast<const urdf::Sphere&>(*c->geometry).radius};
          break;
        case urdf::Geometry::CYLINDER: {
          const auto& y = static_cast<const urdf::Cylinder&>(*c->geometry);
          shape = Cylinder{y.radius, y.length};
          break;
        }
        case urdf::Geometry::MESH:
          if (meshes) {
            shape = meshes(static_cast<const urdf::Mesh&>(*c->geometry).filename);
            break;
          }
          [[fallthrough]];
        default:
          if (skipped) skipped->push_back(name);
          continue;
      }
      HTAMP_CHECK(is_valid(shape), "robot_geometry_from_urdf: link '" + name +
                                       "' has a collision shape with a size <= 0");
      const urdf::Pose& o = c->origin;
      Isometry3 T = Isometry3::Identity();
      T.linear() = Quaternion(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z)
                       .normalized().toRotationMatrix();
      T.translation() = Vector3(o.position.x, o.position.y, o.position.z);
      g.links.push_back({static_cast<Index>(frame_of(name)), shape, T,
                         k == 0 ? name : name + "#" + std::to_string(k)});
      ++k;
    }
  }
  for (const auto& [jname, joint] : urdf.joints_)
    if (joint) g.allowed.allow(frame_of(joint->parent_link_name), frame_of(joint->child_link_name));
  return g;
}

/// Reads `urdf_path` and builds the link geometry on `model`'s frames (link names), with links
/// adjacent in the URDF and in the kinematic tree allowed to touch; meshes as `meshes` gives them.
/// Throws htamp::Error when the file cannot be read or parsed, or a link with geometry has no
/// frame in `model`.
HTAMP_DECL RobotGeometry load_robot_geometry(const std::string& urdf_path, const kin::Model& model,
                                             std::vector<std::string>* skipped = nullptr,
                                             const MeshShapes& meshes = {});

}  // namespace htamp::collision

#if HTAMP_HEADER_ONLY
#include "htamp/collision/urdf.ipp"
#endif
