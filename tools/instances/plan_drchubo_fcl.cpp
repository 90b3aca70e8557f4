// The DRC-HUBO's planner in the FCL backend, instantiated once for every program that links
// htamp_instances (instances.hpp declares it).
#include "htamp/backends/fcl/backend.hpp"
#include "htamp/humanoid/planner.hpp"
#include "htamp/robots/drchubo/robot.hpp"

namespace htamp::humanoid {

template PlanOutcome plan_scenario<backends::FclBackend, drchubo::Robot>(
    const drchubo::Robot&, const io::Scenario&, const PlannerOptions&, const backends::FclBackend&);

}  // namespace htamp::humanoid
