#pragma once
// The bundled DRC-HUBO, built once per test process (loading the URDF and generating the grasp
// seeds take a moment; the robot is immutable afterwards and shared by every test). Defined in
// drchubo.cpp, so that its construction (the IK that generates the seeds) is compiled once rather
// than in every test unit.

#include "htamp/robots/drchubo/robot.hpp"

namespace htamp::test {

const drchubo::Robot& drchubo_robot();

}  // namespace htamp::test
