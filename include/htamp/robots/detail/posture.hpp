#pragma once
// What the bundled robots' model headers share: where the bundled data lives, setting named
// joints, and standing a posture on the floor.

#include <array>
#include <cstdlib>
#include <string>
#include <string_view>

#include "htamp/config.hpp"
#include "htamp/core/types.hpp"
#include "htamp/kinematics/algorithms.hpp"
#include "htamp/kinematics/model.hpp"

#ifndef HTAMP_DATA_DIR
#define HTAMP_DATA_DIR "data"
#endif

namespace htamp::robots::detail {

/// Directory of the bundled data: $HTAMP_DATA_DIR when set, else the compiled-in HTAMP_DATA_DIR.
inline std::string data_dir() {
  const char* env = std::getenv("HTAMP_DATA_DIR");
  return (env && *env) ? std::string(env) : std::string(HTAMP_DATA_DIR);
}

/// Sets the named joints of q (by joint name) to the given values.
template <std::size_t N>
inline void set_joints(const kin::Model& model, Eigen::Ref<VectorX> q, const std::array<std::string_view, N>& names,
                       const std::array<double, N>& values) {
  for (std::size_t i = 0; i < N; ++i) q[model.idx_q(names[i])] = values[i];
}

/// Raises or lowers the floating base of q so that the two sole frames' mean height is z = 0
/// (computed by forward kinematics).
HTAMP_DECL void stand_on_floor(const kin::Model& model, VectorX& q, std::string_view left_sole, std::string_view right_sole);

}  // namespace htamp::robots::detail

#if HTAMP_HEADER_ONLY
#include "htamp/robots/detail/posture.ipp"
#endif
