#pragma once
// What the command-line tools do with a bundled robot, compiled once in the htamp_instances
// libraries: loading it, planning and validating with it, its seeds and its replay model. A tool's
// own unit includes this (options, reports, file formats) and none of the planner, the checker or
// a robot's definition, which it would otherwise compile again. instances.hpp has the same
// planner and checker as extern templates, for units that call the library's templates directly.

#include <memory>
#include <string>
#include <string_view>

#include "htamp/core/types.hpp"
#include "htamp/humanoid/options.hpp"
#include "htamp/humanoid/validation_report.hpp"
#include "htamp/io/plan.hpp"
#include "htamp/io/replay_html.hpp"
#include "htamp/io/scenario.hpp"
#include "htamp/robots/any_robot.hpp"

namespace htamp::instances {

/// A loaded bundled robot. A unit that holds one and passes it to the functions below needs no
/// robot's definition. (A class of its own, not the shared pointer itself: a call with a
/// std::variant of the robots among its argument types looks into the variant through
/// argument-dependent lookup, which needs every robot type complete.)
/// The robot's own pointer (one of them set) lets plan() and validate() pick its instance without
/// the robots' definitions.
struct RobotHandle {
  std::shared_ptr<const robots::AnyRobot> robot;
  const drchubo::Robot* drchubo = nullptr;
  const jvrc1::Robot* jvrc1 = nullptr;
};

/// robots::load_robot (same arguments, same errors). (robots.cpp)
RobotHandle load_robot(const std::string& model, const std::string& model_path);

/// The name of the robot's hand frame on side `s`. (robots.cpp)
std::string_view palm_name(const RobotHandle& robot, Side s);

/// The grasp seeds the robot generated. (robots.cpp)
const ik::SeedStore& seeds(const RobotHandle& robot);

/// A seed file read with io::load_seeds and checked with io::check_seeds_against for the robot's
/// model and the hand frame `hand`; throws what they throw. (robots.cpp)
std::shared_ptr<const ik::SeedStore> load_seeds_for(const RobotHandle& robot, const std::string& path,
                                                     std::string_view hand);

/// io::seeds_to_json: the seeds as an htamp-seeds/1 document. (robots.cpp)
std::string seeds_json(const ik::SeedStore& seeds);

/// The robot as the replay page draws it (viewer_robot.hpp). (robots.cpp)
io::ViewerRobot viewer_robot(const RobotHandle& robot);

/// The bundled DRC-HUBO, built on first use and kept for the process, for the tests and benchmarks
/// that use it as its own type (it is complete where robots/drchubo/robot.hpp is included). (robots.cpp)
const drchubo::Robot& bundled_drchubo();

/// The bundled JVRC-1, likewise. (robots.cpp)
const jvrc1::Robot& bundled_jvrc1();

namespace detail {
// One unit per program part for all bundled robots (plan_fcl.cpp, validate_fcl.cpp): their
// planners share most of what they instantiate; plan() and validate() pick the robot's.
humanoid::PlanOutcome plan_robot(const drchubo::Robot&, const io::Scenario&, const humanoid::PlannerOptions&);
humanoid::PlanOutcome plan_robot(const jvrc1::Robot&, const io::Scenario&, const humanoid::PlannerOptions&);
humanoid::ValidationReport validate_robot(const drchubo::Robot&, const io::Scenario&, const io::Plan&,
                                          const humanoid::ValidateOptions&);
humanoid::ValidationReport validate_robot(const jvrc1::Robot&, const io::Scenario&, const io::Plan&,
                                          const humanoid::ValidateOptions&);
}  // namespace detail

/// humanoid::plan_scenario in the FCL backend for the loaded robot. (plan_fcl.cpp)
inline humanoid::PlanOutcome plan(const RobotHandle& robot, const io::Scenario& scenario,
                                  const humanoid::PlannerOptions& options) {
  return robot.drchubo ? detail::plan_robot(*robot.drchubo, scenario, options)
                       : detail::plan_robot(*robot.jvrc1, scenario, options);
}

/// humanoid::validate_plan for the loaded robot in a world of its own in FCL, every pair through
/// FCL's narrow phase (backends::FclPairPolicy::FclOnly). (validate_fcl.cpp)
inline humanoid::ValidationReport validate(const RobotHandle& robot, const io::Scenario& scenario,
                                           const io::Plan& plan, const humanoid::ValidateOptions& options = {}) {
  return robot.drchubo ? detail::validate_robot(*robot.drchubo, scenario, plan, options)
                       : detail::validate_robot(*robot.jvrc1, scenario, plan, options);
}

}  // namespace htamp::instances
