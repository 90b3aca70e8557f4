#pragma once
// The DRC-HUBO's arm solver: spherical shoulder, offset elbow, spherical wrist, so the generic
// closed form of ik/limb/spherical_arm.hpp solves it exactly, the shoulder yaw as its parameter.

#include "htamp/ik/limb/spherical_arm.hpp"

namespace htamp::drchubo {

using ArmIk = ik::SphericalArmIk;
using ArmParameterSearch = ik::ArmParameterSearch;

}  // namespace htamp::drchubo
