// htamp-validate SCENARIO.json PLAN.json: the independent plan checker (docs/validate.md).
// Exit status: 0 valid, 1 invalid or not solved, 2 bad input (a file that fails to load).

#include <cstdio>
#include <exception>
#include <iostream>
#include <memory>
#include <string>

#include "htamp/humanoid/validation_report.hpp"
#include "htamp/io/error.hpp"
#include "htamp/io/plan_file.hpp"
#include "htamp/io/scenario_file.hpp"
#include "guarded_main.hpp"
#include "programs.hpp"

namespace {

constexpr const char* usage =
    "usage: htamp-validate SCENARIO.json PLAN.json\n"
    "Re-checks a htamp-plan/1 plan against its scenario with the full model of the robot the scenario's\n"
    "robot.model names (a bundled robot, or a variant of one read from a URDF), every collision pair\n"
    "through FCL's narrow phase.\n"
    "Exit status: 0 valid, 1 invalid or not solved, 2 bad input.\n";

int run(int argc, char** argv) {
  if (argc == 2 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help")) {
    std::cout << usage;
    return 0;
  }
  if (argc != 3) {
    std::cerr << usage;
    return 2;
  }
  const std::string scenario_path = argv[1], plan_path = argv[2];
  htamp::io::Scenario scenario;
  htamp::io::Plan plan;
  try {
    scenario = htamp::io::load_scenario(scenario_path);
    plan = htamp::io::load_plan(plan_path);
  } catch (const htamp::io::InputError& e) {
    std::cerr << "htamp-validate: " << e.what() << "\n";
    return 2;
  }
  for (const std::string& w : scenario.warnings) std::cerr << "warning: " << w << "\n";
  for (const std::string& w : plan.warnings) std::cerr << "warning: " << w << "\n";
  // A robot.model that does not load (an unknown name, a URDF that is not a variant of a bundled
  // robot) is bad input, not an invalid plan.
  htamp::instances::RobotHandle robot;
  try {
    robot = htamp::instances::load_robot(scenario.robot.model, scenario.robot.model_path);
  } catch (const std::exception& e) {
    std::cerr << "htamp-validate: " << scenario_path << ": robot.model: " << e.what() << "\n";
    return 2;
  }
  // The checker's own world, in FCL, with every pair through FCL's narrow phase (instances::validate).
  const htamp::humanoid::ValidationReport report = htamp::instances::validate(robot, scenario, plan);
  if (!report.solved) {
    std::cout << "plan not solved: " << report.reason << "\n";
    return 1;
  }
  for (const htamp::humanoid::Violation& v : report.violations) std::cout << v.describe() << "\n";
  std::cout << plan_path << ": " << report.summary() << "\n";
  return report.valid() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return htamp::tools::guarded_main("htamp-validate", [&] { return run(argc, argv); });
}
