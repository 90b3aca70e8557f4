// The DRC-HUBO's plan checker in the FCL backend, instantiated once for every program that links
// htamp_instances (instances.hpp declares it; programs.hpp's instances::validate calls it). A unit
// per bundled robot, as plan_drchubo.cpp.
#include "htamp/backends/fcl/backend.hpp"
#include "htamp/humanoid/validate.hpp"
#include "htamp/robots/drchubo/robot.hpp"
#include "programs.hpp"

namespace htamp::humanoid {

template ValidationReport validate_plan<backends::FclBackend, drchubo::Robot>(
    const drchubo::Robot&, const io::Scenario&, const io::Plan&, const ValidateOptions&, const backends::FclBackend&);

}  // namespace htamp::humanoid

namespace htamp::instances::detail {

// The checker's own world, with every pair through FCL's narrow phase (none through the closed-form
// tests the planner's default backend uses).
humanoid::ValidationReport validate_robot(const drchubo::Robot& robot, const io::Scenario& scenario,
                                          const io::Plan& plan, const humanoid::ValidateOptions& options) {
  const backends::FclBackend fcl_only({backends::FclPairPolicy::FclOnly});
  return humanoid::validate_plan<backends::FclBackend>(robot, scenario, plan, options, fcl_only);
}

}  // namespace htamp::instances::detail
