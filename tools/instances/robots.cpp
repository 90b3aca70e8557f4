// The bundled robots' loading (robots::load_robot), compiled once: a robot's constructor builds its
// kinematic model and link geometry and generates its grasp seeds with Algorithm 1.
#include "robots.hpp"

namespace htamp::instances {

std::unique_ptr<const robots::AnyRobot> load_robot(const std::string& model, const std::string& model_path) {
  return robots::load_robot(model, model_path);
}

}  // namespace htamp::instances
