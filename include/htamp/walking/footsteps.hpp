#pragma once
// Footsteps along a walking route: the paper's post-processing step (section IV-A). Routes are
// planned for the walking swept volume, which covers both feet in every phase of the gait, so a
// route that clears the world admits this footstep sequence; each footprint is still checked.

#include <algorithm>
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

/// The fewest equal centre increments from a to b (translation and heading interpolated linearly)
/// each within the step limits in the frame of the centre it starts from: forward (or backward)
/// and sideways advance, and turn. A segment that translates while it turns is walked partly
/// sideways, so its count is sized for the worst heading along it, not only a's; 0 between equal
/// poses. The route planner costs walks by these; the footstep planner takes each increment as
/// long as the limits allow, past waypoints (plan_footsteps).
inline int centre_increments(const Pose2& a, const Pose2& b, double forward, double backward, double lateral,
                             double turn);
/// centre_increments before it is rounded up to whole steps: how many of the largest increments
/// the motion takes (0 between equal poses), for comparing motions finer than a step.
inline double centre_increments_real(const Pose2& a, const Pose2& b, double forward, double backward,
                                     double lateral, double turn) {
  const double dx = b.x - a.x, dy = b.y - a.y, d = std::hypot(dx, dy);
  const double dyaw = angle_difference(a.yaw, b.yaw);
  if (d < 1e-9 && std::abs(dyaw) < 1e-9) return 0;
  double n = std::abs(dyaw) / turn;
  if (d >= 1e-9) {
    // The travel direction relative to the heading, psi = phi - theta, over theta in [a, b]: the
    // extremes of cos and |sin| lie at the ends of that interval or at multiples of pi/2 in it.
    const double phi = std::atan2(dy, dx);
    const double hi = wrap_angle(phi - a.yaw), lo = hi - dyaw;
    const double from = std::min(lo, hi), to = std::max(lo, hi);
    double fwd = 0, bwd = 0, side = 0;
    const auto at = [&](double c, double s) {
      fwd = std::max(fwd, c);
      bwd = std::max(bwd, -c);
      side = std::max(side, std::abs(s));
    };
    const auto at_angle = [&](double psi) {
      const auto [s, c] = sin_cos(psi);  // glibc's sin and cos were 2 % of a puzzle run here
      at(c, s);
    };
    at_angle(from);
    at_angle(to);
    // Multiples of pi/2: their cosine and sine exactly.
    for (double m = std::ceil(from / (0.5 * pi)); m * 0.5 * pi < to; m += 1) {
      const int k = static_cast<int>(m) & 3;  // two's complement: -1 & 3 == 3
      at(k == 0 ? 1.0 : k == 2 ? -1.0 : 0.0, k == 1 ? 1.0 : k == 3 ? -1.0 : 0.0);
    }
    n = std::max({n, d * fwd / forward, d * bwd / backward, d * side / lateral});
  }
  return n;
}
inline int centre_increments(const Pose2& a, const Pose2& b, double forward, double backward, double lateral,
                             double turn) {
  const double n = centre_increments_real(a, b, forward, backward, lateral, turn);
  if (n == 0) return 0;
  return std::max(1, static_cast<int>(std::ceil(n - 1e-9)));
}
inline int centre_increments(const Pose2& a, const Pose2& b, const FootstepParams& p) {
  return centre_increments(a, b, p.max_forward, p.max_backward, p.max_lateral, p.max_turn);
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
  const auto [sa, ca] = sin_cos(a.yaw);
  const auto [sb, cb] = sin_cos(b.yaw);
  const double ax[2][2] = {{ca, sa}, {-sa, ca}};
  const double bx[2][2] = {{cb, sb}, {-sb, cb}};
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
inline Pose2 along(const Pose2& a, const Pose2& b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), wrap_angle(a.yaw + t * angle_difference(a.yaw, b.yaw))};
}
}  // namespace detail_footsteps

/// Plans the footsteps that walk `route` (a polyline of base poses, first = where the robot stands
/// squared up). `footprint_clear(foot, sole_pose)` says whether a sole rectangle at that pose is
/// inside the room and clear of obstacles and enabled force fields.
///
/// The stance centre stays on the route and each step takes it as far along the route as one
/// increment within the step limits reaches (centre_increments_real of the chord at most 1), past
/// waypoints where the limits allow: a route rounded in many short chords, or one that turns on
/// the spot after a walk, is not rounded up to whole steps segment by segment (the scenarios'
/// median footsteps 8 to 12 % fewer, docs/walking.md). At each centre the trailing foot swings to
/// its side of it; at the end it squares up beside the other. The feet stand half the stance
/// width beside the centre, so where the heading turns a foot's step differs a little from its
/// centre's (on a turn the soles may meet): a step that breaks a limit is taken a half, a third or a quarter as
/// far before the route is declared infeasible.
template <class FootprintClear>
FootstepResult plan_footsteps(const std::vector<Pose2>& route, const FootstepParams& p,
                              FootprintClear&& footprint_clear) {
  FootstepResult out;
  if (std::string why = footstep_params_problem(p); !why.empty()) {
    out.failure = "footstep parameters: " + why;
    return out;
  }
  if (route.size() < 2) return out;
  // A place on the route: s in [0, n - 1], segment floor(s) at fraction s - floor(s).
  const double end = static_cast<double>(route.size() - 1);
  const auto at = [&](double s) {
    if (s >= end) return route.back();
    const std::size_t i = static_cast<std::size_t>(s);
    return detail_footsteps::along(route[i], route[i + 1], s - static_cast<double>(i));
  };
  const auto increments = [&](const Pose2& from, const Pose2& to) {
    return centre_increments_real(from, to, p.max_forward, p.max_backward, p.max_lateral, p.max_turn);
  };
  // 1e-6 of an increment over the limits is let pass (the validation bounds are looser), so that
  // a walk of whole increments is not left a round-off short of its end.
  const auto within = [&](const Pose2& from, const Pose2& to) { return increments(from, to) <= 1 + 1e-6; };
  // The furthest place one increment from `s` reaches: past every waypoint in reach, then along
  // the first segment whose end is not: exactly on the segment `s` is on where it only walks or
  // only turns (its increments grow linearly along it), else bisected to 2^-30 of it.
  const auto reach = [&](double s) {
    const Pose2 from = at(s);
    const std::size_t on = static_cast<std::size_t>(s);
    std::size_t i = on;
    while (i + 1 < route.size() && within(from, route[i + 1])) ++i;
    if (i + 1 >= route.size()) return end;
    const Pose2 &a = route[i], &b = route[i + 1];
    const double t = s - static_cast<double>(on);
    if (i == on && (std::abs(angle_difference(a.yaw, b.yaw)) < 1e-12 || std::hypot(b.x - a.x, b.y - a.y) < 1e-12))
      return std::min(s + 1 / increments(a, b), static_cast<double>(i + 1));
    double lo = i == on ? t : 0.0, hi = 1;
    for (int k = 0; k < 30; ++k) {
      const double mid = 0.5 * (lo + hi);
      (within(from, detail_footsteps::along(route[i], route[i + 1], mid)) ? lo : hi) = mid;
    }
    return static_cast<double>(i) + lo;
  };
  // Lead with the foot on the side the first move goes toward (a sidestep left starts left).
  const Pose2 lead = route.front().inverse() * at(reach(0));
  Foot swing = (lead.y > 1e-6 || (std::abs(lead.y) <= 1e-6 && lead.yaw >= 0)) ? Foot::left : Foot::right;
  const Foot stance = swing == Foot::left ? Foot::right : Foot::left;
  Footstep previous{stance, foot_pose(p, stance, route.front())};
  bool footprint = false;
  const auto place = [&](Foot foot, const Pose2& centre) -> bool {
    const Footstep step{foot, foot_pose(p, foot, centre)};
    const std::string where = "footstep " + std::to_string(out.steps.size()) + " (" + foot_name(foot) + "): ";
    if (std::string why = check_step(p, previous, step); !why.empty()) {
      out.failure = where + why;
      return false;
    }
    if (!footprint_clear(foot, step.pose)) {
      out.failure = where + "footprint not clear";
      footprint = true;
      return false;
    }
    out.steps.push_back(step);
    previous = step;
    return true;
  };
  // One step per pass, to the route's end; equal poses left at the end take none.
  double s = 0;
  while (s < end) {
    const double next = reach(s);
    if (!(next > s)) {  // no way on (a pose that is not a number): fail, never loop; positive limits reach further
      out.failure = "footstep " + std::to_string(out.steps.size()) + ": no progress along the route";
      return out;
    }
    if (next >= end && increments(at(s), route.back()) < 1e-12)
      break;  // only equal poses remain
    bool ok = false;
    double taken = next;
    for (int shorter = 1; shorter <= 4 && !ok && !footprint; ++shorter) {
      taken = shorter == 1 ? next : s + (next - s) / shorter;
      ok = place(swing, at(taken));
    }
    if (!ok) return out;
    out.failure.clear();
    s = taken;
    swing = swing == Foot::left ? Foot::right : Foot::left;
  }
  place(swing, route.back());  // square up
  return out;
}

}  // namespace htamp::walking
