#pragma once
// The seed file (htamp-seeds/1): a SeedStore of Algorithm 2's seeds saved as JSON, so that seeds
// generated once persist between runs, and read back with every field checked. The IK itself
// (ik/seed_store.hpp) takes seeds as values and knows no file format.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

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
inline std::string seeds_to_json(const ik::SeedStore& store) {
  nlohmann::json j;
  j["format"] = seeds_format;
  j["seeds"] = nlohmann::json::array();
  for (const ik::Seed& s : store.seeds())
    j["seeds"].push_back({{"name", s.name},
                          {"hand_frame", s.hand_frame},
                          {"q", std::vector<double>(s.q.data(), s.q.data() + s.q.size())}});
  return j.dump(1);
}

/// Writes the store to `path`. Throws SeedFileError when the file cannot be written.
inline void save_seeds(const ik::SeedStore& store, const std::string& path) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw SeedFileError(path, "cannot open for writing");
  out << seeds_to_json(store) << '\n';
  if (!out) throw SeedFileError(path, "write failed");
}

/// Parses htamp-seeds/1 text; `path` only names the source in errors. When `expected_nq` >= 0
/// every q must have that size. Throws SeedFileError naming the seed and the field.
inline ik::SeedStore parse_seeds(const std::string& text, const std::string& path, Index expected_nq = -1) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw SeedFileError(path, std::string("not valid JSON (") + e.what() + ")");
  }
  if (!j.is_object()) throw SeedFileError(path, "the top level is not an object");
  if (!j.contains("format") || !j["format"].is_string() || j["format"].get<std::string>() != seeds_format)
    throw SeedFileError(path, "\"format\" is not \"" + std::string(seeds_format) + "\"");
  if (!j.contains("seeds") || !j["seeds"].is_array()) throw SeedFileError(path, "no \"seeds\" array");
  ik::SeedStore store;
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
    store.add({name, e["hand_frame"].get<std::string>(), std::move(q)});
  }
  return store;
}

/// Reads a file written by save_seeds. Throws SeedFileError naming the file and the problem.
inline ik::SeedStore load_seeds(const std::string& path, Index expected_nq = -1) {
  std::ifstream in(path);
  if (!in) throw SeedFileError(path, "cannot open for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_seeds(ss.str(), path, expected_nq);
}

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
