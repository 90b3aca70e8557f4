#pragma once
// The loading of a bundled robot, compiled once (robots.cpp): a robot's constructor builds its
// kinematic model and link geometry and generates its grasp seeds with Algorithm 1, which is more
// code than a program's own units should compile each.

#include <memory>
#include <string>

#include "htamp/robots/bundled.hpp"

namespace htamp::instances {

/// robots::load_robot (same arguments, same errors), compiled once in robots.cpp.
std::unique_ptr<const robots::AnyRobot> load_robot(const std::string& model, const std::string& model_path);

}  // namespace htamp::instances
