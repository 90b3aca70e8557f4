#pragma once
// The one constraint check every whole-body configuration must pass (IK results, planner states):
// soles flat on the ground at their required poses, centre of mass inside the support polygon,
// joints within limits, the hand at its target, and (when a checker is given) no self-collision.
// The report says which constraint failed and by how much.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "htamp/constraints/support_polygon.hpp"
#include "htamp/constraints/tsr.hpp"
#include "htamp/core/pose.hpp"
#include "htamp/core/types.hpp"
#include "htamp/ik/tasks.hpp"
#include "htamp/kinematics/concepts.hpp"

namespace htamp::ik {

/// A stance foot: its sole frame must lie in `region` (zero bounds: a fixed pose; x, y, yaw
/// infinite: anywhere flat on the ground, as the paper's grasping configurations), and it supports
/// the robot with the contact rectangle `sole` (sole-frame coordinates).
struct FootConstraint {
  Index frame = 0;
  constraints::TaskSpaceRegion region;
  constraints::SoleRectangle sole;
};

/// The hand: frame `frame` at world_T_target along the axes of `mask`; or, when `region` is set,
/// anywhere in that Task Space Region (world frame), as the feet are in theirs: the IK drives the
/// TSR distance to zero and the check accepts every pose of the region. world_T_target is then
/// the pose of the region the solve starts toward (Algorithm 2 places the root for it).
struct HandConstraint {
  Index frame = 0;
  Isometry3 world_T_target = Isometry3::Identity();
  std::uint8_t mask = axes::all;
  std::optional<constraints::TaskSpaceRegion> region = std::nullopt;
};

/// Where the hand, now at world_T_hand, must go: the pose of the region nearest it, or the target.
inline Isometry3 hand_goal(const HandConstraint& h, const Isometry3& world_T_hand) {
  return h.region ? constraints::closest_pose(*h.region, world_T_hand) : h.world_T_target;
}

/// Self-collision test of a whole configuration: true when the legs' or arms' geometry collide.
/// Passed as a callable so that ik/ does not depend on collision/.
using SelfCollisionCheck = std::function<bool(const Eigen::Ref<const VectorX>& q)>;

/// Tolerances of the check: 0.1 mm and 1 mrad for feet and hand, the CoM 1 cm inside the polygon.
struct StanceTolerances {
  double position = 1e-4;  ///< [m] feet and hand
  double angle = 1e-3;     ///< [rad] feet and hand
  double com_margin = 0.01; ///< [m] the CoM must be at least this far inside the polygon
  double joint = 1e-9;     ///< [rad or m] joint-limit slack
};

/// Everything a whole-body stance must satisfy.
struct StanceConstraints {
  std::vector<FootConstraint> feet;
  std::optional<HandConstraint> hand;
  StanceTolerances tolerances{};
};

enum class StanceFailure : std::uint8_t { none, foot_pose, balance, joint_limits, hand_pose, self_collision };

inline const char* to_string(StanceFailure f) noexcept {
  switch (f) {
    case StanceFailure::none: return "none";
    case StanceFailure::foot_pose: return "foot_pose";
    case StanceFailure::balance: return "balance";
    case StanceFailure::joint_limits: return "joint_limits";
    case StanceFailure::hand_pose: return "hand_pose";
    case StanceFailure::self_collision: return "self_collision";
  }
  return "?";
}

/// What the check measured. Errors are worst cases over the feet; `com_distance` is the signed
/// distance of the CoM's ground projection to the polygon (negative inside).
struct StanceReport {
  StanceFailure failure = StanceFailure::none;  ///< the first failed constraint, in check order
  int worst_foot = -1;
  double foot_position_error = 0, foot_angle_error = 0;
  double com_distance = -std::numeric_limits<double>::infinity();
  Index worst_joint = -1;  ///< q index
  double joint_violation = 0;
  double hand_position_error = 0, hand_angle_error = 0;
  bool self_collision = false;

  bool ok() const noexcept { return failure == StanceFailure::none; }
  explicit operator bool() const noexcept { return ok(); }
  std::string describe() const {
    std::ostringstream s;
    s << "failure=" << to_string(failure) << " foot(" << worst_foot << ")=" << foot_position_error
      << " m/" << foot_angle_error << " rad com_distance=" << com_distance << " m joint(" << worst_joint
      << ")=" << joint_violation << " hand=" << hand_position_error << " m/" << hand_angle_error
      << " rad self_collision=" << self_collision;
    return s.str();
  }
};

/// The support polygon of the feet at their current poses (forward_kinematics done on data).
template <kin::kinematic_model M>
constraints::SupportPolygon current_support_polygon(const M& model, const typename M::Data& data,
                                                    const std::vector<FootConstraint>& feet) {
  std::array<Isometry3, 8> poses;
  std::array<constraints::SoleRectangle, 8> rects;
  const std::size_t n = std::min<std::size_t>(feet.size(), 8);
  for (std::size_t i = 0; i < n; ++i) {
    poses[i] = frame_placement(model, data, feet[i].frame);
    rects[i] = feet[i].sole;
  }
  return constraints::support_polygon(std::span<const Isometry3>(poses.data(), n),
                                      std::span<const constraints::SoleRectangle>(rects.data(), n));
}

/// check_stance_constraints for a caller that has just run forward_kinematics(model, data, q)
/// (a projection ends with it): the same report without a second FK pass.
template <kin::kinematic_model M>
StanceReport check_stance_constraints_after_fk(const M& model, typename M::Data& data,
                                               const StanceConstraints& c, const Eigen::Ref<const VectorX>& q,
                                               const SelfCollisionCheck& in_self_collision = {}) {
  StanceReport r;
  const StanceTolerances& tol = c.tolerances;
  const auto fail = [&r](StanceFailure f) {
    if (r.failure == StanceFailure::none) r.failure = f;
  };
  if (!q.allFinite()) {
    r.failure = StanceFailure::joint_limits;
    r.joint_violation = std::numeric_limits<double>::infinity();
    return r;
  }
  // Feet: the displacement from the region, per coordinate (m, rad).
  double worst_score = -1;
  for (std::size_t i = 0; i < c.feet.size(); ++i) {
    const Vector6 d =
        constraints::displacement(c.feet[i].region, frame_placement(model, data, c.feet[i].frame));
    const double dp = d.head<3>().norm(), da = d.tail<3>().norm();
    const double score = std::max(dp / tol.position, da / tol.angle);
    if (score > worst_score) {
      worst_score = score;
      r.worst_foot = static_cast<int>(i);
    }
    r.foot_position_error = std::max(r.foot_position_error, dp);
    r.foot_angle_error = std::max(r.foot_angle_error, da);
  }
  if (r.foot_position_error > tol.position || r.foot_angle_error > tol.angle)
    fail(StanceFailure::foot_pose);
  // Balance: quasi-static, the CoM's ground projection inside the polygon by the margin.
  if (!c.feet.empty()) {
    const Vector3 com = center_of_mass(model, data);
    const auto poly = current_support_polygon(model, data, c.feet);
    r.com_distance = constraints::signed_distance(poly, com.head<2>()).distance;
    if (!(poly.size >= 3 && r.com_distance <= -tol.com_margin)) fail(StanceFailure::balance);
  }
  // Joint limits.
  const VectorX& lo = model.lower_limits();
  const VectorX& hi = model.upper_limits();
  for (Index i = 0; i < model.nq(); ++i) {
    const double v = std::max(lo[i] - q[i], q[i] - hi[i]);
    if (v > r.joint_violation) {
      r.joint_violation = v;
      r.worst_joint = i;
    }
  }
  if (r.joint_violation > tol.joint) fail(StanceFailure::joint_limits);
  // Hand.
  if (c.hand) {
    const Isometry3& world_T_hand = frame_placement(model, data, c.hand->frame);
    const Vector6 e = pose_error(hand_goal(*c.hand, world_T_hand), world_T_hand);
    double lin2 = 0, ang2 = 0;
    for (int i = 0; i < 6; ++i)
      if ((c.hand->mask >> i) & 1) (i < 3 ? lin2 : ang2) += e[i] * e[i];
    r.hand_position_error = std::sqrt(lin2);
    r.hand_angle_error = std::sqrt(ang2);
    if (r.hand_position_error > tol.position || r.hand_angle_error > tol.angle)
      fail(StanceFailure::hand_pose);
  }
  if (in_self_collision) {
    r.self_collision = in_self_collision(q);
    if (r.self_collision) fail(StanceFailure::self_collision);
  }
  return r;
}

/// Checks q against every constraint. Runs forward kinematics and the centre of mass on `data`.
/// All measurements are filled even after a failure; `failure` names the first one in the order
/// feet, balance, joint limits, hand, self-collision.
template <kin::kinematic_model M>
StanceReport check_stance_constraints(const M& model, typename M::Data& data,
                                      const StanceConstraints& c, const Eigen::Ref<const VectorX>& q,
                                      const SelfCollisionCheck& in_self_collision = {}) {
  forward_kinematics(model, data, q);
  return check_stance_constraints_after_fk(model, data, c, q, in_self_collision);
}

}  // namespace htamp::ik
