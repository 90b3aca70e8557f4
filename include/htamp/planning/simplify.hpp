#pragma once
// Path smoothing: waypoint reduction and random shortcuts. Every edge a smoothing step adds goes
// through the motion validator first, so a smoothed path is valid at the validator's resolution.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "htamp/core/random.hpp"
#include "htamp/core/stop.hpp"
#include "htamp/planning/concepts.hpp"
#include "htamp/planning/path.hpp"

namespace htamp::plan {

struct SimplifyParams {
  std::size_t shortcut_attempts = 100;  ///< random shortcut tries
  bool reduce_vertices = true;          ///< greedy waypoint removal before and after shortcuts
};

struct SimplifyStats {
  std::size_t removed_vertices = 0;
  std::size_t shortcuts = 0;  ///< accepted random shortcuts
  std::size_t state_checks = 0;
};

/// Greedy waypoint reduction: drops path[i+1] whenever path[i] -> path[i+2] is a valid motion.
/// Returns the number of states removed. Endpoints are kept.
template <state_space Space, motion_validator<Space> Validator>
std::size_t reduce_vertices(const Space&, Validator& validator,
                            std::vector<typename Space::State>& path) {
  if (path.size() < 3) return 0;
  std::size_t keep = 0;  // path[0..keep] is the reduced prefix
  for (std::size_t j = 2; j < path.size(); ++j) {
    // Try to skip the last kept candidate path[j-1].
    if (!validator.check_motion(path[keep], path[j])) path[++keep] = path[j - 1];
  }
  path[++keep] = path.back();
  const std::size_t removed = path.size() - (keep + 1);
  path.resize(keep + 1);
  return removed;
}

/// Random shortcuts: picks two points uniformly by arc length on different edges and, when the
/// three new edges (into, across and out of the shortcut) all validate and the path gets shorter,
/// replaces the section between them. Returns the number of shortcuts taken. `cum` is scratch
/// (cumulative arc length): pass the same vector each time and, once it and `path` have their
/// capacity, shortcutting does not allocate. Stops early when `stop` fires (polled per attempt).
template <state_space Space, motion_validator<Space> Validator>
std::size_t shortcut_path(const Space& space, Validator& validator,
                          std::vector<typename Space::State>& path, Rng& rng,
                          std::size_t attempts, const StopCondition& stop,
                          std::vector<double>& cum) {
  using State = typename Space::State;
  std::size_t taken = 0;
  State a{}, b{};
  for (std::size_t k = 0; k < attempts && path.size() >= 3 && !stop.should_stop(k); ++k) {
    cum.assign(1, 0.0);
    for (std::size_t i = 1; i < path.size(); ++i)
      cum.push_back(cum.back() + space.distance(path[i - 1], path[i]));
    const double total = cum.back();
    if (!(total > 0)) break;
    double s1 = uniform(rng, 0.0, total), s2 = uniform(rng, 0.0, total);
    if (s1 > s2) std::swap(s1, s2);
    // Edge i holds arc length [cum[i], cum[i+1]).
    const auto edge_of = [&](double s) {
      const auto it = std::upper_bound(cum.begin(), cum.end(), s);
      return std::min<std::size_t>(static_cast<std::size_t>(it - cum.begin()) - 1,
                                   path.size() - 2);
    };
    const std::size_t i = edge_of(s1), j = edge_of(s2);
    if (i == j) continue;  // one straight edge already
    const double li = cum[i + 1] - cum[i], lj = cum[j + 1] - cum[j];
    space.interpolate(path[i], path[i + 1], li > 0 ? (s1 - cum[i]) / li : 0.0, a);
    space.interpolate(path[j], path[j + 1], lj > 0 ? (s2 - cum[j]) / lj : 0.0, b);
    const double before = cum[j + 1] - cum[i];
    const double after =
        space.distance(path[i], a) + space.distance(a, b) + space.distance(b, path[j + 1]);
    if (!(after < before - 1e-12 * std::max(1.0, before))) continue;
    // The new edge a -> b first: it is the one that usually fails; the two pieces of old edges
    // (path[i] -> a, b -> path[j+1]) nearly always pass and are checked only then.
    if (!validator.check_motion(a, b) || !validator.check_motion(path[i], a) ||
        !validator.check_motion(b, path[j + 1]))
      continue;
    // path[0..i], a, b, path[j+1..]: the j - i states path[i+1..j] give way to two.
    path[i + 1] = a;
    if (j == i + 1)
      path.insert(path.begin() + static_cast<std::ptrdiff_t>(i + 2), b);
    else {
      path[i + 2] = b;
      path.erase(path.begin() + static_cast<std::ptrdiff_t>(i + 3),
                 path.begin() + static_cast<std::ptrdiff_t>(j + 1));
    }
    ++taken;
  }
  return taken;
}

/// As above, with its own scratch.
template <state_space Space, motion_validator<Space> Validator>
std::size_t shortcut_path(const Space& space, Validator& validator,
                          std::vector<typename Space::State>& path, Rng& rng,
                          std::size_t attempts, const StopCondition& stop = {}) {
  std::vector<double> cum;
  return shortcut_path(space, validator, path, rng, attempts, stop, cum);
}

/// Waypoint reduction, random shortcuts, waypoint reduction again.
template <state_space Space, motion_validator<Space> Validator>
SimplifyStats simplify_path(const Space& space, Validator& validator,
                            std::vector<typename Space::State>& path, Rng& rng,
                            const SimplifyParams& params = {}, const StopCondition& stop = {}) {
  SimplifyStats st;
  const std::size_t checks0 = validator.checks();
  if (params.reduce_vertices) st.removed_vertices += reduce_vertices(space, validator, path);
  st.shortcuts = shortcut_path(space, validator, path, rng, params.shortcut_attempts, stop);
  if (params.reduce_vertices) st.removed_vertices += reduce_vertices(space, validator, path);
  st.state_checks = validator.checks() - checks0;
  return st;
}

}  // namespace htamp::plan
