// The bundled robots' plan checkers in the FCL backend, instantiated once for every program that
// links htamp_instances (instances.hpp declares them; programs.hpp's instances::validate calls
// them). One instance for both robots, through humanoid::SphericalRobotRef, as plan_fcl.cpp.
#include "instances.hpp"

namespace htamp::humanoid {

template ValidationReport validate_plan<backends::FclBackend, SphericalRobotRef>(
    const SphericalRobotRef&, const io::Scenario&, const io::Plan&, const ValidateOptions&, const backends::FclBackend&);

template <>
ValidationReport validate_plan<backends::FclBackend, drchubo::Robot>(const drchubo::Robot& robot,
                                                                     const io::Scenario& scenario,
                                                                     const io::Plan& plan,
                                                                     const ValidateOptions& options,
                                                                     const backends::FclBackend& prototype) {
  return validate_plan<backends::FclBackend>(SphericalRobotRef(robot), scenario, plan, options, prototype);
}

template <>
ValidationReport validate_plan<backends::FclBackend, jvrc1::Robot>(const jvrc1::Robot& robot,
                                                                   const io::Scenario& scenario,
                                                                   const io::Plan& plan,
                                                                   const ValidateOptions& options,
                                                                   const backends::FclBackend& prototype) {
  return validate_plan<backends::FclBackend>(SphericalRobotRef(robot), scenario, plan, options, prototype);
}

}  // namespace htamp::humanoid

namespace htamp::instances::detail {
namespace {

// The checker's own world, with every pair through FCL's narrow phase (none through the closed-form
// tests the planner's default backend uses).
template <class R>
humanoid::ValidationReport validate_in_fcl(const R& robot, const io::Scenario& scenario, const io::Plan& plan,
                                           const humanoid::ValidateOptions& options) {
  const backends::FclBackend fcl_only({backends::FclPairPolicy::FclOnly});
  return humanoid::validate_plan<backends::FclBackend>(robot, scenario, plan, options, fcl_only);
}

}  // namespace

humanoid::ValidationReport validate_robot(const drchubo::Robot& robot, const io::Scenario& scenario,
                                          const io::Plan& plan, const humanoid::ValidateOptions& options) {
  return validate_in_fcl(robot, scenario, plan, options);
}

humanoid::ValidationReport validate_robot(const jvrc1::Robot& robot, const io::Scenario& scenario,
                                          const io::Plan& plan, const humanoid::ValidateOptions& options) {
  return validate_in_fcl(robot, scenario, plan, options);
}

}  // namespace htamp::instances::detail
