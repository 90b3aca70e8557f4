#pragma once
// The bundled DRC-HUBO, built once per test process (loading the URDF and generating the grasp
// seeds take a moment; the robot is immutable afterwards and shared by every test). It is the
// tools' instances::bundled_drchubo (tools/instances/robots.cpp, which the tests link), so that its
// construction (the IK that generates the seeds) is compiled once for the tools and the tests.

#include "htamp/robots/drchubo/robot.hpp"
#include "programs.hpp"

namespace htamp::test {

inline const drchubo::Robot& drchubo_robot() { return instances::bundled_drchubo(); }

}  // namespace htamp::test
