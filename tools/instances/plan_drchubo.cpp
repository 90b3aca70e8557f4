// The DRC-HUBO's planner in the FCL backend, instantiated once for every program that links
// htamp_instances (instances.hpp declares it; programs.hpp's instances::plan calls it). A unit per
// bundled robot, so that the two compile side by side (docs/testing.md: build times).
#include "htamp/backends/fcl/backend.hpp"
#include "htamp/humanoid/planner.hpp"
#include "htamp/robots/drchubo/robot.hpp"
#include "programs.hpp"

namespace htamp::humanoid {

template PlanOutcome plan_scenario<backends::FclBackend, drchubo::Robot>(
    const drchubo::Robot&, const io::Scenario&, const PlannerOptions&, const backends::FclBackend&);

}  // namespace htamp::humanoid

namespace htamp::instances::detail {

humanoid::PlanOutcome plan_robot(const drchubo::Robot& robot, const io::Scenario& scenario,
                                 const humanoid::PlannerOptions& options) {
  return humanoid::plan_scenario<backends::FclBackend>(robot, scenario, options);
}

}  // namespace htamp::instances::detail
