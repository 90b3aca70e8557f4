#pragma once
// The bundled DRC-HUBO, built once per test process (loading the URDF and generating the grasp
// seeds take a moment; the robot is immutable afterwards and shared by every test).

#include "htamp/robots/drchubo/robot.hpp"

namespace htamp::test {

inline const drchubo::Robot& drchubo_robot() {
  static const drchubo::Robot robot;
  return robot;
}

}  // namespace htamp::test
