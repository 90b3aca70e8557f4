#pragma once
// Closed-form IK of a 7-joint arm with a spherical shoulder, an elbow (offsets allowed) and a
// spherical wrist, with the shoulder's third joint as the explicit redundancy parameter
// (docs/limb-ik.md says why).

#include <algorithm>
#include <array>
#include <span>

#include "htamp/config.hpp"
#include "htamp/core/types.hpp"
#include "htamp/ik/analytic_limb_ik.hpp"
#include "htamp/ik/limb/chain.hpp"
#include "htamp/ik/limb/poe.hpp"

namespace htamp::ik {

/// How SphericalArmIk::solve_nearest searches the parameter: the seed's own shoulder yaw, then
/// `samples_each_side` values on each side of it, `step` apart (skipping those out of limits).
struct ArmParameterSearch {
  int samples_each_side = 4;
  double step = 0.1;  ///< [rad]
};

/// The arm solver. Requires of the chain (checked at construction, htamp::Error otherwise):
/// 7 revolute joints; axes 0, 1, 2 meet in one point (shoulder centre S); axes 4, 5, 6 meet in one
/// point (wrist centre W); axes 0/1, 4/5 and 5/6 not parallel. Elbow offsets, link lengths and
/// fixed rotations are taken exactly as the chain has them.
///
/// Parameter: q[2], the shoulder yaw. With it fixed (g = base_T_palm * base_T_palm(0)^-1):
///   elbow:    |g W - S| = |E3 W - S|                  -> up to 2 angles (subproblem 3)
///   shoulder: E0 E1 (E2 E3 W) = g W                  -> up to 2 pairs  (subproblem 2)
///   wrist:    E4 E5 E6 = (E0 E1 E2 E3)^-1 g, on a point of axis 6 -> up to 2 pairs, then the
///             wrist roll from the residual rotation (subproblems 2 and 1).
class SphericalArmIk {
 public:
  static constexpr int num_joints = 7;
  static constexpr int num_parameters = 1;
  static constexpr int max_solutions = 8;
  /// The joint whose value is the parameter.
  static constexpr int parameter_joint = 2;
  using Configuration = Eigen::Matrix<double, 7, 1>;
  using Solutions = LimbSolutions<7, 8>;

  explicit SphericalArmIk(const LimbChain& chain, ArmParameterSearch search = {})
      : limb_(chain), search_(search) {
    double d_s = 0, d_w = 0;
    const std::array<poe::AxisLine, 3> sh{limb_.axis(0), limb_.axis(1), limb_.axis(2)};
    const std::array<poe::AxisLine, 3> wr{limb_.axis(4), limb_.axis(5), limb_.axis(6)};
    shoulder_ = poe::common_point(sh, d_s);
    wrist_ = poe::common_point(wr, d_w);
    HTAMP_CHECK(d_s <= 1e-9, "SphericalArmIk: the shoulder axes of '" + chain.tip_frame + "' do not meet");
    HTAMP_CHECK(d_w <= 1e-9, "SphericalArmIk: the wrist axes of '" + chain.tip_frame + "' do not meet");
    const auto not_parallel = [](const poe::AxisLine& a, const poe::AxisLine& b) {
      return a.w.cross(b.w).norm() > 1e-6;
    };
    HTAMP_CHECK(not_parallel(limb_.axis(0), limb_.axis(1)) &&
                    not_parallel(limb_.axis(4), limb_.axis(5)) &&
                    not_parallel(limb_.axis(5), limb_.axis(6)),
                "SphericalArmIk: parallel shoulder or wrist axes in '" + chain.tip_frame + "'");
    HTAMP_CHECK(search_.samples_each_side >= 0 && search_.step > 0,
                "SphericalArmIk: bad parameter search settings");
  }

  std::span<const Index, 7> q_indices() const noexcept {
    return std::span<const Index, 7>(limb_.q_indices);
  }
  /// Shoulder and wrist centres (at q = 0), in the base frame.
  const Vector3& shoulder_centre() const noexcept { return shoulder_; }
  const Vector3& wrist_centre() const noexcept { return wrist_; }
  double lower(int i) const noexcept { return limb_.lower[static_cast<std::size_t>(i)]; }
  double upper(int i) const noexcept { return limb_.upper[static_cast<std::size_t>(i)]; }
  const ArmParameterSearch& search() const noexcept { return search_; }

  /// base_T_palm at q (the solver's own forward kinematics).
  Isometry3 forward(const Configuration& q) const noexcept {
    return limb_.forward_rigid(q).isometry();
  }

  /// Every in-limit solution for base_T_palm with shoulder yaw q[2] = `shoulder_yaw`, into `out`
  /// (cleared first); returns the count. 0 when `shoulder_yaw` is outside its limits.
  int solve(const Isometry3& base_T_palm, double shoulder_yaw, Solutions& out) const noexcept {
    out.clear();
    // The parameter is a joint value as given: not wrapped by 2 pi, only clamped by round-off.
    constexpr double tol = 1e-10;
    const double lo = limb_.lower[parameter_joint], hi = limb_.upper[parameter_joint];
    if (!(shoulder_yaw >= lo - tol && shoulder_yaw <= hi + tol)) return 0;
    Configuration q;
    q[2] = std::clamp(shoulder_yaw, lo, hi);
    const poe::Rigid target = poe::Rigid::of(base_T_palm);
    const poe::Rigid g = target * limb_.zero_T_tip_inverse;
    const poe::AxisLine &a0 = limb_.axis(0), &a1 = limb_.axis(1), &a2 = limb_.axis(2),
                           &a3 = limb_.axis(3), &a4 = limb_.axis(4), &a5 = limb_.axis(5),
                           &a6 = limb_.axis(6);
    const Vector3 gW = g * wrist_;
    const poe::Rigid E2 = a2.motion(q[2]);

    std::array<double, 2> elbow{};
    const int n_elbow = poe::rotation_to_distance(a3, wrist_, shoulder_, (gW - shoulder_).norm(), elbow);
    std::array<std::array<double, 2>, 2> sh{}, wr{};
    for (int e = 0; e < n_elbow; ++e) {
      q[3] = elbow[static_cast<std::size_t>(e)];
      if (!limb_.fit(3, q[3])) continue;
      const poe::Rigid E23 = E2 * a3.motion(q[3]);
      const int n_sh =
          poe::two_axis_rotation(a0.w, a1.w, E23 * wrist_ - shoulder_, gW - shoulder_, sh);
      for (int s = 0; s < n_sh; ++s) {
        q[0] = sh[static_cast<std::size_t>(s)][0];
        q[1] = sh[static_cast<std::size_t>(s)][1];
        if (!limb_.fit(0, q[0]) || !limb_.fit(1, q[1])) continue;
        const poe::Rigid M = a0.motion(q[0]) * a1.motion(q[1]) * E23;
        // The wrist's rotation about the wrist centre.
        const Matrix3 G = M.R.transpose() * g.R;
        const int n_wr = poe::two_axis_rotation(a4.w, a5.w, a6.w, G * a6.w, wr);
        for (int w = 0; w < n_wr; ++w) {
          q[4] = wr[static_cast<std::size_t>(w)][0];
          q[5] = wr[static_cast<std::size_t>(w)][1];
          if (!limb_.fit(4, q[4]) || !limb_.fit(5, q[5])) continue;
          const poe::Rigid E45 = a4.motion(q[4]) * a5.motion(q[5]);
          // What is left of G after wrist yaw and pitch is the wrist roll.
          q[6] = poe::rotation_angle(a6.w, a6.n, E45.R.transpose() * (G * a6.n));
          if (!limb_.fit(6, q[6])) continue;
          if (limb_.motions_reproduce(M * E45 * a6.motion(q[6]), target)) limb_.push_unique(out, q);
        }
      }
    }
    return out.count;
  }

  /// The parameter value of a configuration: its shoulder yaw.
  double parameter_of(const Configuration& q) const noexcept { return q[parameter_joint]; }

  /// The in-limit solution nearest `seed` over the shoulder-yaw samples of `search`; false when
  /// none of the samples has a solution.
  bool solve_nearest(const Isometry3& base_T_palm, const Configuration& seed, Configuration& q,
                     const ArmParameterSearch& search) const noexcept {
    Solutions sols;
    double best_d = 0;
    bool found = false;
    const double p0 = parameter_of(seed);
    for (int k = 0; k <= 2 * search.samples_each_side; ++k) {
      // Order: p0, p0 + step, p0 - step, p0 + 2 step, ...
      const int m = (k + 1) / 2;
      const double p = p0 + (k % 2 == 1 ? m : -m) * search.step;
      if (p < limb_.lower[parameter_joint] || p > limb_.upper[parameter_joint]) continue;
      solve(base_T_palm, p, sols);
      const int i = nearest_solution(sols, seed);
      if (i < 0) continue;
      const double d = (sols[i] - seed).squaredNorm();
      if (!found || d < best_d) {
        found = true;
        best_d = d;
        q = sols[i];
      }
    }
    return found;
  }
  bool solve_nearest(const Isometry3& base_T_palm, const Configuration& seed,
                     Configuration& q) const noexcept {
    return solve_nearest(base_T_palm, seed, q, search_);
  }

 private:
  poe::PoeLimb<7> limb_;
  Vector3 shoulder_ = Vector3::Zero(), wrist_ = Vector3::Zero();
  ArmParameterSearch search_;
};

static_assert(analytic_limb_ik<SphericalArmIk>);

}  // namespace htamp::ik
