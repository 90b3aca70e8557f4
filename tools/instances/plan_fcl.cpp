// The bundled robots' planner in the FCL backend, instantiated once for every program that links
// htamp_instances (instances.hpp declares it; programs.hpp's instances::plan calls it). One
// instance for both robots, through humanoid::SphericalRobotRef: the robots' planners differed only
// in the robot type, and a unit with both took 31.3 s where one robot's took 23.4 s (clang 14,
// docs/testing.md: build times). instances.hpp's declarations keep the validator (which the planner
// calls on a shortened plan) out of this unit: validate_fcl.cpp instantiates it.
#include "instances.hpp"

namespace htamp::humanoid {

template PlanOutcome plan_scenario<backends::FclBackend, SphericalRobotRef>(
    const SphericalRobotRef&, const io::Scenario&, const PlannerOptions&, const backends::FclBackend&);

template <>
PlanOutcome plan_scenario<backends::FclBackend, drchubo::Robot>(const drchubo::Robot& robot,
                                                                const io::Scenario& scenario,
                                                                const PlannerOptions& options,
                                                                const backends::FclBackend& prototype) {
  return plan_scenario<backends::FclBackend>(SphericalRobotRef(robot), scenario, options, prototype);
}

template <>
PlanOutcome plan_scenario<backends::FclBackend, jvrc1::Robot>(const jvrc1::Robot& robot,
                                                              const io::Scenario& scenario,
                                                              const PlannerOptions& options,
                                                              const backends::FclBackend& prototype) {
  return plan_scenario<backends::FclBackend>(SphericalRobotRef(robot), scenario, options, prototype);
}

}  // namespace htamp::humanoid

namespace htamp::instances::detail {

humanoid::PlanOutcome plan_robot(const drchubo::Robot& robot, const io::Scenario& scenario,
                                 const humanoid::PlannerOptions& options) {
  return humanoid::plan_scenario<backends::FclBackend>(robot, scenario, options);
}

humanoid::PlanOutcome plan_robot(const jvrc1::Robot& robot, const io::Scenario& scenario,
                                 const humanoid::PlannerOptions& options) {
  return humanoid::plan_scenario<backends::FclBackend>(robot, scenario, options);
}

}  // namespace htamp::instances::detail
