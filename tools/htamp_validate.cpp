// htamp-validate SCENARIO.json PLAN.json: the independent plan checker (issue 7, docs/validate.md).
// Exit status: 0 valid, 1 invalid or not solved, 2 bad input (a file that fails to load).

#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include "htamp/humanoid/validate.hpp"
#include "htamp/io/error.hpp"
#include "htamp/io/plan.hpp"
#include "htamp/io/scenario.hpp"

namespace {

constexpr const char* usage =
    "usage: htamp-validate SCENARIO.json PLAN.json\n"
    "Re-checks a htamp-plan/1 plan against its scenario with the full DRC-HUBO model (the bundled one,\n"
    "or the variant whose URDF the scenario's robot.model names).\n"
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
  if (!scenario.robot.model_path.empty()) {
    // A URDF that does not load as a DRC-HUBO is bad input, not an invalid plan.
    try {
      (void)htamp::drchubo::load_model_from(scenario.robot.model_path);
    } catch (const std::exception& e) {
      std::cerr << "htamp-validate: " << scenario_path << ": robot.model: " << e.what() << "\n";
      return 2;
    }
  }

  const htamp::humanoid::ValidationReport report = htamp::humanoid::validate_plan(scenario, plan);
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
  // No input may crash the program: anything unexpected is reported as bad input.
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "htamp-validate: error: " << e.what() << "\n";
    return 2;
  } catch (...) {
    std::cerr << "htamp-validate: unknown error\n";
    return 2;
  }
}
