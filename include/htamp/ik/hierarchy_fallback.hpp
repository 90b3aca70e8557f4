#pragma once
// Algorithm 1 with the paper's priorities behind it: when Algorithm 1 (whole_body_ik.hpp) fails
// with every foot fixed, the prioritized DLS of solve.hpp (level 0 the feet, level 1 the CoM over
// the support polygon's centre, level 2 the hand, each lower level in the null space of the higher
// ones) takes the seed to a posture where the hand's pull no longer lifts the pelvis off the legs'
// reach, and Algorithm 1 starts again from there. Algorithm 1's flat loop solves most targets
// (docs/ik.md); targets far up and out for a robot whose knees cannot straighten further need the
// priorities.

#include <optional>

#include "htamp/constraints/support_polygon.hpp"
#include "htamp/constraints/tsr.hpp"
#include "htamp/ik/solve.hpp"
#include "htamp/ik/stance_check.hpp"
#include "htamp/ik/tasks.hpp"
#include "htamp/ik/whole_body_ik.hpp"

namespace htamp::ik {

struct HierarchyFallbackParams {
  /// Iterations of the prioritized DLS (0 turns the fallback off) and its damping lambda: far from
  /// the solution an undamped step overshoots (docs/ik.md: on the 35 benchmark targets of one
  /// robot that Algorithm 1 alone misses, lambda 1e-6 solves 32 at 100 iterations, 1e-2 all 35
  /// at 60).
  int iterations = 60;
  double damping = 1e-2;
};

/// The fallback's workspace: the three-level problem and the DLS hierarchy's scratch, built on the
/// first fallback for the feet's count and kept (later fallbacks allocate nothing but the result).
struct HierarchyFallbackData {
  IkProblem problem;
  IkData ws;
  VectorX q;
  std::size_t feet = static_cast<std::size_t>(-1);
};

namespace detail {
inline bool all_fixed(const StanceConstraints& c) {
  for (const FootConstraint& f : c.feet)
    if (!(f.region.Bw.array() == 0.0).all()) return false;
  return !c.feet.empty() && c.hand.has_value();
}
}  // namespace detail

/// Algorithm 1 from q_seed; when it fails with every foot fixed (zero TSR bounds) and a hand target,
/// the prioritized hierarchy from q_seed and Algorithm 1 again from its result. Same contract as
/// solve_whole_body_ik_for_grasp: a configuration only when it passes check_stance_constraints.
template <kin::kinematic_model M, analytic_limb_ik Leg, analytic_limb_ik Arm>
std::optional<VectorX> solve_grasp_ik_with_fallback(const M& model, const HumanoidLimbs<Leg, Arm>& limbs,
                                                    const StanceConstraints& c, const Eigen::Ref<const VectorX>& q_seed,
                                                    WholeBodyIkData<M>& d, HierarchyFallbackData& h,
                                                    const WholeBodyIkParams& p = {},
                                                    const SelfCollisionCheck& in_self_collision = {},
                                                    const HierarchyFallbackParams& hp = {}) {
  std::optional<VectorX> q = solve_whole_body_ik_for_grasp(model, limbs, c, q_seed, d, p, in_self_collision);
  if (q || hp.iterations <= 0 || !detail::all_fixed(c)) return q;
  if (h.feet != c.feet.size()) {
    h.problem.levels.assign(3, {});
    h.problem.levels[0].tasks.assign(c.feet.size(), FrameTask{});
    h.problem.levels[1].tasks.assign(1, ComTask{});
    h.problem.levels[2].tasks.assign(1, FrameTask{});
    h.ws = IkData(model, h.problem);
    h.feet = c.feet.size();
  }
  // The feet at their fixed poses, the CoM over the centre of the polygon they make.
  std::array<Isometry3, 8> soles;
  std::array<constraints::SoleRectangle, 8> rects;
  const std::size_t n = std::min<std::size_t>(c.feet.size(), soles.size());
  for (std::size_t i = 0; i < n; ++i) {
    soles[i] = constraints::closest_pose(c.feet[i].region, Isometry3::Identity());
    rects[i] = c.feet[i].sole;
    h.problem.levels[0].tasks[i] = FrameTask{c.feet[i].frame, soles[i]};
  }
  const auto poly = constraints::support_polygon(std::span<const Isometry3>(soles.data(), n),
                                                 std::span<const constraints::SoleRectangle>(rects.data(), n));
  h.problem.levels[1].tasks[0] = ComTask{constraints::centroid(poly)};
  forward_kinematics(model, d.kin, q_seed);  // a grasp region's pose nearest the seed's hand
  h.problem.levels[2].tasks[0] =
      FrameTask{c.hand->frame, hand_goal(*c.hand, frame_placement(model, d.kin, c.hand->frame)), c.hand->mask};
  h.q = q_seed;
  IkParams ip;
  ip.max_iterations = hp.iterations;
  ip.dls.damping = hp.damping;
  solve_ik(model, d.kin, h.problem, h.ws, h.q, ip);
  return solve_whole_body_ik_for_grasp(model, limbs, c, h.q, d, p, in_self_collision);
}

}  // namespace htamp::ik
