#pragma once
// The seed file (htamp-seeds/1): a SeedStore of Algorithm 2's seeds saved as JSON, so that seeds
// generated once persist between runs, and read back with every field checked. The IK itself
// (ik/seed_store.hpp) takes seeds as values and knows no file format.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "htamp/config.hpp"
#include "htamp/core/types.hpp"
#include "htamp/ik/seed_store.hpp"
#include "htamp/kinematics/concepts.hpp"

namespace htamp::io {

inline constexpr std::string_view seeds_format = "htamp-seeds/1";

/// A malformed or unreadable seed file. what() names the file and what was wrong.
class SeedFileError : public Error {
 public:
  SeedFileError(std::string path, const std::string& problem)
      : Error("htamp: seed file '" + path + "': " + problem), path_(std::move(path)) {}
  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
};

/// The store as htamp-seeds/1 JSON text.
HTAMP_DECL std::string seeds_to_json(const ik::SeedStore& store);

/// Writes the store to `path`. Throws SeedFileError when the file cannot be written.
HTAMP_DECL void save_seeds(const ik::SeedStore& store, const std::string& path);

/// Parses htamp-seeds/1 text; `path` only names the source in errors. When `expected_nq` >= 0
/// every q must have that size. Throws SeedFileError naming the seed and the field.
HTAMP_DECL ik::SeedStore parse_seeds(const std::string& text, const std::string& path, Index expected_nq = -1);

/// Reads a file written by save_seeds. Throws SeedFileError naming the file and the problem.
HTAMP_DECL ik::SeedStore load_seeds(const std::string& path, Index expected_nq = -1);

/// Checks a loaded store against the model it is for: every q has the model's size and every
/// hand_frame is a frame of it; when `hand_frame` is given, at least one seed is for that hand.
/// Throws SeedFileError naming `path`, the seed and the field.
template <kin::kinematic_model M>
void check_seeds_against(const ik::SeedStore& store, const M& model, const std::string& path,
                         std::string_view hand_frame = {}) {
  bool for_hand = hand_frame.empty();
  std::size_t k = 0;
  for (const ik::Seed& s : store.seeds()) {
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

}  // namespace htamp::io

#if HTAMP_HEADER_ONLY
#include "htamp/io/seeds.ipp"
#endif
