#pragma once
// The generator of grasp seeds (the paper's Fig. 5): Algorithm 1 solved for a grid of hand poses
// over table heights, each from the stance or the previous seed of the same hand. Apart from the
// seed values (seed_store.hpp), so that what stores or reads seeds does not compile the IK.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "htamp/core/pose.hpp"
#include "htamp/core/types.hpp"
#include "htamp/ik/seed_store.hpp"
#include "htamp/ik/stance_check.hpp"
#include "htamp/ik/whole_body_ik.hpp"
#include "htamp/kinematics/concepts.hpp"

namespace htamp::ik {

/// One seed to generate: a hand pose in the robot's planar frame (x forward, y left, z up from the
/// ground, at the root's planar pose).
struct GraspSeedSpec {
  std::string name;
  std::string hand_frame;
  Isometry3 planar_T_hand = Isometry3::Identity();
};

/// Generates grasp seeds with Algorithm 1 (feet free on the ground, `feet`), each from the stance
/// and then from the previously solved seed of the same hand (continuation over heights: give the
/// specs of a hand in order, e.g. from 1.1 m down to 0.6 m). Specs without a solution are skipped.
template <kin::kinematic_model M, analytic_limb_ik Leg, analytic_limb_ik Arm>
SeedStore make_grasp_seeds(const M& model, const HumanoidLimbs<Leg, Arm>& limbs,
                           const StanceConstraints& feet, Index root_frame,
                           const Eigen::Ref<const VectorX>& q_stance,
                           const std::vector<GraspSeedSpec>& specs, WholeBodyIkData<M>& d,
                           const WholeBodyIkParams& p = {}) {
  SeedStore store;
  forward_kinematics(model, d.kin, q_stance);
  const Isometry3 world_T_planar = planar_of(frame_placement(model, d.kin, root_frame)).to_isometry();
  std::vector<std::pair<std::string, VectorX>> last;  // per hand frame: the last solved seed
  for (const GraspSeedSpec& s : specs) {
    StanceConstraints c = feet;
    c.hand = HandConstraint{model.frame_id(s.hand_frame), world_T_planar * s.planar_T_hand};
    std::optional<VectorX> q;
    for (const auto& [hand, ql] : last)
      if (hand == s.hand_frame) q = solve_whole_body_ik_for_grasp(model, limbs, c, ql, d, p);
    if (!q) q = solve_whole_body_ik_for_grasp(model, limbs, c, q_stance, d, p);
    if (!q) continue;
    store.add({s.name, s.hand_frame, *q});
    bool found = false;
    for (auto& [hand, ql] : last)
      if (hand == s.hand_frame) {
        ql = *q;
        found = true;
      }
    if (!found) last.emplace_back(s.hand_frame, *q);
  }
  return store;
}

}  // namespace htamp::ik
