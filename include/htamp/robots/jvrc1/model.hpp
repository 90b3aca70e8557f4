#pragma once
// The bundled JVRC-1: loading the project's URDF (data/robots/jvrc1/jvrc1.urdf: the reference model
// with the fingers fixed open, data/robots/jvrc1/README.md), its named frames, chains, sole contact
// rectangle and the walk-ready stance.

#include <array>
#include <string>
#include <string_view>

#include "htamp/config.hpp"
#include "htamp/core/types.hpp"
#include "htamp/kinematics/algorithms.hpp"
#include "htamp/kinematics/model.hpp"
#include "htamp/kinematics/urdf.hpp"
#include "htamp/robots/detail/posture.hpp"

namespace htamp::jvrc1 {

/// The sole rectangle of rsdf/*_ANKLE_P_S.rsdf: 0.20 x 0.08 m centred on the sole frame.
struct SoleRectangle {
  double x_min, x_max, y_min, y_max;
};
inline constexpr SoleRectangle sole_rectangle{-0.10, 0.10, -0.04, 0.04};

// Frame names added by load_model().
inline constexpr std::string_view left_sole_frame = "l_sole", right_sole_frame = "r_sole";
inline constexpr std::string_view left_hand_frame = "l_gripper", right_hand_frame = "r_gripper";
inline constexpr std::string_view pelvis_frame = "PELVIS_S", torso_frame = "WAIST_R_S";

/// Joint chains, root to tip: legs from the pelvis to the ankle pitch (then the sole frame), arms
/// from the waist-roll link to the wrist yaw (then the gripper frame).
inline constexpr std::array<std::string_view, 6> left_leg_joints{"L_HIP_P", "L_HIP_R", "L_HIP_Y", "L_KNEE", "L_ANKLE_R", "L_ANKLE_P"};
inline constexpr std::array<std::string_view, 6> right_leg_joints{"R_HIP_P", "R_HIP_R", "R_HIP_Y", "R_KNEE", "R_ANKLE_R", "R_ANKLE_P"};
inline constexpr std::array<std::string_view, 7> left_arm_joints{"L_SHOULDER_P", "L_SHOULDER_R", "L_SHOULDER_Y", "L_ELBOW_P",
                                                                 "L_ELBOW_Y", "L_WRIST_R", "L_WRIST_Y"};
inline constexpr std::array<std::string_view, 7> right_arm_joints{"R_SHOULDER_P", "R_SHOULDER_R", "R_SHOULDER_Y", "R_ELBOW_P",
                                                                  "R_ELBOW_Y", "R_WRIST_R", "R_WRIST_Y"};
inline constexpr std::array<std::string_view, 3> torso_joints{"WAIST_Y", "WAIST_P", "WAIST_R"};
inline constexpr std::array<std::string_view, 3> neck_joints{"NECK_Y", "NECK_R", "NECK_P"};

/// The sole frames (rsdf/*_ANKLE_P_S.rsdf): the centre of the sole rectangle in the ankle-pitch link.
HTAMP_DECL Isometry3 ankle_T_sole();
/// The gripper surfaces (rsdf/r_wrist.rsdf, rsdf/l_wrist.rsdf) in the wrist-yaw link (r_wrist and
/// l_wrist sit at its origin): 9.5 cm down the hand, rolled 3.14 rad (as the file says) so that the
/// frame's z points out along the fingers and its y across the jaw.
HTAMP_DECL Isometry3 wrist_T_gripper(Side s);

using robots::detail::data_dir;
using robots::detail::set_joints;
/// Path of the bundled URDF, and of the folder of the links' convex hulls.
inline std::string urdf_path() { return data_dir() + "/robots/jvrc1/jvrc1.urdf"; }
inline std::string hull_dir() { return data_dir() + "/robots/jvrc1/convex"; }

/// Checks that a model loaded from `path` has what the JVRC-1 planners name: the limb, torso and
/// neck joints, the pelvis, waist, ankle and wrist links. Throws kin::UrdfError naming the file and
/// the first joint or link that is missing.
HTAMP_DECL void require_jvrc1_structure(const kin::Model& model, const std::string& path);

/// A JVRC-1 description read from `path`, with a floating base (root link base_link = PELVIS_S)
/// and the sole and gripper frames. Throws kin::UrdfError naming the file and what is wrong.
HTAMP_DECL kin::Model load_model_from(const std::string& path, kin::RootJoint root = kin::RootJoint::Floating);
HTAMP_DECL kin::Model load_model(kin::RootJoint root = kin::RootJoint::Floating);

/// The walk-ready posture: legs crouched (hip pitch -0.35, knee 0.75, the ankle pitch that levels
/// the sole), arms hanging a little out from the hips (shoulder roll 0.15 rad, elbows bent 0.35 rad)
/// so that the hands, or a held block, clear the thighs; the pelvis above the origin at the height
/// that puts both soles on z = 0. Needs a floating base.
HTAMP_DECL VectorX walk_ready(const kin::Model& model);

}  // namespace htamp::jvrc1

#if HTAMP_HEADER_ONLY
#include "htamp/robots/jvrc1/model.ipp"
#endif
