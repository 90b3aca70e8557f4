#pragma once
// The TSRs the paper uses (section IV): feet fully constrained while standing (zero bounds or a small
// tolerance), feet free in x, y and yaw for grasping configurations (section IV.B), a hand's grasps
// of a box (about its vertical axis, within a height band), and a press above a button.

#include <cmath>
#include <string>

#include "htamp/config.hpp"
#include "htamp/constraints/tsr.hpp"

namespace htamp::constraints {

/// A foot held at world_T_sole: every bound +-tolerance (0 = the paper's "all boundary parameters
/// zero"; a small tolerance helps the IK converge). The end-effector frame e is the sole frame.
inline TaskSpaceRegion fixed_foot_tsr(const Isometry3& world_T_sole, double position_tolerance = 0.0,
                                      double angle_tolerance = 0.0) {
  HTAMP_CHECK(position_tolerance >= 0 && angle_tolerance >= 0, "fixed_foot_tsr: negative tolerance");
  return make_tsr(world_T_sole, Isometry3::Identity(),
                  symmetric_bounds(position_tolerance, angle_tolerance));
}

/// A foot of a grasping configuration: flat on the horizontal ground z = ground_height (z, roll and
/// pitch fixed, +-tolerance), x, y and yaw free (+-infinity, as in the paper). The sole frame's +z
/// must be its upward normal.
inline TaskSpaceRegion free_foot_tsr(double ground_height = 0.0, double position_tolerance = 0.0,
                                     double angle_tolerance = 0.0) {
  HTAMP_CHECK(position_tolerance >= 0 && angle_tolerance >= 0, "free_foot_tsr: negative tolerance");
  Isometry3 world_T_ground = Isometry3::Identity();
  world_T_ground.translation().z() = ground_height;
  Bounds b = symmetric_bounds(position_tolerance, angle_tolerance);
  for (int i : {axis::x, axis::y, axis::yaw}) b.row(i) << -infinity, infinity;
  return make_tsr(world_T_ground, Isometry3::Identity(), b);
}

/// Which way a hand frame faces, in the hand frame's own coordinates: the unit normal leaving the palm
/// and the unit direction the fingers point (orthogonal to it). Robot-specific: the robot's model
/// says it (e.g. a palm frame whose -z leaves the palm).
struct HandAxes {
  Vector3 palm_normal;
  Vector3 finger;
};

/// The hand pose, in a parent frame p, that puts the palm at p_p_palm with its normal along
/// `palm_normal_in_p` and the fingers along `finger_in_p` (both unit, orthogonal).
inline Isometry3 hand_pose(const Vector3& p_p_palm, const Vector3& palm_normal_in_p,
                           const Vector3& finger_in_p, const HandAxes& hand) {
  const auto frame = [](const Vector3& n, const Vector3& f, const char* what) {
    HTAMP_CHECK(std::abs(n.norm() - 1) < 1e-6 && std::abs(f.norm() - 1) < 1e-6 &&
                    std::abs(n.dot(f)) < 1e-6,
                std::string(what) + ": palm normal and finger direction must be orthonormal");
    Matrix3 M;
    M << n, f, n.cross(f);
    return M;
  };
  // p_R_hand maps the hand's (normal, finger, normal x finger) onto the wanted ones in p.
  const Matrix3 p_R_hand = frame(palm_normal_in_p, finger_in_p, "hand_pose (target)") *
                           frame(hand.palm_normal, hand.finger, "hand_pose (HandAxes)").transpose();
  Isometry3 T = Isometry3::Identity();
  T.linear() = p_R_hand;
  T.translation() = p_p_palm;
  return T;
}

/// Top grasp approach in the block frame (origin at the block's centre, +z up its vertical axis): the
/// palm `palm_height` above the centre, facing down, fingers along the block's +x.
inline Isometry3 top_grasp_approach(double palm_height, const HandAxes& hand) {
  return hand_pose({0, 0, palm_height}, -Vector3::UnitZ(), Vector3::UnitX(), hand);
}

/// Side grasp approach in the block frame: the palm `palm_distance` from the vertical axis on the
/// block's -x side at height `palm_height` above the centre, facing the axis (+x), fingers
/// horizontal along +y.
inline Isometry3 side_grasp_approach(double palm_distance, double palm_height, const HandAxes& hand) {
  return hand_pose({-palm_distance, 0, palm_height}, Vector3::UnitX(), Vector3::UnitY(), hand);
}

/// A grasp TSR about a block's vertical axis (its frame's +z): w is the block frame, w_T_e the
/// approach (the hand in the block frame at yaw 0, e.g. top_grasp_approach), yaw free in [-pi, pi],
/// the rest fixed (+-tolerance).
inline TaskSpaceRegion block_grasp_tsr(const Isometry3& world_T_block, const Isometry3& block_T_hand,
                                       double position_tolerance = 0.0,
                                       double angle_tolerance = 0.0) {
  HTAMP_CHECK(position_tolerance >= 0 && angle_tolerance >= 0, "block_grasp_tsr: negative tolerance");
  Bounds b = symmetric_bounds(position_tolerance, angle_tolerance);
  b.row(axis::yaw) << -pi, pi;
  return make_tsr(world_T_block, block_T_hand, b);
}

/// Side grasps of an upright box as one TSR in the box's frame (origin at the centre, +z up its
/// vertical axis; world_T_w is the identity until placed_at puts it at the box's pose): the hand
/// at `box_T_hand` (one side grasp), turned about the vertical axis by any yaw and slid along it
/// by [z_min, z_max]. Berenson's pose w_T(d) box_T_hand: d's z and yaw are the free rows.
inline TaskSpaceRegion box_side_grasp_tsr(const Isometry3& box_T_hand, double z_min, double z_max) {
  HTAMP_CHECK(z_min <= z_max, "box_side_grasp_tsr: the height band's minimum exceeds its maximum");
  Bounds b = symmetric_bounds(0.0, 0.0);
  b.row(axis::z) << z_min, z_max;
  b.row(axis::yaw) << -pi, pi;
  return make_tsr(Isometry3::Identity(), box_T_hand, b);
}

/// Top grasps of an upright box as one TSR in the box's frame: the hand at `box_T_hand` (one top
/// grasp), turned about the vertical axis by any yaw.
inline TaskSpaceRegion box_top_grasp_tsr(const Isometry3& box_T_hand) {
  return block_grasp_tsr(Isometry3::Identity(), box_T_hand);
}

/// A TSR whose w frame is given in a frame f (e.g. an object's grasp TSR), placed in the world
/// with f at world_T_f.
inline TaskSpaceRegion placed_at(const Isometry3& world_T_f, TaskSpaceRegion tsr) {
  tsr.world_T_w = world_T_f * tsr.world_T_w;
  return tsr;
}

/// A press TSR: the palm `palm_height` above the button's press point, facing straight down (world
/// -z), yaw about the vertical free in [-pi, pi]; w is world-aligned at the press point.
inline TaskSpaceRegion press_tsr(const Vector3& world_p_press, double palm_height,
                                 const HandAxes& hand, double position_tolerance = 0.0,
                                 double angle_tolerance = 0.0) {
  HTAMP_CHECK(position_tolerance >= 0 && angle_tolerance >= 0, "press_tsr: negative tolerance");
  Isometry3 world_T_press = Isometry3::Identity();
  world_T_press.translation() = world_p_press;
  Bounds b = symmetric_bounds(position_tolerance, angle_tolerance);
  b.row(axis::yaw) << -pi, pi;
  return make_tsr(world_T_press, top_grasp_approach(palm_height, hand), b);
}

}  // namespace htamp::constraints
