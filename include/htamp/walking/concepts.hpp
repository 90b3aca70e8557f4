#pragma once
// The walking_robot concept: what walking/ (the walking volume, standing trajectories, footsteps)
// needs to know of a humanoid. A bundled robot (robots/<name>/) models it and says so with a
// static_assert beside its type; docs/adding-a-robot.md walks through each requirement.

#include <concepts>
#include <cstddef>

#include "htamp/collision/robot_geometry.hpp"
#include "htamp/constraints/support_polygon.hpp"
#include "htamp/core/types.hpp"
#include "htamp/ik/analytic_limb_ik.hpp"
#include "htamp/ik/whole_body_ik.hpp"
#include "htamp/kinematics/model.hpp"
#include "htamp/walking/footsteps.hpp"

namespace htamp::walking {

/// A type R (const r) models walking_robot when:
///  1. `R::LegIk` models ik::analytic_limb_ik (the closed-form leg solver).
///  2. `r.model` is a kin::Model with a floating base whose root is the pelvis.
///  3. `r.limbs.legs` holds the two legs, left then right, as ik::LimbBinding<R::LegIk>: each solver
///     places its `tip_frame` (the sole frame) relative to its `base_frame` (the pelvis).
///  4. `r.sole_frame(Side)` is that leg's sole frame: on the floor plane, x forward, z up, flat on
///     the floor when the foot is; `r.sole_rectangle(Side)` the sole's contact patch in it.
///  5. `r.walk_ready_q` is the walk-ready posture (the posture every walk is made in, and the one
///     the walking volume is derived from) with the walking base (the soles' midpoint) at the
///     origin; both soles flat on z = 0.
///  6. `r.geometry` is the link collision geometry, with the pairs that may touch already allowed.
///  7. `r.footstep_params()` states the step limits of the robot's walking controller, its stance
///     width (the soles' lateral spacing at walk-ready) and the sole rectangle, as FootstepParams.
template <class R>
concept walking_robot = ik::analytic_limb_ik<typename R::LegIk> && requires(const R& r, Side s) {
  { r.model } -> std::convertible_to<const kin::Model&>;
  { r.limbs.legs[std::size_t{0}] } -> std::convertible_to<const ik::LimbBinding<typename R::LegIk>&>;
  { r.sole_frame(s) } -> std::convertible_to<Index>;
  { r.sole_rectangle(s) } -> std::convertible_to<constraints::SoleRectangle>;
  { r.walk_ready_q } -> std::convertible_to<const VectorX&>;
  { r.geometry } -> std::convertible_to<const collision::RobotGeometry&>;
  { r.footstep_params() } -> std::convertible_to<FootstepParams>;
};

}  // namespace htamp::walking
