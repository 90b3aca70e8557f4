#pragma once
// The definitions of collision/urdf.hpp's HTAMP_DECL functions (config.hpp: inline through the
// header, or compiled once by src/robots.cpp).
#include "htamp/collision/urdf.hpp"

#include <fstream>
#include <sstream>

namespace htamp::collision {

HTAMP_DECL RobotGeometry load_robot_geometry(const std::string& urdf_path, const kin::Model& model,
                                             std::vector<std::string>* skipped, const MeshShapes& meshes) {
  std::ifstream in(urdf_path, std::ios::binary);
  HTAMP_CHECK(static_cast<bool>(in), "load_robot_geometry: cannot open '" + urdf_path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(ss.str());
  HTAMP_CHECK(urdf != nullptr, "load_robot_geometry: '" + urdf_path + "' is not a valid URDF");
  RobotGeometry g = robot_geometry_from_urdf(
      *urdf, [&model](const std::string& link) { return model.frame_id(link); }, skipped, meshes);
  allow_adjacent_bodies(g, model);
  return g;
}

}  // namespace htamp::collision
