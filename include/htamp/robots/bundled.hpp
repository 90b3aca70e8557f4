#pragma once
// The bundled robots by name: what a program does with a scenario's robot.model. A bundled name
// gives that robot; a URDF path gives a variant of a bundled robot (its own limits, inertias, link
// geometry, limb lengths), checked for the structure the robot's planners name. The planners
// themselves know no robot: a program visits the loaded one with a generic lambda.

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <variant>

#include "htamp/kinematics/urdf.hpp"
#include "htamp/robots/any_robot.hpp"
#include "htamp/robots/drchubo/robot.hpp"
#include "htamp/robots/jvrc1/robot.hpp"

namespace htamp::robots {

/// Loads a scenario's robot: `model` is robot.model as written, `model_path` the path it names
/// resolved against the scenario's folder ("" for a bundled name); a URDF with the JVRC-1's joints is
/// read as a JVRC-1, any other as a DRC-HUBO. Throws kin::UrdfError (a URDF
/// that is not a variant of a bundled robot, naming the file and what does not fit) or
/// htamp::Error (an unknown name, listing the bundled ones).
inline std::unique_ptr<const AnyRobot> load_robot(const std::string& model, const std::string& model_path) {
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

/// Calls f(robot) with the loaded robot as its own type.
template <class F>
decltype(auto) visit(const AnyRobot& robot, F&& f) {
  return std::visit(std::forward<F>(f), robot);
}

}  // namespace htamp::robots
