// The bundled robots' loading and what the tools read of a loaded robot (programs.hpp), compiled
// once: a robot's constructor builds its kinematic model and link geometry and generates its grasp
// seeds with Algorithm 1.
#include "htamp/io/seeds.hpp"
#include "htamp/robots/bundled.hpp"
#include "programs.hpp"
#include "viewer_robot.hpp"

namespace htamp::instances {

RobotHandle load_robot(const std::string& model, const std::string& model_path) {
  RobotHandle h{robots::load_robot(model, model_path)};
  h.drchubo = std::get_if<drchubo::Robot>(h.robot.get());
  h.jvrc1 = std::get_if<jvrc1::Robot>(h.robot.get());
  return h;
}

std::string_view palm_name(const RobotHandle& robot, Side s) {
  return robots::visit(*robot.robot, [s](const auto& r) { return r.palm_name(s); });
}

const ik::SeedStore& seeds(const RobotHandle& robot) {
  return robots::visit(*robot.robot, [](const auto& r) -> const ik::SeedStore& { return r.seeds; });
}

std::string seeds_json(const ik::SeedStore& seeds) { return io::seeds_to_json(seeds); }

std::shared_ptr<const ik::SeedStore> load_seeds_for(const RobotHandle& robot, const std::string& path,
                                                     std::string_view hand) {
  auto seeds = io::load_seeds(path);
  robots::visit(*robot.robot, [&](const auto& r) { io::check_seeds_against(seeds, r.model, path, hand); });
  return std::make_shared<const ik::SeedStore>(std::move(seeds));
}

const drchubo::Robot& bundled_drchubo() {
  static const drchubo::Robot robot;
  return robot;
}

const jvrc1::Robot& bundled_jvrc1() {
  static const jvrc1::Robot robot;
  return robot;
}

io::ViewerRobot viewer_robot(const RobotHandle& robot) {
  return robots::visit(*robot.robot, [](const auto& r) { return tools::viewer_robot_of(r); });
}

}  // namespace htamp::instances
