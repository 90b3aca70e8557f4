#pragma once
// The walking swept volume (the paper's "safe zone", Fig. 3a): one box about the walking base frame
// that covers every pose the body takes during any walking cycle the footstep planner can produce,
// so that a route whose every pose clears the world admits a footstep plan (section IV-A).
//
// Derived from the model, not typed in: forward kinematics of the walk-ready configuration gives
// each link collision shape's extent in the base frame (the midpoint between the soles on the
// floor, heading = the soles' mean yaw); the gait then moves
//   - the legs: each foot stays within half a step increment of the feet's midpoint (it swings
//     from half an increment behind to half ahead of it), +-max_turn/2 in yaw about the base;
//   - the upper body: quasi-static single support needs the CoM over the stance sole (inside it by
//     the balance margin), so the pelvis sways sideways and, for long steps, fore and aft; the
//     pelvis moves by the CoM shift divided by the mass fraction above the hips (the legs are
//     taken not to help: conservative); its yaw tracks the base (the controller's choice);
//   - legs also carry the pelvis sway (their hips move with it).
// The box is the union of those extents plus `margin`. docs/walking.md gives the numbers.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "htamp/collision/link_geometry.hpp"
#include "htamp/collision/placed_shape.hpp"
#include "htamp/collision/robot_geometry.hpp"
#include "htamp/collision/shapes.hpp"
#include "htamp/config.hpp"
#include "htamp/core/pose.hpp"
#include "htamp/kinematics/algorithms.hpp"
#include "htamp/kinematics/model.hpp"
#include "htamp/walking/concepts.hpp"
#include "htamp/walking/footsteps.hpp"

namespace htamp::walking {

/// A box placed in the walking base frame (x forward, y left, z up from the floor).
struct VolumeShape {
  collision::Box box;
  Isometry3 base_T_shape = Isometry3::Identity();
};

/// Axis-aligned extents in the base frame [m].
struct Extents {
  Vector3 lo = Vector3::Constant(std::numeric_limits<double>::infinity());
  Vector3 hi = Vector3::Constant(-std::numeric_limits<double>::infinity());
  void add(const Vector3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void add(const Extents& e) {
    lo = lo.cwiseMin(e.lo);
    hi = hi.cwiseMax(e.hi);
  }
  Vector3 size() const { return hi - lo; }
};

/// The figures the volume was derived from (kept so that docs and tests can state them).
struct WalkingVolumeDerivation {
  Extents walk_ready_body;  ///< every link shape at walk-ready, base frame
  Extents walk_ready_legs;  ///< the leg links only
  Extents swept_legs;       ///< legs after step reach, turn and pelvis sway
  Extents swept_upper;      ///< pelvis and above after sway
  Vector3 com = Vector3::Zero();  ///< walk-ready CoM, base frame
  double upper_mass_fraction = 1.0;
  double lateral_sway = 0, forward_sway = 0, backward_sway = 0;  ///< pelvis shifts [m]
  double foot_forward = 0, foot_backward = 0, foot_lateral = 0, foot_yaw = 0;  ///< leg reach
};

/// The walking volume: the body box and, while holding, the held object's box.
struct WalkingVolume {
  VolumeShape body;
  std::optional<VolumeShape> held;
  WalkingVolumeDerivation derivation;

  /// World pose of a shape when the walking base is at `base` (on the floor).
  static Isometry3 world_T(const Pose2& base, const VolumeShape& s) {
    return base.to_isometry() * s.base_T_shape;
  }
  /// Largest planar distance from the base origin to any point of the volume (the SE(2) yaw
  /// weight that makes the route metric bound every point's motion).
  double planar_radius() const {
    double r = 0;
    const auto add = [&r](const VolumeShape& s) {
      const Vector3 h = s.box.half_extents();
      for (int i = 0; i < 8; ++i) {
        const Vector3 c((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(), (i & 4 ? 1 : -1) * h.z());
        r = std::max(r, (s.base_T_shape * c).head<2>().norm());
      }
    };
    add(body);
    if (held) add(*held);
    return r;
  }
};

struct WalkingVolumeParams {
  double com_margin = 0.01;  ///< CoM inside the stance sole by this much (ik::StanceTolerances)
  double margin = 0.01;      ///< added on every side: sway overshoot, coarse primitives
};

/// What the volume is derived from besides the model, its posture and geometry: the sole frames
/// (left, right), the pelvis frame the legs hang from, and the gait's step limits.
struct WalkingVolumeSource {
  Index left_sole = 0, right_sole = 0, pelvis = 0;
  FootstepParams steps{};
};

namespace detail_volume {
inline Extents extents_of(const collision::PlacedShape& s) {
  Extents e;
  e.lo = s.aabb.lo;
  e.hi = s.aabb.hi;
  return e;
}
// The 8 corners of e rotated about the base z axis by yaw, their extents.
inline Extents rotated(const Extents& e, double yaw) {
  const Matrix3 R = Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix();
  Extents out;
  for (int i = 0; i < 8; ++i)
    out.add(R * Vector3(i & 1 ? e.hi.x() : e.lo.x(), i & 2 ? e.hi.y() : e.lo.y(),
                        i & 4 ? e.hi.z() : e.lo.z()));
  return out;
}
// The first joint of the chain from the pelvis body to `frame`'s body: the leg's root joint.
inline kin::JointId chain_root(const kin::Model& m, Index pelvis_frame, Index frame) {
  const kin::JointId pelvis = m.frame(pelvis_frame).parent;
  kin::JointId j = m.frame(frame).parent;
  HTAMP_CHECK(j != pelvis, "derive_walking_volume: a sole frame is on the pelvis body");
  while (j >= 0 && m.joint(j).parent != pelvis) j = m.joint(j).parent;
  HTAMP_CHECK(j >= 0, "derive_walking_volume: a sole frame does not hang from the pelvis");
  return j;
}
inline bool below(const kin::Model& m, kin::JointId j, std::span<const kin::JointId> roots) {
  for (; j >= 0; j = m.joint(j).parent)
    if (std::find(roots.begin(), roots.end(), j) != roots.end()) return true;
  return false;
}
}  // namespace detail_volume

/// The walking base frame of a standing configuration: midpoint of the two soles, on the floor
/// plane of the soles, heading the mean of their yaws.
inline Pose2 base_of_soles(const Isometry3& world_T_left, const Isometry3& world_T_right) {
  const Pose2 l = planar_of(world_T_left), r = planar_of(world_T_right);
  return {0.5 * (l.x + r.x), 0.5 * (l.y + r.y), wrap_angle(r.yaw + 0.5 * angle_difference(r.yaw, l.yaw))};
}

/// Derives the walking volume of `model` (floating base) from its walk-ready configuration and
/// link geometry. See the header comment for the model of the gait.
inline WalkingVolume derive_walking_volume(const kin::Model& model,
                                           const Eigen::Ref<const VectorX>& q_walk_ready,
                                           const collision::RobotGeometry& geometry,
                                           const WalkingVolumeSource& src, const WalkingVolumeParams& p = {}) {
  HTAMP_CHECK(!geometry.links.empty(), "derive_walking_volume: no link geometry");
  HTAMP_CHECK(footstep_params_problem(src.steps).empty(), "derive_walking_volume: footstep parameters: " +
                                                              footstep_params_problem(src.steps));
  kin::Data data(model);
  kin::forward_kinematics(model, data, q_walk_ready);
  const Isometry3& wl = kin::frame_placement(model, data, src.left_sole);
  const Isometry3& wr = kin::frame_placement(model, data, src.right_sole);
  const Pose2 base = base_of_soles(wl, wr);
  const Isometry3 base_T_world = base.to_isometry(0.5 * (wl.translation().z() + wr.translation().z())).inverse();

  const std::vector<kin::JointId> roots{detail_volume::chain_root(model, src.pelvis, src.left_sole),
                                       detail_volume::chain_root(model, src.pelvis, src.right_sole)};

  WalkingVolumeDerivation d;
  // Mass above the hips and the CoM, in the base frame.
  double m_total = 0, m_legs = 0;
  for (kin::JointId j = 0; j < model.njoints(); ++j) {
    const double m = model.joint(j).body.mass;
    m_total += m;
    if (detail_volume::below(model, j, roots)) m_legs += m;
  }
  HTAMP_CHECK(m_total > 0, "derive_walking_volume: massless model");
  d.upper_mass_fraction = (m_total - m_legs) / m_total;
  d.com = base_T_world * kin::center_of_mass(model, data);

  for (const collision::LinkGeometry& l : geometry.links) {
    const Isometry3 base_T_shape =
        base_T_world * data.world_T_frame[static_cast<std::size_t>(l.frame)] * l.frame_T_shape;
    const Extents e = detail_volume::extents_of(collision::place(l.shape, base_T_shape));
    d.walk_ready_body.add(e);
    if (detail_volume::below(model, model.frame(l.frame).parent, roots)) d.walk_ready_legs.add(e);
  }

  // Legs: each foot within half an increment of the feet's midpoint (it swings from half behind to
  // half ahead of it; both feet stay on the route between two stance centres).
  const FootstepParams& s = src.steps;
  d.foot_forward = 0.5 * s.max_forward;
  d.foot_backward = 0.5 * s.max_forward;  // while walking forward the trailing foot is behind too
  // Sidestepping opens the feet to stance_width + max_lateral and closes them to stance_width -
  // max_lateral: half of that per foot about the midpoint; we take the whole (the midpoint lags).
  d.foot_lateral = s.max_lateral;
  d.foot_yaw = 0.5 * s.max_turn;

  // Upper body: in single support the CoM moves over the stance sole, inside by com_margin.
  // Laterally: from the midpoint to the stance sole's inner edge (the soles' y ranges in footsteps).
  const double inner_edge = 0.5 * s.stance_width + s.sole_y_min;  // sole_y_min < 0: toward the midline
  const double com_shift_y = std::max(0.0, inner_edge + p.com_margin - std::abs(d.com.y()));
  // Fore and aft: the stance sole is up to half an increment ahead of or behind the midpoint; the
  // CoM must lie in [sole_x_min + m, sole_x_max - m] about that sole.
  const double h = 0.5 * s.max_forward;
  const double need_back = std::max(0.0, d.com.x() - (-h + s.sole_x_max - p.com_margin));
  const double need_fwd = std::max(0.0, (h + s.sole_x_min + p.com_margin) - d.com.x());
  d.lateral_sway = com_shift_y / d.upper_mass_fraction;
  d.forward_sway = need_fwd / d.upper_mass_fraction;
  d.backward_sway = need_back / d.upper_mass_fraction;

  Extents upper;
  for (const collision::LinkGeometry& l : geometry.links) {
    if (detail_volume::below(model, model.frame(l.frame).parent, roots)) continue;
    const Isometry3 base_T_shape =
        base_T_world * data.world_T_frame[static_cast<std::size_t>(l.frame)] * l.frame_T_shape;
    upper.add(detail_volume::extents_of(collision::place(l.shape, base_T_shape)));
  }
  d.swept_upper = upper;
  d.swept_upper.lo += Vector3(-d.backward_sway, -d.lateral_sway, 0);
  d.swept_upper.hi += Vector3(d.forward_sway, d.lateral_sway, 0);

  Extents legs;
  legs.add(detail_volume::rotated(d.walk_ready_legs, d.foot_yaw));
  legs.add(detail_volume::rotated(d.walk_ready_legs, -d.foot_yaw));
  legs.lo += Vector3(-d.foot_backward - d.backward_sway, -d.foot_lateral - d.lateral_sway, 0);
  legs.hi += Vector3(d.foot_forward + d.forward_sway, d.foot_lateral + d.lateral_sway, 0);
  d.swept_legs = legs;

  Extents all = d.swept_upper;
  all.add(d.swept_legs);
  // Symmetric about the base's sagittal plane (the gait mirrors left and right); from the floor up.
  const double half_y = std::max(-all.lo.y(), all.hi.y()) + p.margin;
  const double x_lo = all.lo.x() - p.margin, x_hi = all.hi.x() + p.margin;
  const double z_hi = all.hi.z() + p.margin;
  const double z_lo = std::min(0.0, all.lo.z());  // the floor, or the soles' boxes if lower

  WalkingVolume v;
  v.body.box = collision::Box{Vector3(x_hi - x_lo, 2 * half_y, z_hi - z_lo)};
  v.body.base_T_shape = Isometry3::Identity();
  v.body.base_T_shape.translation() = Vector3(0.5 * (x_lo + x_hi), 0.0, 0.5 * (z_lo + z_hi));
  v.derivation = d;
  return v;
}

/// What a walking robot's volume is derived from besides its posture: its soles, pelvis and steps.
template <walking_robot R>
WalkingVolumeSource walking_volume_source(const R& robot) {
  return {robot.sole_frame(Side::left), robot.sole_frame(Side::right), robot.limbs.legs[0].base_frame,
          robot.footstep_params()};
}

/// A walking robot's volume: its model, walk-ready posture, link geometry and step limits.
template <walking_robot R>
WalkingVolume derive_walking_volume(const R& robot, const WalkingVolumeParams& p = {}) {
  return derive_walking_volume(robot.model, robot.walk_ready_q, robot.geometry, walking_volume_source(robot), p);
}

/// The volume while holding an object: `size` (full extents) at `base_T_object`, the object's pose
/// relative to the base in the walk-ready holding posture, grown by the pelvis sway (the hand
/// moves with the upper body) and the margin.
inline WalkingVolume with_held_object(WalkingVolume v, const Isometry3& base_T_object,
                                      const collision::Box& size, double margin = 0.01) {
  const WalkingVolumeDerivation& d = v.derivation;
  const double sway = std::max({d.lateral_sway, d.forward_sway, d.backward_sway});
  // The sway is planar and the box may be rotated: grow every side by it (conservative).
  VolumeShape h;
  h.box = collision::Box{size.size + Vector3::Constant(2 * (sway + margin))};
  h.base_T_shape = base_T_object;
  v.held = h;
  return v;
}

/// The volume without a held object.
inline WalkingVolume without_held_object(WalkingVolume v) {
  v.held.reset();
  return v;
}

}  // namespace htamp::walking
