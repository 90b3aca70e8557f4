#pragma once
// The prioritized DLS solver over any kinematic_model: stacks each level's task residuals and
// Jacobians, takes the null-space-projected DLS step (dls.hpp), freezes joints that sit on a limit
// and push outward, clamps, repeats. IkData is sized once from (model, problem); solve_ik allocates
// nothing per iteration.

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>
#include <vector>

#include "htamp/config.hpp"
#include "htamp/core/pose.hpp"
#include "htamp/core/types.hpp"
#include "htamp/ik/dls_hierarchy.hpp"
#include "htamp/ik/tasks.hpp"
#include "htamp/kinematics/concepts.hpp"

namespace htamp::ik {

struct IkParams {
  DlsParams dls{};
  int max_iterations = 100;
  /// A frame task is met when its masked linear error <= position_tolerance and angular <= angle.
  double position_tolerance = 1e-6;
  double angle_tolerance = 1e-6;
  /// A CoM task is met within this distance [m].
  double com_tolerance = 1e-5;
  /// Stop when a step is shorter than this (stalled: a local minimum or a limit).
  double min_step = 1e-10;
  /// Re-solves per iteration after freezing joints found on their limits.
  int limit_passes = 2;
};

struct IkResult {
  bool converged = false;
  int iterations = 0;
  /// Worst residual norm over the non-posture tasks at the end.
  double residual = std::numeric_limits<double>::infinity();
};

/// Workspace of solve_ik for one (model, problem) shape. Copyable; one per thread.
struct IkData {
  std::vector<MatrixX> J;  // per level, rows x nv
  std::vector<VectorX> e;  // per level
  DlsHierarchy hierarchy;
  Matrix6X J6;
  Matrix3X J3;
  MatrixX N;
  VectorX dq, v_tmp, free0, active;
  VectorX q_tmp;

  IkData() = default;
  template <kin::kinematic_model M>
  IkData(const M& model, const IkProblem& problem) {
    resize(model.nq(), model.nv(), problem);
  }
  void resize(Index nq, Index nv, const IkProblem& problem) {
    std::vector<Index> rows;
    J.clear();
    e.clear();
    for (const IkLevel& l : problem.levels) {
      rows.push_back(l.rows());
      J.emplace_back(MatrixX::Zero(l.rows(), nv));
      e.emplace_back(VectorX::Zero(l.rows()));
    }
    hierarchy.resize(rows, nv);
    J6 = Matrix6X::Zero(6, nv);
    J3 = Matrix3X::Zero(3, nv);
    N = MatrixX::Identity(nv, nv);
    dq = VectorX::Zero(nv);
    v_tmp = VectorX::Zero(nv);
    free0 = problem.free_dofs.size() == nv ? problem.free_dofs : VectorX::Ones(nv);
    active = free0;
    q_tmp = VectorX::Zero(nq);
  }
  /// True when this workspace fits the problem (same level row counts).
  bool fits(const IkProblem& problem) const {
    if (J.size() != problem.levels.size()) return false;
    for (std::size_t k = 0; k < J.size(); ++k)
      if (J[k].rows() != problem.levels[k].rows()) return false;
    return true;
  }
};

namespace detail {

/// Residual and Jacobian rows of one task into (J, e) starting at row r; returns the error norm
/// that decides convergence (0 for posture tasks, which never block it).
template <kin::kinematic_model M>
double fill_task(const M& model, typename M::Data& data, const Task& task,
                 const Eigen::Ref<const VectorX>& q, IkData& ws, Eigen::Ref<MatrixX> J,
                 Eigen::Ref<VectorX> e, Index r, const IkParams& p) {
  if (const auto* t = std::get_if<FrameTask>(&task)) {
    frame_jacobian(model, data, t->frame, ws.J6);
    const Vector6 err = pose_error(t->world_T_target, frame_placement(model, data, t->frame));
    double lin2 = 0, ang2 = 0;
    Index k = r;
    for (int i = 0; i < 6; ++i) {
      if (!((t->mask >> i) & 1)) continue;
      J.row(k) = t->weight * ws.J6.row(i);
      e[k] = t->weight * err[i];
      (i < 3 ? lin2 : ang2) += err[i] * err[i];
      ++k;
    }
    // Scale so that "met" is <= 1 on both halves.
    return std::max(std::sqrt(lin2) / p.position_tolerance, std::sqrt(ang2) / p.angle_tolerance);
  }
  if (const auto* t = std::get_if<ComTask>(&task)) {
    const Vector3 com = center_of_mass(model, data);
    com_jacobian(model, data, ws.J3);
    J.row(r) = t->weight * ws.J3.row(0);
    J.row(r + 1) = t->weight * ws.J3.row(1);
    const Vector2 err = t->target_xy - com.template head<2>();
    e.template segment<2>(r) = t->weight * err;
    return err.norm() / p.com_tolerance;
  }
  const auto& t = std::get<PostureTask>(task);
  if constexpr (requires(VectorX& v) { difference(model, q, t.q_ref, v); }) {
    difference(model, q, t.q_ref, ws.v_tmp);
  } else {
    // Without a difference(), the model's q and v coordinates must coincide (a fixed base).
    ws.v_tmp = t.q_ref - q;
  }
  J.middleRows(r, t.rows()).setZero();
  J.middleRows(r, t.rows()).diagonal() = t.dof_weight;
  e.segment(r, t.rows()) = t.dof_weight.cwiseProduct(ws.v_tmp);
  return 0.0;
}

}  // namespace detail

/// Index offset from a velocity coordinate to its configuration coordinate for the joints after the
/// base: the models htamp knows put the (nq - nv) extra coordinates in the base quaternion, first.
template <kin::kinematic_model M>
Index q_offset(const M& model) {
  return model.nq() - model.nv();
}

/// Solves `problem` from q (in place). Levels are strictly prioritized: level k+1 moves only in the
/// null space of levels 0..k. Joints are kept within limits: a joint on a limit whose step pushes
/// outward is frozen for the rest of the iteration, and every iterate is clamped.
template <kin::kinematic_model M>
IkResult solve_ik(const M& model, typename M::Data& data, const IkProblem& problem, IkData& ws,
                  Eigen::Ref<VectorX> q, const IkParams& p = {}) {
  HTAMP_ASSERT(ws.fits(problem) && q.size() == model.nq());
  IkResult res;
  const Index nv = model.nv(), off = q_offset(model);
  const VectorX& lo = model.lower_limits();
  const VectorX& hi = model.upper_limits();
  constexpr double at_limit = 1e-9;
  for (int it = 0;; ++it) {
    forward_kinematics(model, data, q);
    double worst = 0;
    for (std::size_t k = 0; k < problem.levels.size(); ++k) {
      Index r = 0;
      for (const Task& t : problem.levels[k].tasks) {
        worst = std::max(worst, detail::fill_task(model, data, t, q, ws, ws.J[k], ws.e[k], r, p));
        r += task_rows(t);
      }
    }
    res.iterations = it;
    res.residual = worst;
    if (worst <= 1.0) {
      res.converged = true;
      return res;
    }
    if (it >= p.max_iterations) return res;

    ws.active = ws.free0;
    for (int pass = 0; pass <= p.limit_passes; ++pass) {
      ws.N.setZero();
      ws.N.diagonal() = ws.active;
      ws.dq.setZero();
      for (std::size_t k = 0; k < problem.levels.size(); ++k)
        ws.hierarchy.add_level(k, ws.J[k], ws.e[k], p.dls, ws.N, ws.dq);
      bool froze = false;
      for (Index i = 0; i < nv; ++i) {
        const Index iq = i + off;
        if (iq >= model.nq() || ws.active[i] == 0.0) continue;
        if ((ws.dq[i] > 0 && q[iq] >= hi[iq] - at_limit) || (ws.dq[i] < 0 && q[iq] <= lo[iq] + at_limit)) {
          ws.active[i] = 0.0;
          froze = true;
        }
      }
      if (!froze) break;
    }
    integrate(model, q, ws.dq, ws.q_tmp);
    clamp_to_limits(model, ws.q_tmp);
    q = ws.q_tmp;
    if (ws.dq.norm() < p.min_step) {
      res.iterations = it + 1;
      return res;
    }
  }
}

}  // namespace htamp::ik
