#pragma once
// Footsteps along a walking route: the paper's post-processing step (section IV-A). Routes are
// planned for the walking swept volume, which covers both feet in every phase of the gait, so a
// route that clears the world admits this footstep sequence; each footprint is still checked.

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "htamp/core/angles.hpp"
#include "htamp/core/pose.hpp"
#include "htamp/core/types.hpp"

namespace htamp::walking {

/// A foot is a side: the one left/right enum of core/types.hpp.
using Foot = Side;

inline const char* foot_name(Foot f) { return f == Foot::left ? "left" : "right"; }

/// One placed foot: the world pose of its sole frame on the floor.
struct Footstep {
  Foot foot = Foot::left;
  Pose2 pose;
};

/// Limits of one step of a robot's walking controller: the swing foot's landing pose in the frame of
/// the stance foot it steps past. No defaults: they are facts of a robot (its footstep_params(),
/// walking/concepts.hpp); a zero limit is refused by plan_footsteps.
struct FootstepParams {
  double stance_width = 0;  ///< lateral sole spacing when standing walk-ready (m)
  /// Stance-centre advance per step along the heading (m): each foot moves twice this per its own
  /// step. Short steps keep the walking volume shallow (it covers half an increment either way).
  double max_forward = 0;
  double max_backward = 0;  ///< stance-centre retreat per step (m)
  /// Stance-centre sidestep per step (m). Feet alternate, so each foot moves twice this sideways
  /// per its own step, and the trailing foot closes to stance_width - max_lateral from the lead.
  double max_lateral = 0;
  double max_turn = 0;      ///< heading change per step (rad)
  /// Seconds per footstep of the robot's walking controller, for a plan's execution time
  /// (humanoid/execution_time.hpp); 0: not known (footsteps are then not timed).
  double step_duration = 0;
  /// Sole rectangle in the sole frame (left; the right is mirrored in y), for overlap checks.
  double sole_x_min = 0, sole_x_max = 0, sole_y_min = 0, sole_y_max = 0;
  /// Validation bounds of the swing foot relative to the stance foot (x forward, y toward the
  /// swing side, yaw): looser than the generation limits so rounding never trips them.
  double rel_x_min = 0, rel_x_max = 0, rel_y_min = 0, rel_y_max = 0, rel_yaw_max = 0;
};

/// Empty when `p` can plan footsteps (positive step limits and stance width, a sole rectangle of
/// positive size), else what is missing.
inline std::string footstep_params_problem(const FootstepParams& p) {
  if (!(p.stance_width > 0)) return "stance_width must be positive";
  if (!(p.max_forward > 0 && p.max_backward > 0 && p.max_lateral > 0 && p.max_turn > 0))
    return "max_forward, max_backward, max_lateral and max_turn must be positive";
  if (!(p.sole_x_max > p.sole_x_min && p.sole_y_max > p.sole_y_min)) return "the sole rectangle is empty";
  return {};
}

/// The sole rectangle's centre offset and half extents in the sole frame of `foot`.
struct SoleBox {
  double cx, cy, hx, hy;
};
inline SoleBox sole_box(const FootstepParams& p, Foot foot) {
  const double cy = 0.5 * (p.sole_y_min + p.sole_y_max);
  return {0.5 * (p.sole_x_min + p.sole_x_max), foot == Foot::left ? cy : -cy,
          0.5 * (p.sole_x_max - p.sole_x_min), 0.5 * (p.sole_y_max - p.sole_y_min)};
}
/// World planar pose of the centre of `foot`'s sole rectangle when the sole frame is at `sole`.
inline Pose2 sole_box_pose(const FootstepParams& p, Foot foot, const Pose2& sole) {
  const SoleBox b = sole_box(p, foot);
  return sole * Pose2{b.cx, b.cy, 0.0};
}

/// Where a foot stands when the walking base (the midpoint between the soles) is at `base`.
inline Pose2 foot_pose(const FootstepParams& p, Foot foot, const Pose2& base) {
  return base * Pose2{0.0, foot == Foot::left ? 0.5 * p.stance_width : -0.5 * p.stance_width, 0.0};
}

struct FootstepResult {
  std::vector<Footstep> steps;  ///< in walking order; ends with both feet squared up at the goal
  std::string failure;          ///< empty on success: names the step and what it hit
  bool ok() const { return failure.empty(); }
};

namespace detail_footsteps {
// Overlap of two oriented rectangles by the separating-axis test (four axes).
inline bool rectangles_overlap(const Pose2& a, double ahx, double ahy, const Pose2& b, double bhx,
                               double bhy) {
  const double ax[2][2] = {{std::cos(a.yaw), std::sin(a.yaw)}, {-std::sin(a.yaw), std::cos(a.yaw)}};
  const double bx[2][2] = {{std::cos(b.yaw), std::sin(b.yaw)}, {-std::sin(b.yaw), std::cos(b.yaw)}};
  const double d[2] = {b.x - a.x, b.y - a.y};
  const double* axes[4] = {ax[0], ax[1], bx[0], bx[1]};
  for (const double* n : axes) {
    const auto proj = [n](const double (*u)[2], double hx, double hy) {
      return hx * std::abs(u[0][0] * n[0] + u[0][1] * n[1]) +
             hy * std::abs(u[1][0] * n[0] + u[1][1] * n[1]);
    };
    const double dist = std::abs(d[0] * n[0] + d[1] * n[1]);
    if (dist > proj(ax, ahx, ahy) + proj(bx, bhx, bhy)) return false;
  }
  return true;
}
}  // namespace detail_footsteps

/// Checks one step: `swing` lands relative to `stance` within the limits, on its own side,
/// without the two sole rectangles overlapping. Returns an empty string or what is wrong.
inline std::string check_step(const FootstepParams& p, const Footstep& stance, const Footstep& swing) {
  if (stance.foot == swing.foot) return "feet do not alternate";
  const Pose2 rel = stance.pose.inverse() * swing.pose;
  const double side = swing.foot == Foot::left ? 1.0 : -1.0;
  const double y = side * rel.y;
  if (rel.x < p.rel_x_min || rel.x > p.rel_x_max) return "step length out of limits";
  if (y < p.rel_y_min || y > p.rel_y_max) return "step width out of limits";
  if (std::abs(rel.yaw) > p.rel_yaw_max) return "step turn out of limits";
  const SoleBox a = sole_box(p, stance.foot), b = sole_box(p, swing.foot);
  if (detail_footsteps::rectangles_overlap(sole_box_pose(p, stance.foot, stance.pose), a.hx, a.hy,
                                           sole_box_pose(p, swing.foot, swing.pose), b.hx, b.hy))
    return "soles overlap";
  return {};
}

namespace detail_footsteps {
template <class FootprintClear>
FootstepResult walk(const std::vector<Pose2>& route, const FootstepParams& p, int density,
                    FootprintClear& footprint_clear) {
  FootstepResult out;
  if (route.size() < 2) return out;
  // Centre poses: route densified so that consecutive centres are one step apart at most.
  std::vector<Pose2> centres{route.front()};
  for (std::size_t i = 1; i < route.size(); ++i) {
    const Pose2 a = route[i - 1], b = route[i];
    const Pose2 rel = a.inverse() * b;
    const double fwd_limit = rel.x >= 0 ? p.max_forward : p.max_backward;
    const double n = std::max({std::abs(rel.x) / fwd_limit, std::abs(rel.y) / p.max_lateral,
                               std::abs(angle_difference(a.yaw, b.yaw)) / p.max_turn});
    const int k = density * std::max(1, static_cast<int>(std::ceil(n - 1e-9)));
    for (int j = 1; j <= k; ++j) {
      const double t = static_cast<double>(j) / k;
      centres.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y),
                         wrap_angle(a.yaw + t * angle_difference(a.yaw, b.yaw))});
    }
  }
  // Lead with the foot on the side the first move goes toward (a sidestep left starts left).
  const Pose2 first = centres.front().inverse() * centres[1];
  Foot swing = (first.y > 1e-6 || (std::abs(first.y) <= 1e-6 && first.yaw >= 0)) ? Foot::left
                                                                                 : Foot::right;
  const Foot stance = swing == Foot::left ? Foot::right : Foot::left;
  Footstep previous{stance, foot_pose(p, stance, centres.front())};
  const auto place = [&](Foot foot, const Pose2& centre) -> bool {
    const Footstep step{foot, foot_pose(p, foot, centre)};
    const std::string where = "footstep " + std::to_string(out.steps.size()) + " (" +
                              foot_name(foot) + "): ";
    if (std::string why = check_step(p, previous, step); !why.empty()) {
      out.failure = where + why;
      return false;
    }
    if (!footprint_clear(foot, step.pose)) {
      out.failure = where + "footprint not clear";
      return false;
    }
    out.steps.push_back(step);
    previous = step;
    return true;
  };
  for (std::size_t i = 1; i < centres.size(); ++i) {
    if (!place(swing, centres[i])) return out;
    swing = swing == Foot::left ? Foot::right : Foot::left;
  }
  place(swing, centres.back());  // square up
  return out;
}
}  // namespace detail_footsteps

/// Plans the footsteps that walk `route` (a polyline of base poses, first = where the robot stands
/// squared up). `footprint_clear(foot, sole_pose)` says whether a sole rectangle at that pose is
/// inside the room and clear of obstacles and enabled force fields.
///
/// The stance centre advances along each segment in increments within the step limits
/// (translation in the heading frame, turn); at each increment the trailing foot swings to its
/// side of the new centre; at the end the trailing foot squares up beside the other.
template <class FootprintClear>
FootstepResult plan_footsteps(const std::vector<Pose2>& route, const FootstepParams& p,
                              FootprintClear&& footprint_clear) {
  // The increments are sized by the limits in each segment's start frame; while the heading turns
  // along a segment the local sidestep drifts, so a walk that breaks a step limit is re-densified
  // (twice, three, four times as many increments) before it is declared infeasible.
  FootstepResult out;
  if (std::string why = footstep_params_problem(p); !why.empty()) {
    out.failure = "footstep parameters: " + why;
    return out;
  }
  for (int density = 1; density <= 4; ++density) {
    out = detail_footsteps::walk(route, p, density, footprint_clear);
    if (out.ok() || out.failure.find("footprint") != std::string::npos) break;
  }
  return out;
}

}  // namespace htamp::walking
