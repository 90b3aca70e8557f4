// The bundled robots' planners in the FCL backend, instantiated once for every program that links
// htamp_instances (instances.hpp declares them; programs.hpp's instances::plan calls them). One
// unit for all robots: their planners share most of what they instantiate (the IK over the same
// limb solvers, the standing and route planners, Eigen, FCL), which a unit per robot compiled twice:
// with GCC 12 both robots' planners take 33.3 s in one unit, the JVRC-1's alone 34.9 s
// (docs/testing.md: build times).
// instances.hpp's declarations keep the validator (which the planner calls on a shortened plan)
// out of this unit: validate_fcl.cpp instantiates it.
#include "instances.hpp"

namespace htamp::humanoid {

template PlanOutcome plan_scenario<backends::FclBackend, drchubo::Robot>(
    const drchubo::Robot&, const io::Scenario&, const PlannerOptions&, const backends::FclBackend&);
template PlanOutcome plan_scenario<backends::FclBackend, jvrc1::Robot>(
    const jvrc1::Robot&, const io::Scenario&, const PlannerOptions&, const backends::FclBackend&);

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
