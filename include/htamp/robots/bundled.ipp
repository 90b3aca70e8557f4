#pragma once
// The definitions of robots/bundled.hpp's HTAMP_DECL functions (config.hpp: inline through the
// header, or compiled once by src/robots.cpp).
#include "htamp/robots/bundled.hpp"

namespace htamp::robots {

HTAMP_DECL std::unique_ptr<const AnyRobot> load_robot(const std::string& model, const std::string& model_path) {
  if (!model_path.empty()) {
    // A variant of whichever bundled robot its joints name.
    if (kin::load_urdf(model_path).has_joint(jvrc1::right_leg_joints[0]))
      return std::make_unique<const AnyRobot>(std::in_place_type<jvrc1::Robot>, model_path);
    return std::make_unique<const AnyRobot>(std::in_place_type<drchubo::Robot>, model_path);
  }
  if (model == "drchubo") return std::make_unique<const AnyRobot>(std::in_place_type<drchubo::Robot>);
  if (model == "jvrc1") return std::make_unique<const AnyRobot>(std::in_place_type<jvrc1::Robot>);
  std::string names;
  for (const std::string_view n : bundled_names) names += (names.empty() ? "\"" : ", \"") + std::string(n) + "\"";
  throw Error("no bundled robot is named \"" + model + "\" (bundled: " + names + "; or the path of a URDF file)");
}

}  // namespace htamp::robots
