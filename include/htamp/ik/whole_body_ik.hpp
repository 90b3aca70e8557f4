#pragma once
// Algorithm 1 of the paper (SolveWholeBodyIKForGrasp): the iterative-analytical hybrid whole-body
// IK. Each iteration puts every stance foot flat at its goal with the leg's closed-form IK (then a
// DLS polish), moves the centre of mass toward the support polygon's centre with one DLS step on
// the CoM Jacobian, and puts the hand at the grasp with the arm's closed-form IK (then a DLS
// polish), until the iteration's change of q is below tolerance. Generic over kinematic_model and
// analytic_limb_ik. The result is returned only when it passes check_stance_constraints.

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "htamp/config.hpp"
#include "htamp/constraints/support_polygon.hpp"
#include "htamp/constraints/tsr.hpp"
#include "htamp/core/angles.hpp"
#include "htamp/core/pose.hpp"
#include "htamp/core/types.hpp"
#include "htamp/ik/analytic_limb_ik.hpp"
#include "htamp/ik/dls.hpp"
#include "htamp/ik/stance_check.hpp"
#include "htamp/kinematics/concepts.hpp"

namespace htamp::ik {

/// A closed-form limb solver bound to the model: its solver works in `base_frame` coordinates and
/// places `tip_frame`; its joints are at ik->q_indices() in q.
template <analytic_limb_ik Limb>
struct LimbBinding {
  const Limb* ik = nullptr;
  Index base_frame = 0;
  Index tip_frame = 0;
};

/// The robot's legs and arms (e.g. two closed-form leg solvers and two arm solvers). Feet and hands of a problem are
/// matched to limbs by their tip frame.
template <analytic_limb_ik Leg, analytic_limb_ik Arm>
struct HumanoidLimbs {
  std::vector<LimbBinding<Leg>> legs;
  std::vector<LimbBinding<Arm>> arms;
};

/// A floating-base model whose v[0:6] is [linear; angular] velocity of the root in world
/// coordinates and whose integrate applies it as p += v_lin, R = exp(omega) R (kin::Model's layout).
/// Algorithm 2 moves the root through integrate.
template <class M>
concept floating_base_model = kin::kinematic_model<M> && requires(const M& m) {
  { m.has_floating_base() } -> std::convertible_to<bool>;
};

struct WholeBodyIkParams {
  /// maxT (Alg. 1 l. 6).
  int max_iterations = 60;
  /// epsilon on norm(dq) of one iteration (Alg. 1 l. 5, 33).
  double tolerance = 1e-9;
  /// gamma and lambda of the polish steps (Alg. 1 l. 3-4, 17, 29).
  DlsParams polish{1e-6, 1.0, 1e-6};
  /// lambda of the balance step (Alg. 1 l. 24, no gamma there).
  DlsParams balance{1e-6, 1.0, 1e-6};
  /// The balance step moves the CoM toward the polygon's centre until it is this far [m] inside
  /// beyond the check's com_margin; infinity = always to the centre (the paper's l. 22).
  double balance_band = 0.01;
  /// The longest DLS step [rad or m], so that far-off tasks do not throw the robot around.
  double max_step = 0.3;
  /// The velocity coordinates Algorithm 1 may move (size nv, 1 free, 0 locked); empty = all.
  VectorX free_dofs;
  /// Call the limbs' closed-form IK (Alg. 1 l. 12, 25). false = DLS only, for comparison.
  bool analytic = true;
  /// Stop as soon as an iteration ends with every constraint of the check met, instead of
  /// iterating until the step vanishes (the CoM exactly over the centre). Same guarantee, fewer
  /// iterations.
  bool stop_when_valid = true;
  /// Run the DLS polish (l. 13-17, 26-29) even after a closed-form limb solution, which is exact.
  bool always_polish = false;
  /// Parameter samples over [-pi, pi) tried when a redundant limb's own nearest search fails.
  int parameter_sweep = 64;
};

/// What the last solve did.
struct WholeBodyIkStats {
  int iterations = 0;
  double last_step = 0;
  bool converged = false;
  StanceReport report;
};

/// Workspace of Algorithms 1 and 2 for one model; no allocation per iteration. One per thread.
template <kin::kinematic_model M>
struct WholeBodyIkData {
  typename M::Data kin;
  Matrix6X J6;
  Matrix3X J3;
  MatrixX J;  // 6 x nv, the masked task Jacobian
  DlsWorkspace ws6, ws2;
  VectorX q_prev, dq, col_mask, limb_mask;
  WholeBodyIkStats stats;

  explicit WholeBodyIkData(const M& model)
      : kin(model),
        J6(Matrix6X::Zero(6, model.nv())),
        J3(Matrix3X::Zero(3, model.nv())),
        J(MatrixX::Zero(6, model.nv())),
        ws6(6),
        ws2(2),
        q_prev(model.nq()),
        dq(model.nv()),
        col_mask(model.nv()),
        limb_mask(model.nv()) {}
};

namespace detail {

template <class Limbs>
int find_by_tip(const Limbs& limbs, Index frame) {
  for (std::size_t i = 0; i < limbs.size(); ++i)
    if (limbs[i].tip_frame == frame) return static_cast<int>(i);
  return -1;
}

/// v-coordinate mask of a limb's joints (1 on the limb's joints).
template <class Limb>
void set_limb_mask(const Limb& ik, Index q_off, Eigen::Ref<VectorX> mask) {
  mask.setZero();
  for (Index iq : ik.q_indices()) mask[iq - q_off] = 1.0;
}

/// One DLS step on rows `rows` x nv of J (columns already masked): q <- q (+) dq, clamped.
template <kin::kinematic_model M>
void dls_apply(const M& model, WholeBodyIkData<M>& d, Eigen::Ref<VectorX> q, Index rows,
               const Eigen::Ref<const VectorX>& dx, const DlsParams& p, double max_step) {
  DlsWorkspace& ws = rows == 6 ? d.ws6 : d.ws2;
  dls_step(d.J.topRows(rows), dx, p, ws, d.dq);
  const double n = d.dq.norm();
  if (n > max_step) d.dq *= max_step / n;
  integrate(model, q, d.dq, q);
  clamp_to_limits(model, q);
}

/// Reads the limb's joints of q into c.
template <class Limb>
void read_limb(const Limb& ik, const Eigen::Ref<const VectorX>& q, typename Limb::Configuration& c) {
  const auto idx = ik.q_indices();
  for (int i = 0; i < Limb::num_joints; ++i) c[i] = q[idx[static_cast<std::size_t>(i)]];
}
template <class Limb>
void write_limb(const Limb& ik, const typename Limb::Configuration& c, Eigen::Ref<VectorX> q) {
  const auto idx = ik.q_indices();
  for (int i = 0; i < Limb::num_joints; ++i) q[idx[static_cast<std::size_t>(i)]] = c[i];
}

}  // namespace detail

/// The closed-form solution nearest `seed`: the solver's own local search first, then (for a
/// one-parameter limb) a sweep of the parameter over [-pi, pi) in `sweep` steps, so that a target
/// reachable only far from the seed's parameter is still found. false when neither finds one.
template <analytic_limb_ik Limb>
bool solve_limb_nearest(const Limb& ik, const Isometry3& base_T_tip,
                        const typename Limb::Configuration& seed, typename Limb::Configuration& q,
                        int sweep = 64) {
  if (ik.solve_nearest(base_T_tip, seed, q)) return true;
  if constexpr (Limb::num_parameters == 1) {
    typename Limb::Solutions sols;
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < sweep; ++k) {
      const double par = -pi + 2.0 * pi * (k + 0.5) / sweep;
      ik.solve(base_T_tip, par, sols);
      const int i = nearest_solution(sols, seed);
      if (i < 0) continue;
      const double dist = (sols[i] - seed).squaredNorm();
      if (dist < best) {
        best = dist;
        q = sols[i];
      }
    }
    return best < std::numeric_limits<double>::infinity();
  }
  return false;
}

/// Algorithm 1 (SolveWholeBodyIKForGrasp). From q_seed, finds q with every foot of `c` in its
/// region (flat on the ground), the CoM over the support polygon's centre, and the hand of `c` at
/// its target (when c.hand is set; without it, a balanced stance). Each foot's and the hand's frame
/// must be the tip frame of a limb in `limbs`. Returns a configuration only when it passes
/// check_stance_constraints(model, c, q, in_self_collision); otherwise std::nullopt.
/// `data.stats` tells how many iterations ran and what the final check measured.
template <kin::kinematic_model M, analytic_limb_ik Leg, analytic_limb_ik Arm>
std::optional<VectorX> solve_whole_body_ik_for_grasp(const M& model, const HumanoidLimbs<Leg, Arm>& limbs,
                                                     const StanceConstraints& c,
                                                     const Eigen::Ref<const VectorX>& q_seed,
                                                     WholeBodyIkData<M>& d,
                                                     const WholeBodyIkParams& p = {},
                                                     const SelfCollisionCheck& in_self_collision = {}) {
  HTAMP_CHECK(q_seed.size() == model.nq(), "solve_whole_body_ik_for_grasp: q_seed has the wrong size");
  const Index nv = model.nv(), q_off = model.nq() - model.nv();
  std::array<int, 8> leg_of{};
  HTAMP_CHECK(c.feet.size() <= leg_of.size(), "solve_whole_body_ik_for_grasp: too many feet");
  for (std::size_t f = 0; f < c.feet.size(); ++f) {
    leg_of[f] = detail::find_by_tip(limbs.legs, c.feet[f].frame);
    HTAMP_CHECK(leg_of[f] >= 0, "solve_whole_body_ik_for_grasp: no leg ends at a foot's frame");
  }
  int arm = -1;
  if (c.hand) {
    arm = detail::find_by_tip(limbs.arms, c.hand->frame);
    HTAMP_CHECK(arm >= 0, "solve_whole_body_ik_for_grasp: no arm ends at the hand's frame");
  }
  const bool masked_free = p.free_dofs.size() == nv;
  const auto free_mask = [&](Eigen::Ref<VectorX> m) {
    if (masked_free) m = m.cwiseProduct(p.free_dofs);
  };
  const auto mask_columns = [&](Index rows, const Eigen::Ref<const VectorX>& m) {
    for (Index j = 0; j < nv; ++j)
      if (m[j] == 0.0) d.J.topRows(rows).col(j).setZero();
  };

  VectorX q = q_seed;  // the one allocation: the result
  clamp_to_limits(model, q);
  d.stats = {};
  typename Leg::Configuration q_leg = Leg::Configuration::Zero(), leg_seed = q_leg;
  typename Arm::Configuration q_arm = Arm::Configuration::Zero(), arm_seed = q_arm;
  double step = std::numeric_limits<double>::infinity();
  bool checked = false;  // d.stats.report already holds the check of the final q (no collision)
  int t = 0;  // l. 2
  do {        // l. 7
    d.q_prev = q;  // l. 8: dq <- 0 (q + dq is q itself, updated in place)
    // Forward kinematics is redone only when q changed where the next step looks: a closed-form
    // leg solution moves only that leg's frames, not the pelvis nor the other feet.
    bool need_fk = true;
    // Alg. 1 l. 9-19: flat-foot constraints.
    for (std::size_t f = 0; f < c.feet.size(); ++f) {
      const auto& leg = limbs.legs[static_cast<std::size_t>(leg_of[f])];
      if (need_fk) forward_kinematics(model, d.kin, q);
      need_fk = true;
      // l. 10-11: ComputeFootFK, ProjectToGround (the closest pose of the foot's region: z = 0,
      // roll = pitch = 0 for a free foot; the fixed sole pose for a fixed one).
      Isometry3 goal = constraints::closest_pose(c.feet[f].region, frame_placement(model, d.kin, leg.tip_frame));
      bool analytic_ok = false;
      if (p.analytic) {  // l. 12: AnalyticalIKForFoot
        const Isometry3 base_T_goal = frame_placement(model, d.kin, leg.base_frame).inverse() * goal;
        detail::read_limb(*leg.ik, q, leg_seed);
        analytic_ok = solve_limb_nearest(*leg.ik, base_T_goal, leg_seed, q_leg, p.parameter_sweep);
        if (analytic_ok) detail::write_limb(*leg.ik, q_leg, q);
      }
      // The closed form is exact (analytic_limb_ik requirement 1): its polish would be a no-op.
      if (analytic_ok && !p.always_polish) {
        need_fk = false;
        continue;
      }
      if (analytic_ok) forward_kinematics(model, d.kin, q);
      // l. 13-17: the DLS polish; the leg alone when the closed form reached the goal, the whole
      // body (free DOFs) when it could not (the pelvis must move).
      const Isometry3& world_T_foot = frame_placement(model, d.kin, leg.tip_frame);
      goal = constraints::closest_pose(c.feet[f].region, world_T_foot);  // l. 14
      const Vector6 dx = pose_error(goal, world_T_foot);                 // l. 15
      if (dx.template head<3>().norm() > 1e-12 || dx.template tail<3>().norm() > 1e-12) {
        frame_jacobian(model, d.kin, leg.tip_frame, d.J6);  // l. 16
        d.J = d.J6;
        if (analytic_ok) {
          detail::set_limb_mask(*leg.ik, q_off, d.limb_mask);
        } else {
          d.limb_mask.setOnes();
        }
        free_mask(d.limb_mask);
        mask_columns(6, d.limb_mask);
        detail::dls_apply(model, d, q, 6, dx, p.polish, p.max_step);  // l. 17-18
      }
    }
    // Alg. 1 l. 20-24: balancing constraint.
    need_fk = true;
    if (!c.feet.empty()) {
      forward_kinematics(model, d.kin, q);
      const Vector3 com = center_of_mass(model, d.kin);                          // l. 20
      const auto poly = current_support_polygon(model, d.kin, c.feet);           // l. 21
      if (poly.size > 0) {
        // l. 22: toward the centre; only as far as `balance_band` beyond the check's margin
        // (infinite band: all the way, as the paper), so that a balanced stance is left alone
        // and the feet and the hand stay where their closed forms put them.
        const Vector2 centre = constraints::centroid(poly);
        Vector2 dx = centre - com.template head<2>();
        const double want = -(c.tolerances.com_margin + p.balance_band);
        const double s_com = constraints::signed_distance(poly, com.template head<2>()).distance;
        if (s_com <= want) {
          dx.setZero();
        } else if (std::isfinite(want)) {
          const double s_centre = constraints::signed_distance(poly, centre).distance;
          if (s_com > s_centre) dx *= std::clamp((s_com - want) / (s_com - s_centre), 0.0, 1.0);
        }
        if (dx.squaredNorm() > 0) {
          com_jacobian(model, d.kin, d.J3);                                         // l. 23
          d.J.topRows(2) = d.J3.topRows(2);
          d.col_mask.setOnes();
          free_mask(d.col_mask);
          mask_columns(2, d.col_mask);
          detail::dls_apply(model, d, q, 2, dx, p.balance, p.max_step);  // l. 24
        } else {
          need_fk = false;
        }
      }
    }
    // Alg. 1 l. 25-30: grasping constraint.
    if (c.hand) {
      const auto& a = limbs.arms[static_cast<std::size_t>(arm)];
      if (need_fk) forward_kinematics(model, d.kin, q);
      bool analytic_ok = false;
      // The grasp pose; for a grasp region, its pose nearest the hand (as the feet's, l. 10-11).
      Isometry3 goal = hand_goal(*c.hand, frame_placement(model, d.kin, a.tip_frame));
      if (p.analytic) {  // l. 25: AnalyticalIKForHand (the solution nearest the current arm)
        const Isometry3 base_T_goal = frame_placement(model, d.kin, a.base_frame).inverse() * goal;
        detail::read_limb(*a.ik, q, arm_seed);
        analytic_ok = solve_limb_nearest(*a.ik, base_T_goal, arm_seed, q_arm, p.parameter_sweep);
        if (analytic_ok) detail::write_limb(*a.ik, q_arm, q);
      }
      if (!analytic_ok || p.always_polish) {  // the closed form is exact: no polish needed
        if (analytic_ok) forward_kinematics(model, d.kin, q);
        const Isometry3& world_T_hand = frame_placement(model, d.kin, a.tip_frame);  // l. 26
        if (c.hand->region) goal = constraints::closest_pose(*c.hand->region, world_T_hand);
        Vector6 dx = pose_error(goal, world_T_hand);  // l. 27
        for (int i = 0; i < 6; ++i)
          if (!((c.hand->mask >> i) & 1)) dx[i] = 0.0;
        if (dx.norm() > 1e-12) {
          frame_jacobian(model, d.kin, a.tip_frame, d.J6);  // l. 28
          d.J = d.J6;
          for (int i = 0; i < 6; ++i)
            if (!((c.hand->mask >> i) & 1)) d.J.row(i).setZero();
          if (analytic_ok) {
            detail::set_limb_mask(*a.ik, q_off, d.limb_mask);
          } else {
            d.limb_mask.setOnes();
          }
          free_mask(d.limb_mask);
          mask_columns(6, d.limb_mask);
          detail::dls_apply(model, d, q, 6, dx, p.polish, p.max_step);  // l. 29-30
        }
      }
    }
    // Alg. 1 l. 31-33: conclude the iteration.
    d.dq.setZero();
    if constexpr (requires(VectorX& v) { difference(model, d.q_prev, q, v); }) {
      difference(model, d.q_prev, q, d.dq);
      step = d.dq.norm();
    } else {
      step = (q - d.q_prev).norm();
    }
    ++t;  // l. 32
    if (p.stop_when_valid) {
      d.stats.report = check_stance_constraints(model, d.kin, c, q);  // collision: once, below
      if (d.stats.report.ok()) {
        checked = true;
        break;
      }
    }
  } while (step > p.tolerance && t < p.max_iterations);  // l. 33
  d.stats.iterations = t;
  d.stats.last_step = step;
  d.stats.converged = step <= p.tolerance;
  // l. 34-37, strengthened: no configuration unless every constraint holds.
  if (!checked) {
    d.stats.report = check_stance_constraints(model, d.kin, c, q, in_self_collision);
  } else if (in_self_collision) {
    d.stats.report.self_collision = in_self_collision(q);
    if (d.stats.report.self_collision) d.stats.report.failure = StanceFailure::self_collision;
  }
  if (!d.stats.report.ok()) return std::nullopt;
  return q;
}

}  // namespace htamp::ik
