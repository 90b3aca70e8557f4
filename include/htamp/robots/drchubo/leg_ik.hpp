#pragma once
// The DRC-HUBO's leg solver: its hip (yaw, roll, pitch) is spherical and its ankle (pitch, roll)
// a two-axis joint, so the generic closed form of ik/limb/spherical_leg.hpp solves it exactly.

#include "htamp/ik/limb/spherical_leg.hpp"

namespace htamp::drchubo {

using LegIk = ik::SphericalLegIk;

}  // namespace htamp::drchubo
