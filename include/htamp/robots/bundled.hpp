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

#include "htamp/config.hpp"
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
HTAMP_DECL std::unique_ptr<const AnyRobot> load_robot(const std::string& model, const std::string& model_path);

/// Calls f(robot) with the loaded robot as its own type.
template <class F>
decltype(auto) visit(const AnyRobot& robot, F&& f) {
  return std::visit(std::forward<F>(f), robot);
}

}  // namespace htamp::robots

#if HTAMP_HEADER_ONLY
#include "htamp/robots/bundled.ipp"
#endif
