#pragma once
// The damped-least-squares step dq = gamma J^T (lambda I + J J^T)^-1 dx: matrix-level only, no robot,
// no model, preallocated in a DlsWorkspace so that a step allocates nothing. Its prioritized form
// (each level in the null space of the levels above) is dls_hierarchy.hpp: it needs an eigen
// decomposition, which a unit that takes plain steps should not compile.

#include <Eigen/Cholesky>
#include <cmath>

#include "htamp/core/types.hpp"

namespace htamp::ik {

/// Damping and gain of the DLS step.
struct DlsParams {
  /// lambda: regularizes J J^T near singularities (units: m^2 or rad^2 per unit of dx).
  double damping = 1e-6;
  /// gamma: the fraction of the step taken.
  double gain = 1.0;
  /// Singular values of (J N) below this are treated as zero when the null space is updated.
  double rank_tolerance = 1e-6;
};

/// Scratch of dls_step for a J of `rows` rows.
struct DlsWorkspace {
  MatrixX A;  // lambda I + J J^T, factored in place
  VectorX y;  // A^-1 dx

  DlsWorkspace() = default;
  explicit DlsWorkspace(Index rows) : A(rows, rows), y(rows) {}
};

/// One plain DLS step, dq = gamma J^T (lambda I + J J^T)^-1 dx (the paper's Alg. 1 l. 17, 24, 29).
/// `dq` must have J.cols() entries; nothing is allocated when `ws` was sized for J.
inline void dls_step(const Eigen::Ref<const MatrixX>& J, const Eigen::Ref<const VectorX>& dx,
                     const DlsParams& p, DlsWorkspace& ws, Eigen::Ref<VectorX> dq) {
  ws.A.noalias() = J * J.transpose();
  ws.A.diagonal().array() += p.damping;
  // A is SPD by construction (lambda > 0): Cholesky in place, no allocation.
  Eigen::LLT<Eigen::Ref<MatrixX>> llt(ws.A);
  ws.y = dx;
  llt.solveInPlace(ws.y);
  dq.noalias() = p.gain * (J.transpose() * ws.y);
}

}  // namespace htamp::ik
