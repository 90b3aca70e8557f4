#pragma once
// Algorithm 2 of the paper (FindGraspingConfiguration): localized whole-body IK. From a seed, solve
// first for what the stance and balance depend on (the hand's height, roll and pitch, with the
// seed's own x, y and yaw), then slide and turn the whole robot in x, y and yaw so that the hand
// meets the target, then solve once more. Valid for feet free in x, y and yaw (grasping
// configurations); returns only configurations that pass check_stance_constraints.

#include <cmath>
#include <optional>

#include "htamp/config.hpp"
#include "htamp/core/pose.hpp"
#include "htamp/core/random.hpp"
#include "htamp/core/types.hpp"
#include "htamp/ik/seed_store.hpp"
#include "htamp/ik/stance_check.hpp"
#include "htamp/ik/whole_body_ik.hpp"

namespace htamp::ik {

struct GraspingParams {
  WholeBodyIkParams ik{};
  /// RandomizedPerturbation (Alg. 2 l. 3): each joint += N(0, sigma), clamped [rad or m].
  double perturbation = 0.02;
  /// Perturbed restarts from the same seed (the paper makes one; the samplers call it again).
  int attempts = 1;
};

/// The hand pose with z, roll and pitch of `world_T_grasp` and x, y, yaw of `world_T_hand`
/// (Alg. 2 l. 4-8: SetTranslationZ, SetRotationXY). Roll/pitch/yaw are ZYX: R = Rz Ry Rx.
inline Isometry3 with_height_roll_pitch_of(const Isometry3& world_T_hand, const Isometry3& world_T_grasp) {
  Isometry3 T = world_T_hand;
  T.translation().z() = world_T_grasp.translation().z();
  const double dyaw = yaw_of(world_T_hand.linear()) - yaw_of(world_T_grasp.linear());
  T.linear() = Eigen::AngleAxisd(dyaw, Vector3::UnitZ()).toRotationMatrix() * world_T_grasp.linear();
  return T;
}

/// Moves the floating base by the world-frame transform world_T_new_world (Alg. 2 l. 14-16:
/// T_root <- D T_root), through integrate with v = [p' - p; log(R_D); 0].
template <floating_base_model M>
void move_root(const M& model, typename M::Data& data, Eigen::Ref<VectorX> q, const Isometry3& D,
               Index root_frame, VectorX& v_scratch) {
  forward_kinematics(model, data, q);
  const Isometry3 world_T_root = frame_placement(model, data, root_frame);
  v_scratch.setZero(model.nv());
  v_scratch.template head<3>() = D * world_T_root.translation() - world_T_root.translation();
  v_scratch.template segment<3>(3) = log_so3(D.linear());
  // integrate: p += v_lin, R = exp(omega) R; so p' = D p and R' = R_D R, i.e. T' = D T.
  integrate(model, q, v_scratch, q);
}

/// Algorithm 2 (FindGraspingConfiguration) from one seed. `c.hand` (the grasp) must be set; the
/// feet of `c` should leave x, y and yaw free (the root is moved). `root_frame`: the frame of the
/// floating base (its pose is q's base pose; e.g. the pelvis link). Returns a configuration only when
/// it passes check_stance_constraints(model, c, q, in_self_collision).
template <floating_base_model M, analytic_limb_ik Leg, analytic_limb_ik Arm>
std::optional<VectorX> find_grasping_configuration(const M& model, const HumanoidLimbs<Leg, Arm>& limbs,
                                                   const StanceConstraints& c, Index root_frame,
                                                   const Eigen::Ref<const VectorX>& q_seed, Rng& rng,
                                                   WholeBodyIkData<M>& d, const GraspingParams& p = {},
                                                   const SelfCollisionCheck& in_self_collision = {}) {
  HTAMP_CHECK(c.hand.has_value(), "find_grasping_configuration: no hand target");
  HTAMP_CHECK(model.has_floating_base(), "find_grasping_configuration: needs a floating base");
  const Isometry3 world_T_grasp = c.hand->world_T_target;
  const Index off = model.nq() - model.nv();
  VectorX v(model.nv());
  for (int attempt = 0; attempt < std::max(1, p.attempts); ++attempt) {
    VectorX q = q_seed;  // l. 2: GetSeedConfiguration (the caller's, e.g. from a SeedStore)
    // l. 3: RandomizedPerturbation of the joints (the base stays; its x, y, yaw are re-solved).
    if (p.perturbation > 0)
      for (Index i = 6; i < model.nv(); ++i) q[i + off] += p.perturbation * normal(rng);
    clamp_to_limits(model, q);
    // l. 4-8: the hand target with the grasp's height, roll and pitch, the seed hand's x, y, yaw.
    forward_kinematics(model, d.kin, q);
    // The local target is one pose, even for a grasp region (the region returns at l. 17).
    StanceConstraints local;
    local.feet = c.feet;
    local.tolerances = c.tolerances;
    local.hand = HandConstraint{
        c.hand->frame, with_height_roll_pitch_of(frame_placement(model, d.kin, c.hand->frame), world_T_grasp),
        c.hand->mask};
    // l. 9-12: solve the local problem (no collision check yet: the final solve checks).
    auto q1 = solve_whole_body_ik_for_grasp(model, limbs, local, q, d, p.ik);
    if (!q1) continue;  // l. 10-11: failure to converge
    // l. 13-16: move the root so that the hand meets the grasp: T_root <- T_grasp T_hand^-1 T_root.
    forward_kinematics(model, d.kin, *q1);
    const Isometry3 D = world_T_grasp * frame_placement(model, d.kin, c.hand->frame).inverse();
    move_root(model, d.kin, *q1, D, root_frame, v);
    // l. 17: wash away what the move left (numerical imprecision, a D not purely planar).
    auto q2 = solve_whole_body_ik_for_grasp(model, limbs, c, *q1, d, p.ik, in_self_collision);
    if (q2) return q2;
  }
  return std::nullopt;
}

/// Algorithm 2 with GetSeedConfiguration (l. 2) from a seed store: the `max_seeds` seeds of the
/// hand's frame nearest the grasp (SeedStore::ranked), tried in that order.
template <floating_base_model M, analytic_limb_ik Leg, analytic_limb_ik Arm>
std::optional<VectorX> find_grasping_configuration(const M& model, const HumanoidLimbs<Leg, Arm>& limbs,
                                                   const StanceConstraints& c, Index root_frame,
                                                   const SeedStore& seeds, std::string_view hand_frame,
                                                   Rng& rng, WholeBodyIkData<M>& d,
                                                   const GraspingParams& p = {},
                                                   const SelfCollisionCheck& in_self_collision = {},
                                                   int max_seeds = 3) {
  HTAMP_CHECK(c.hand.has_value(), "find_grasping_configuration: no hand target");
  const auto ranked = seeds.ranked(model, d.kin, hand_frame, c.hand->world_T_target);
  int tried = 0;
  for (const Seed* s : ranked) {
    if (tried++ >= max_seeds) break;
    auto q = find_grasping_configuration(model, limbs, c, root_frame, s->q, rng, d, p, in_self_collision);
    if (q) return q;
  }
  return std::nullopt;
}

}  // namespace htamp::ik
