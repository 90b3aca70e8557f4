#pragma once
// Seed configurations for Algorithm 2 (the paper's section IV-B.2): named whole-body configurations,
// picked by how near the seed's hand is to a target in what the stance depends on (height and tilt;
// x, y and yaw are re-solved by Algorithm 2). Values only: the generator of grasp seeds over table
// heights (Fig. 5) is ik/grasp_seeds.hpp. The IK takes seeds as values; their file (htamp-seeds/1)
// is read and written by io/seeds.hpp.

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

}  // namespace htamp::ik
