#pragma once
// What the three examples share: terse builders for the parts of a scenario, and the run of one
// composed scenario through the library, the way a downstream planner uses it: validate the
// scenario, plan (humanoid::plan_scenario), re-check the plan (humanoid::validate_plan), write the
// plan file and its storyboard.
//   example_<name> [--seed N] [--strategy star|rrt|deferred] [--time-limit S] [--out-dir DIR]
//   example_<name> --check-file SCENARIO.json   (the composed scenario equals the file's)
// Exit status: 0 solved and valid, 1 not solved or invalid, 2 bad arguments.

// The run itself is examples/example_run.cpp, compiled once for the three examples; an example's
// own unit composes its scenario from io/ value types only.

#include <string>
#include <utility>

#include "htamp/io/scenario.hpp"

namespace example {

using namespace htamp;

inline io::BoxSpec box(std::string name, Vector3 size, Pose2 pose) { return {std::move(name), size, pose}; }
inline io::ObjectSpec block(std::string name, std::string table, double u, double v, std::string color) {
  return {std::move(name), Vector3(0.05, 0.05, 0.12), std::move(table), Pose2{u, v, 0.0}, std::move(color)};
}
inline io::ForceFieldSpec field(std::string name, Vector3 size, Pose2 pose, bool enabled) {
  return {std::move(name), size, pose, enabled};
}

/// Plans and checks `scenario` (see the header comment for the arguments); bad input (a scenario
/// that breaks a rule, an unreadable file) prints its message and returns 2.
int run(io::Scenario scenario, int argc, char** argv);

}  // namespace example
