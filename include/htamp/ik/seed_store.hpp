#pragma once
// Seed configurations for Algorithm 2 (the paper's section IV-B.2): named whole-body configurations,
// picked by how near the seed's hand is to a target in what the stance depends on (height and tilt;
// x, y and yaw are re-solved by Algorithm 2). Also the generator of a grid of grasp seeds over table
// heights (Fig. 5). The IK takes seeds as values; their file (htamp-seeds/1) is read and written by
// io/seeds.hpp.

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "htamp/config.hpp"
#include "htamp/core/pose.hpp"
#include "htamp/core/types.hpp"
#include "htamp/ik/stance_check.hpp"
#include "htamp/ik/whole_body_ik.hpp"
#include "htamp/kinematics/concepts.hpp"

namespace htamp::ik {

/// One seed: a whole configuration meant for grasps with the hand `hand_frame` (a frame name).
struct Seed {
  std::string name;
  std::string hand_frame;
  VectorX q;
};

/// How near a seed's hand pose is to a target, ignoring x, y and yaw: |dz| + angle_weight * the
/// angle between the two frames' views of world up (their tilt).
inline double seed_distance(const Isometry3& world_T_hand, const Isometry3& world_T_target,
                            double angle_weight = 0.2) {
  const Vector3 up_h = world_T_hand.linear().transpose() * Vector3::UnitZ();
  const Vector3 up_t = world_T_target.linear().transpose() * Vector3::UnitZ();
  const double ang = std::atan2(up_h.cross(up_t).norm(), up_h.dot(up_t));
  return std::abs(world_T_hand.translation().z() - world_T_target.translation().z()) + angle_weight * ang;
}

class SeedStore {
 public:
  /// Adds a seed, replacing one of the same name.
  void add(Seed s) {
    HTAMP_CHECK(!s.name.empty(), "SeedStore::add: a seed needs a name");
    HTAMP_CHECK(s.q.allFinite(), "SeedStore::add: seed '" + s.name + "' is not finite");
    for (Seed& x : seeds_)
      if (x.name == s.name) {
        x = std::move(s);
        return;
      }
    seeds_.push_back(std::move(s));
  }
  bool remove(std::string_view name) {
    const auto it = std::find_if(seeds_.begin(), seeds_.end(), [&](const Seed& s) { return s.name == name; });
    if (it == seeds_.end()) return false;
    seeds_.erase(it);
    return true;
  }
  const Seed* find(std::string_view name) const {
    for (const Seed& s : seeds_)
      if (s.name == name) return &s;
    return nullptr;
  }
  const std::vector<Seed>& seeds() const noexcept { return seeds_; }
  std::size_t size() const noexcept { return seeds_.size(); }
  bool empty() const noexcept { return seeds_.empty(); }

  /// The seeds for `hand_frame`, nearest first by seed_distance of their hand to the target.
  /// Seeds whose q does not fit the model are skipped.
  template <kin::kinematic_model M>
  std::vector<const Seed*> ranked(const M& model, typename M::Data& data, std::string_view hand_frame,
                                  const Isometry3& world_T_target, double angle_weight = 0.2) const {
    std::vector<std::pair<double, const Seed*>> scored;
    const Index f = model.frame_id(std::string(hand_frame));
    for (const Seed& s : seeds_) {
      if (s.hand_frame != hand_frame || s.q.size() != model.nq()) continue;
      forward_kinematics(model, data, s.q);
      scored.emplace_back(seed_distance(frame_placement(model, data, f), world_T_target, angle_weight), &s);
    }
    std::stable_sort(scored.begin(), scored.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<const Seed*> out;
    out.reserve(scored.size());
    for (const auto& x : scored) out.push_back(x.second);
    return out;
  }

 private:
  std::vector<Seed> seeds_;
};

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
