#pragma once
// Seed configurations for Algorithm 2 (the paper's section IV-B.2): named whole-body configurations,
// picked by how near the seed's hand is to a target in what the stance depends on (height and tilt;
// x, y and yaw are re-solved by Algorithm 2), saved to and loaded from a JSON file so that they
// persist between runs. Also the generator of a grid of grasp seeds over table heights (Fig. 5).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "htamp/config.hpp"
#include "htamp/core/pose.hpp"
#include "htamp/core/types.hpp"
#include "htamp/ik/stance_check.hpp"
#include "htamp/ik/whole_body_ik.hpp"
#include "htamp/kinematics/concepts.hpp"

namespace htamp::ik {

/// A malformed or unreadable seed file. what() names the file and what was wrong.
class SeedFileError : public Error {
 public:
  SeedFileError(std::string path, const std::string& problem)
      : Error("htamp: seed file '" + path + "': " + problem), path_(std::move(path)) {}
  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
};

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
  static constexpr std::string_view format = "htamp-seeds/1";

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

  std::string to_json() const {
    nlohmann::json j;
    j["format"] = format;
    j["seeds"] = nlohmann::json::array();
    for (const Seed& s : seeds_)
      j["seeds"].push_back({{"name", s.name},
                            {"hand_frame", s.hand_frame},
                            {"q", std::vector<double>(s.q.data(), s.q.data() + s.q.size())}});
    return j.dump(1);
  }

  /// Writes the store as JSON. Throws SeedFileError when the file cannot be written.
  void save(const std::string& path) const {
    std::ofstream out(path, std::ios::trunc);
    if (!out) throw SeedFileError(path, "cannot open for writing");
    out.precision(17);
    out << to_json() << '\n';
    if (!out) throw SeedFileError(path, "write failed");
  }

  /// Parses JSON text; `path` only names the source in errors. When `expected_nq` >= 0 every q must
  /// have that size. Throws SeedFileError.
  static SeedStore from_json(const std::string& text, const std::string& path, Index expected_nq = -1) {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
      throw SeedFileError(path, std::string("not valid JSON (") + e.what() + ")");
    }
    if (!j.is_object()) throw SeedFileError(path, "the top level is not an object");
    if (!j.contains("format") || !j["format"].is_string() || j["format"].get<std::string>() != format)
      throw SeedFileError(path, "\"format\" is not \"" + std::string(format) + "\"");
    if (!j.contains("seeds") || !j["seeds"].is_array()) throw SeedFileError(path, "no \"seeds\" array");
    SeedStore store;
    Index nq = expected_nq;
    std::size_t k = 0;
    for (const auto& e : j["seeds"]) {
      const std::string where = "seed " + std::to_string(k++);
      if (!e.is_object()) throw SeedFileError(path, where + " is not an object");
      if (!e.contains("name") || !e["name"].is_string() || e["name"].get<std::string>().empty())
        throw SeedFileError(path, where + ": \"name\" missing or not a non-empty string");
      const std::string name = e["name"].get<std::string>();
      const std::string w = where + " ('" + name + "')";
      if (store.find(name)) throw SeedFileError(path, w + ": duplicate name");
      if (!e.contains("hand_frame") || !e["hand_frame"].is_string())
        throw SeedFileError(path, w + ": \"hand_frame\" missing or not a string");
      if (!e.contains("q") || !e["q"].is_array() || e["q"].empty())
        throw SeedFileError(path, w + ": \"q\" missing or not a non-empty array");
      const auto& qa = e["q"];
      VectorX q(static_cast<Index>(qa.size()));
      for (std::size_t i = 0; i < qa.size(); ++i) {
        if (!qa[i].is_number()) throw SeedFileError(path, w + ": q[" + std::to_string(i) + "] is not a number");
        q[static_cast<Index>(i)] = qa[i].get<double>();
        if (!std::isfinite(q[static_cast<Index>(i)]))
          throw SeedFileError(path, w + ": q[" + std::to_string(i) + "] is not finite");
      }
      if (nq < 0) nq = q.size();
      if (q.size() != nq)
        throw SeedFileError(path, w + ": q has " + std::to_string(q.size()) + " entries, expected " +
                                      std::to_string(nq));
      store.seeds_.push_back({name, e["hand_frame"].get<std::string>(), std::move(q)});
    }
    return store;
  }

  /// Reads a file written by save(). Throws SeedFileError naming the file and the problem.
  static SeedStore load(const std::string& path, Index expected_nq = -1) {
    std::ifstream in(path);
    if (!in) throw SeedFileError(path, "cannot open for reading");
    std::ostringstream ss;
    ss << in.rdbuf();
    return from_json(ss.str(), path, expected_nq);
  }

 private:
  std::vector<Seed> seeds_;
};

/// Checks a loaded store against the model it is for: every q has the model's size and every
/// hand_frame is a frame of it; when `hand_frame` is given, at least one seed is for that hand.
/// Throws SeedFileError naming `path`, the seed and the field.
template <kin::kinematic_model M>
void check_seeds_against(const SeedStore& store, const M& model, const std::string& path,
                         std::string_view hand_frame = {}) {
  bool for_hand = hand_frame.empty();
  std::size_t k = 0;
  for (const Seed& s : store.seeds()) {
    const std::string w = "seed " + std::to_string(k++) + " ('" + s.name + "')";
    if (s.q.size() != model.nq())
      throw SeedFileError(path, w + ": q has " + std::to_string(s.q.size()) + " entries, the model has nq = " +
                                    std::to_string(model.nq()));
    for (Index i = 0; i < s.q.size(); ++i)
      if (s.q[i] < model.lower_limits()[i] - 1e-6 || s.q[i] > model.upper_limits()[i] + 1e-6)
      {
        char text[96];
        std::snprintf(text, sizeof text, "] = %.6g is outside the joint limits [%.6g, %.6g]", s.q[i],
                      model.lower_limits()[i], model.upper_limits()[i]);
        throw SeedFileError(path, w + ": q[" + std::to_string(i) + text);
      }
    bool is_frame = true;
    try {
      (void)model.frame_id(s.hand_frame);  // the concept's lookup throws for an unknown name
    } catch (const std::exception&) {
      is_frame = false;
    }
    if (!is_frame) throw SeedFileError(path, w + ": hand_frame '" + s.hand_frame + "' is not a frame of the model");
    // A model that can tell a configuration from a vector of numbers (kin::is_configuration: a base
    // quaternion of unit length) checks each seed with it.
    if constexpr (requires { { is_configuration(model, s.q) } -> std::convertible_to<bool>; }) {
      if (!is_configuration(model, s.q))
        throw SeedFileError(path, w + ": q is not a configuration of the model (is its base quaternion of unit length?)");
    }
    if (s.hand_frame == hand_frame) for_hand = true;
  }
  if (!for_hand) throw SeedFileError(path, "no seed has hand_frame '" + std::string(hand_frame) + "' (the hand that manipulates)");
}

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
