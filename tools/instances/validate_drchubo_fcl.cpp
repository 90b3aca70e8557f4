// The plan validator for the DRC-HUBO in the FCL backend, instantiated once for every program that
// links htamp_instances (instances.hpp declares it).
#include "htamp/backends/fcl/backend.hpp"
#include "htamp/humanoid/validate.hpp"
#include "htamp/robots/drchubo/robot.hpp"

namespace htamp::humanoid {

template ValidationReport validate_plan<backends::FclBackend, drchubo::Robot>(
    const drchubo::Robot&, const io::Scenario&, const io::Plan&, const ValidateOptions&,
    const backends::FclBackend&);

}  // namespace htamp::humanoid
