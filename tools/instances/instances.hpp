#pragma once
// The bundled robots' planner and validator, compiled once: explicit instantiation declarations of
// humanoid::plan_scenario and humanoid::validate_plan for each bundled robot in the FCL backend, and
// (programs.hpp) the same behind plain functions for a unit that includes no template.
// A unit that includes this after the library headers does not instantiate them itself (the
// definitions are in plan_fcl.cpp and validate_fcl.cpp of the htamp_instances library, which the
// tools, the examples, the tests and the benchmarks link); a unit that does not include it still
// compiles, only slower. A project does the same for its own robot: one unit with `template ...`,
// one header with `extern template ...`.

#include "htamp/backends/fcl/backend.hpp"
#include "htamp/humanoid/planner.hpp"
#include "htamp/humanoid/validate.hpp"
#include "htamp/robots/drchubo/robot.hpp"
#include "htamp/robots/jvrc1/robot.hpp"
#include "programs.hpp"

namespace htamp::humanoid {

extern template PlanOutcome plan_scenario<backends::FclBackend, drchubo::Robot>(
    const drchubo::Robot&, const io::Scenario&, const PlannerOptions&, const backends::FclBackend&);
extern template ValidationReport validate_plan<backends::FclBackend, drchubo::Robot>(
    const drchubo::Robot&, const io::Scenario&, const io::Plan&, const ValidateOptions&,
    const backends::FclBackend&);
extern template PlanOutcome plan_scenario<backends::FclBackend, jvrc1::Robot>(
    const jvrc1::Robot&, const io::Scenario&, const PlannerOptions&, const backends::FclBackend&);
extern template ValidationReport validate_plan<backends::FclBackend, jvrc1::Robot>(
    const jvrc1::Robot&, const io::Scenario&, const io::Plan&, const ValidateOptions&,
    const backends::FclBackend&);

}  // namespace htamp::humanoid
