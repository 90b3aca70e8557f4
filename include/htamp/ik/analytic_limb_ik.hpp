#pragma once
// The contract between a closed-form limb solver (a leg, an arm, a toy planar arm) and the generic
// whole-body IK (the paper's Algorithm 1 calls the analytic limb solvers for the feet and the hand).

#include <array>
#include <concepts>
#include <cstddef>
#include <span>

#include "htamp/core/types.hpp"

namespace htamp::ik {

/// A fixed-capacity set of limb solutions: no allocation, so solvers can fill it on the hot path.
/// `N` joints per solution, at most `Capacity` solutions.
template <int N, int Capacity>
struct LimbSolutions {
  using Configuration = Eigen::Matrix<double, N, 1>;
  static constexpr int num_joints = N;
  static constexpr int capacity = Capacity;

  std::array<Configuration, Capacity> q{};
  int count = 0;

  void clear() noexcept { count = 0; }
  bool full() const noexcept { return count >= Capacity; }
  bool empty() const noexcept { return count == 0; }
  int size() const noexcept { return count; }
  /// Appends a solution; false (and nothing stored) when the set is full.
  bool push(const Configuration& c) noexcept {
    if (count >= Capacity) return false;
    q[static_cast<std::size_t>(count++)] = c;
    return true;
  }
  const Configuration& operator[](int i) const noexcept { return q[static_cast<std::size_t>(i)]; }
  Configuration& operator[](int i) noexcept { return q[static_cast<std::size_t>(i)]; }
  const Configuration* begin() const noexcept { return q.data(); }
  const Configuration* end() const noexcept { return q.data() + count; }
};

/// analytic_limb_ik: a closed-form inverse kinematics solver for one limb (a serial chain from a
/// base frame to a tip frame), used generically by the whole-body IK.
///
/// Syntactic requirements (checked below):
///   - `T::num_joints` (> 0), `T::num_parameters` (0 or 1), `T::max_solutions` (> 0);
///   - `T::Configuration` is `Eigen::Matrix<double, num_joints, 1>`;
///   - `T::Solutions` is `LimbSolutions<num_joints, max_solutions>`;
///   - `ik.q_indices()` gives `std::span<const Index, num_joints>`;
///   - `ik.solve(base_T_tip, parameter, out)` returns the number of solutions written to `out`;
///   - `ik.parameter_of(q)`: the parameter value at which configuration `q` is a solution;
///   - `ik.solve_nearest(base_T_tip, seed, q)`: true and the solution nearest `seed` in `q`.
///
/// Semantic requirements:
///   1. Exact: every configuration `solve` returns reproduces `base_T_tip` by the limb's forward
///      kinematics to round-off (documented per model in robots/<name>/).
///   2. Within limits: every returned joint value lies inside its joint's [lower, upper].
///   3. All branches: every in-limit solution (at the given parameter value, when
///      num_parameters == 1) is returned, each once (duplicates closer than round-off merged),
///      up to max_solutions, which bounds the solution count of the model's closed form.
///   4. No allocation, no exception, no NaN on the hot path: `solve`, `parameter_of` and
///      `solve_nearest` write into caller storage only; `out` is cleared first; an unreachable or
///      singular target gives 0 solutions or finite solutions, never NaN.
///   5. `num_parameters == 0`: `parameter` is ignored (and `parameter_of` returns 0).
///      `num_parameters == 1`: the redundancy is one scalar; for every configuration `q` in limits,
///      `solve(fk(q), parameter_of(q), out)` contains `q` (to round-off).
///   6. `solve_nearest` may search the parameter near `parameter_of(seed)` (a bounded number of
///      samples), and returns the solution with the smallest joint-space distance to `seed` among
///      those it found; false when it found none.
///   7. `q_indices()[i]` is the index in the full model's configuration vector of limb joint `i`
///      (or -1 when the limb was built without a full model). Thread safety: the solver is
///      immutable after construction; concurrent const calls are safe.
template <class T>
concept analytic_limb_ik =
    requires(const T& ik, const Isometry3& base_T_tip, double parameter,
             const typename T::Configuration& seed, typename T::Configuration& q,
             typename T::Solutions& out) {
      requires T::num_joints > 0;
      requires T::num_parameters == 0 || T::num_parameters == 1;
      requires T::max_solutions > 0;
      requires std::same_as<typename T::Configuration, Eigen::Matrix<double, T::num_joints, 1>>;
      requires std::same_as<typename T::Solutions, LimbSolutions<T::num_joints, T::max_solutions>>;
      { ik.q_indices() } -> std::convertible_to<std::span<const Index, T::num_joints>>;
      { ik.solve(base_T_tip, parameter, out) } -> std::same_as<int>;
      { ik.parameter_of(seed) } -> std::same_as<double>;
      { ik.solve_nearest(base_T_tip, seed, q) } -> std::same_as<bool>;
    };

/// Index of the solution nearest `seed` (squared joint-space distance); -1 when `sols` is empty.
template <int N, int C>
int nearest_solution(const LimbSolutions<N, C>& sols,
                     const Eigen::Matrix<double, N, 1>& seed) noexcept {
  int best = -1;
  double best_d = 0;
  for (int i = 0; i < sols.count; ++i) {
    const double d = (sols[i] - seed).squaredNorm();
    if (best < 0 || d < best_d) {
      best = i;
      best_d = d;
    }
  }
  return best;
}

}  // namespace htamp::ik
