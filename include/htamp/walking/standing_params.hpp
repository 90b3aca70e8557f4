#pragma once
// The standing planner's parameters (walking/standing.hpp is the planner), apart from it so that a
// unit that only sets options does not compile the planner.

#include <cstddef>

#include "htamp/ik/stance_check.hpp"

namespace htamp::walking {

struct StandingParams {
  double max_joint_step = 0.05;   ///< [rad] between consecutive output configurations
  double max_pelvis_step = 0.01;  ///< [m] between consecutive output configurations
  double max_pelvis_turn = 0.02;  ///< [rad] pelvis rotation between consecutive output configurations
  int balance_iterations = 8;     ///< pelvis steps of the projection's balance correction
  double balance_extra = 0.001;   ///< [m] the correction aims this much deeper than the margin
  double balance_gain = 1.4;      ///< pelvis shift per CoM shift needed (about 1 / the moved mass)
  int max_bisections = 5;         ///< refinements of a segment whose projection jumps too far
  ik::StanceTolerances tolerances{};
  bool try_straight = true;       ///< false: the constrained RRT-connect only (tests, comparisons)
  // Fallback constrained RRT-connect.
  bool use_rrt = true;
  std::size_t rrt_iterations = 1500;
  /// Longest EXTEND step of the RRT-connect, in planning coordinates (rad, the pelvis scaled). 0:
  /// OMPL's default, 0.2 times the diagonal of the sampling box (4.2 and 2.9 for the bundled
  /// robots' arm motions). Shorter steps reach round the table edge sooner (docs/walking.md).
  double rrt_range = 2.0;
  double pelvis_xy_box = 0.08;    ///< [m] pelvis sampling box about the endpoints' pelvis
  double pelvis_z_down = 0.10, pelvis_z_up = 0.03;  ///< [m]
  double pelvis_tilt = 0.15;      ///< [rad] pelvis rotation-vector bound
  std::size_t shortcut_attempts = 40;
};

}  // namespace htamp::walking
