#pragma once
// Closed-form IK of a 6-joint leg with a spherical hip (three axes through one point), a knee and a
// two-axis ankle (two axes through one point), whether the hip turns yaw-roll-pitch or
// pitch-roll-yaw: every branch (up to 8) inside the joint limits, derived from the
// chain's actual joint placements (knee and ankle offsets included).

#include <array>
#include <span>

#include "htamp/config.hpp"
#include "htamp/core/types.hpp"
#include "htamp/ik/analytic_limb_ik.hpp"
#include "htamp/ik/limb/chain.hpp"
#include "htamp/ik/limb/poe.hpp"

namespace htamp::ik {

/// The leg solver. Requires of the chain (checked at construction, htamp::Error otherwise):
/// 6 revolute joints; axes 0, 1, 2 meet in one point (the hip centre); axes 4, 5 meet in one point
/// (the ankle centre); axes 0/1, 1/2 and 4/5 not parallel. Nothing else is assumed: link offsets
/// and fixed rotations anywhere in the chain are taken exactly as they are.
///
/// Method (product of exponentials g = E0 E1 E2 E3 E4 E5, with g = base_T_sole * base_T_sole(0)^-1):
///   knee:  |g a - h| = |E3 a - h|                  -> up to 2 angles (Paden-Kahan subproblem 3)
///   ankle: E4 E5 (g^-1 h) = E3^-1 h                -> up to 2 pairs  (subproblem 2)
///   hip:   E0 E1 E2 = g E5^-1 E4^-1 E3^-1, applied to a point of axis 2 -> up to 2 pairs, then
///          the hip pitch from the residual rotation (subproblems 2 and 1).
class SphericalLegIk {
 public:
  static constexpr int num_joints = 6;
  static constexpr int num_parameters = 0;
  static constexpr int max_solutions = 8;
  using Configuration = Eigen::Matrix<double, 6, 1>;
  using Solutions = LimbSolutions<6, 8>;

  explicit SphericalLegIk(const LimbChain& chain) : limb_(chain) {
    double d_hip = 0, d_ankle = 0;
    const std::array<poe::AxisLine, 3> hip{limb_.axis(0), limb_.axis(1), limb_.axis(2)};
    const std::array<poe::AxisLine, 2> ankle{limb_.axis(4), limb_.axis(5)};
    hip_ = poe::common_point(hip, d_hip);
    ankle_ = poe::common_point(ankle, d_ankle);
    HTAMP_CHECK(d_hip <= 1e-9, "SphericalLegIk: the hip axes of '" + chain.tip_frame + "' do not meet");
    HTAMP_CHECK(d_ankle <= 1e-9, "SphericalLegIk: the ankle axes of '" + chain.tip_frame + "' do not meet");
    const auto not_parallel = [](const poe::AxisLine& a, const poe::AxisLine& b) {
      return a.w.cross(b.w).norm() > 1e-6;
    };
    HTAMP_CHECK(not_parallel(limb_.axis(0), limb_.axis(1)) &&
                    not_parallel(limb_.axis(1), limb_.axis(2)) &&
                    not_parallel(limb_.axis(4), limb_.axis(5)),
                "SphericalLegIk: parallel hip or ankle axes in '" + chain.tip_frame + "'");
  }

  std::span<const Index, 6> q_indices() const noexcept {
    return std::span<const Index, 6>(limb_.q_indices);
  }
  /// Hip centre and ankle centre (at q = 0), in the base frame.
  const Vector3& hip_centre() const noexcept { return hip_; }
  const Vector3& ankle_centre() const noexcept { return ankle_; }
  double lower(int i) const noexcept { return limb_.lower[static_cast<std::size_t>(i)]; }
  double upper(int i) const noexcept { return limb_.upper[static_cast<std::size_t>(i)]; }

  /// base_T_sole at q (the solver's own forward kinematics).
  Isometry3 forward(const Configuration& q) const noexcept {
    return limb_.forward_rigid(q).isometry();
  }

  /// Every in-limit solution for base_T_sole, into `out` (cleared first); returns the count.
  int solve(const Isometry3& base_T_sole, Solutions& out) const noexcept {
    out.clear();
    const poe::Rigid target = poe::Rigid::of(base_T_sole);
    const poe::Rigid g = target * limb_.zero_T_tip_inverse;
    const poe::Rigid g_inv = g.inverse();
    const poe::AxisLine &a0 = limb_.axis(0), &a1 = limb_.axis(1), &a2 = limb_.axis(2),
                           &a3 = limb_.axis(3), &a4 = limb_.axis(4), &a5 = limb_.axis(5);

    std::array<double, 2> knee{};
    const int n_knee = poe::rotation_to_distance(a3, ankle_, hip_, (g * ankle_ - hip_).norm(), knee);
    const Vector3 x = g_inv * hip_;
    Configuration q;
    std::array<std::array<double, 2>, 2> ankle{}, hip{};
    for (int k = 0; k < n_knee; ++k) {
      q[3] = knee[static_cast<std::size_t>(k)];
      if (!limb_.fit(3, q[3])) continue;
      const poe::Rigid E3 = a3.motion(q[3]);
      const Vector3 y = E3.inverse() * hip_;
      const int n_ankle = poe::two_axis_rotation(a4.w, a5.w, x - ankle_, y - ankle_, ankle);
      for (int a = 0; a < n_ankle; ++a) {
        q[4] = ankle[static_cast<std::size_t>(a)][0];
        q[5] = ankle[static_cast<std::size_t>(a)][1];
        if (!limb_.fit(4, q[4]) || !limb_.fit(5, q[5])) continue;
        const poe::Rigid E345 = E3 * a4.motion(q[4]) * a5.motion(q[5]);
        // The hip's rotation about the hip centre.
        const Matrix3 G = g.R * E345.R.transpose();
        const int n_hip = poe::two_axis_rotation(a0.w, a1.w, a2.w, G * a2.w, hip);
        for (int h = 0; h < n_hip; ++h) {
          q[0] = hip[static_cast<std::size_t>(h)][0];
          q[1] = hip[static_cast<std::size_t>(h)][1];
          if (!limb_.fit(0, q[0]) || !limb_.fit(1, q[1])) continue;
          const poe::Rigid E01 = a0.motion(q[0]) * a1.motion(q[1]);
          // What is left of G after yaw and roll is the hip pitch.
          q[2] = poe::rotation_angle(a2.w, a2.n, E01.R.transpose() * (G * a2.n));
          if (!limb_.fit(2, q[2])) continue;
          if (limb_.motions_reproduce(E01 * a2.motion(q[2]) * E345, target))
            limb_.push_unique(out, q);
        }
      }
    }
    return out.count;
  }
  /// The concept's form: a leg has no parameter.
  int solve(const Isometry3& base_T_sole, double /*parameter*/, Solutions& out) const noexcept {
    return solve(base_T_sole, out);
  }
  double parameter_of(const Configuration& /*q*/) const noexcept { return 0.0; }

  /// The in-limit solution nearest `seed`; false when there is none.
  bool solve_nearest(const Isometry3& base_T_sole, const Configuration& seed,
                     Configuration& q) const noexcept {
    Solutions sols;
    solve(base_T_sole, sols);
    const int i = nearest_solution(sols, seed);
    if (i < 0) return false;
    q = sols[i];
    return true;
  }

 private:
  poe::PoeLimb<6> limb_;
  Vector3 hip_ = Vector3::Zero(), ankle_ = Vector3::Zero();
};

static_assert(analytic_limb_ik<SphericalLegIk>);

}  // namespace htamp::ik
