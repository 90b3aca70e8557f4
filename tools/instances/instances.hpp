#pragma once
// The bundled robots' planner and validator, compiled once. Both robots have the same limb solvers,
// so one instance of humanoid::plan_scenario and one of humanoid::validate_plan serve both, through
// humanoid::SphericalRobotRef (humanoid/robot_ref.hpp): explicit instantiation declarations of
// those two, and explicit specializations for each bundled robot type that plan and check
// through a RobotRef of it (the same plans as the robot type itself gives). The definitions are in
// plan_fcl.cpp and validate_fcl.cpp of the htamp_instances library, which the tools, the examples,
// the tests and the benchmarks link; programs.hpp has the same behind plain functions for a unit
// that includes no template. A unit that calls plan_scenario or validate_plan for a bundled robot in
// FCL includes this after the library headers (the specializations must be declared before such a
// call). A project does the same for its own robots: one unit with `template ...`, one header with
// `extern template ...`.

#include "htamp/backends/fcl/backend.hpp"
#include "htamp/humanoid/planner.hpp"
#include "htamp/humanoid/robot_ref.hpp"
#include "htamp/humanoid/validate.hpp"
#include "htamp/robots/drchubo/robot.hpp"
#include "htamp/robots/jvrc1/robot.hpp"
#include "programs.hpp"

namespace htamp::ik {

// Algorithm 1 for the bundled robots' limb solvers, compiled once in src/robots.cpp (the robots'
// seeds call it too); the planner's units then do not compile it again.
extern template std::optional<VectorX> solve_whole_body_ik_for_grasp<kin::Model, SphericalLegIk, SphericalArmIk>(
    const kin::Model&, const HumanoidLimbs<SphericalLegIk, SphericalArmIk>&, const StanceConstraints&,
    const Eigen::Ref<const VectorX>&, WholeBodyIkData<kin::Model>&, const WholeBodyIkParams&,
    const SelfCollisionCheck&);

}  // namespace htamp::ik

namespace htamp::humanoid {

extern template PlanOutcome plan_scenario<backends::FclBackend, SphericalRobotRef>(
    const SphericalRobotRef&, const io::Scenario&, const PlannerOptions&, const backends::FclBackend&);
extern template ValidationReport validate_plan<backends::FclBackend, SphericalRobotRef>(
    const SphericalRobotRef&, const io::Scenario&, const io::Plan&, const ValidateOptions&,
    const backends::FclBackend&);

template <>
PlanOutcome plan_scenario<backends::FclBackend, drchubo::Robot>(const drchubo::Robot&, const io::Scenario&,
                                                                const PlannerOptions&, const backends::FclBackend&);
template <>
PlanOutcome plan_scenario<backends::FclBackend, jvrc1::Robot>(const jvrc1::Robot&, const io::Scenario&,
                                                              const PlannerOptions&, const backends::FclBackend&);
template <>
ValidationReport validate_plan<backends::FclBackend, drchubo::Robot>(const drchubo::Robot&, const io::Scenario&,
                                                                     const io::Plan&, const ValidateOptions&,
                                                                     const backends::FclBackend&);
template <>
ValidationReport validate_plan<backends::FclBackend, jvrc1::Robot>(const jvrc1::Robot&, const io::Scenario&,
                                                                   const io::Plan&, const ValidateOptions&,
                                                                   const backends::FclBackend&);

}  // namespace htamp::humanoid
