#pragma once
// The bundled DRC-HUBO: loading the project's URDF (data/robots/drchubo/drchubo.urdf, primitives
// only, fingers fixed), its named frames, chains, sole contact rectangle and the walk-ready stance.
// Facts: docs/drchubo-model.md.

#include <array>
#include <string>
#include <string_view>

#include "htamp/config.hpp"
#include "htamp/core/types.hpp"
#include "htamp/kinematics/algorithms.hpp"
#include "htamp/kinematics/model.hpp"
#include "htamp/kinematics/urdf.hpp"
#include "htamp/robots/detail/posture.hpp"

namespace htamp::drchubo {

/// Sole frames: the ankle-roll link frame translated this far along its own -z (the sole plane).
inline constexpr double sole_offset = 0.13713;
/// Palm frames: the wrist-roll link frame translated this far along its own -z.
inline constexpr double palm_offset = 0.09;

/// The flat contact patch of the left sole in the l_sole frame; the right one is mirrored in y
/// (y in [-sole_y_max, -sole_y_min]).
inline constexpr double sole_x_min = -0.0758, sole_x_max = 0.1368;
inline constexpr double sole_y_min = -0.0670, sole_y_max = 0.0770;

/// A rectangle in a sole frame's (x, y) plane.
struct SoleRectangle {
  double x_min, x_max, y_min, y_max;
};
inline constexpr SoleRectangle left_sole_rectangle{sole_x_min, sole_x_max, sole_y_min, sole_y_max};
inline constexpr SoleRectangle right_sole_rectangle{sole_x_min, sole_x_max, -sole_y_max, -sole_y_min};

// Frame names added by load_model().
inline constexpr std::string_view left_sole_frame = "l_sole", right_sole_frame = "r_sole";
inline constexpr std::string_view left_palm_frame = "l_palm", right_palm_frame = "r_palm";
inline constexpr std::string_view pelvis_frame = "Body_TSY", torso_frame = "Body_Torso";

/// Joint chains, root to tip. Legs go from the pelvis (Body_TSY) to the ankle roll (then l_sole /
/// r_sole); arms from the torso (Body_Torso) to the wrist roll (then l_palm / r_palm).
inline constexpr std::array<std::string_view, 6> left_leg_joints{"LHY", "LHR", "LHP", "LKP", "LAP", "LAR"};
inline constexpr std::array<std::string_view, 6> right_leg_joints{"RHY", "RHR", "RHP", "RKP", "RAP", "RAR"};
inline constexpr std::array<std::string_view, 7> left_arm_joints{"LSP", "LSR", "LSY", "LEP", "LWY", "LWP", "LWR"};
inline constexpr std::array<std::string_view, 7> right_arm_joints{"RSP", "RSR", "RSY", "REP", "RWY", "RWP", "RWR"};
inline constexpr std::array<std::string_view, 1> torso_joints{"TSY"};
inline constexpr std::array<std::string_view, 3> neck_joints{"NKY", "NK1", "NK2"};

using robots::detail::data_dir;
using robots::detail::set_joints;

/// Path of the bundled URDF.
inline std::string urdf_path() { return data_dir() + "/robots/drchubo/drchubo.urdf"; }

/// Adds the l_sole, r_sole, l_palm and r_palm frames to a DRC-HUBO model loaded from a URDF.
HTAMP_DECL kin::Model add_named_frames(kin::Model model);

/// Checks that a model loaded from `path` has what the DRC-HUBO planners name: the limb, torso and
/// neck joints, the pelvis, torso, ankle and wrist links. Throws kin::UrdfError naming the file and
/// the first joint or link that is missing.
HTAMP_DECL void require_drchubo_structure(const kin::Model& model, const std::string& path);

/// A DRC-HUBO description read from `path` (a variant of the bundled URDF: other limits, masses,
/// link boxes), with a floating base and the named frames above. Throws kin::UrdfError naming the
/// file and what is wrong with it.
HTAMP_DECL kin::Model load_model_from(const std::string& path, kin::RootJoint root = kin::RootJoint::Floating);

/// The bundled DRC-HUBO with a floating base (root link Body_TSY, the pelvis) and the named frames
/// above. Throws kin::UrdfError when the data file is missing or broken.
HTAMP_DECL kin::Model load_model(kin::RootJoint root = kin::RootJoint::Floating);

/// The crouched walk-ready stance of the shared benchmark (hips -0.4, knees 0.8, ankles -0.4 in
/// pitch, shoulders 0.5, elbows -2; everything else 0), with the pelvis above the origin at the
/// height that puts both soles flat on z = 0 (computed by forward kinematics). Needs a floating base.
HTAMP_DECL VectorX walk_ready(const kin::Model& model);

}  // namespace htamp::drchubo

#if HTAMP_HEADER_ONLY
#include "htamp/robots/drchubo/model.ipp"
#endif
