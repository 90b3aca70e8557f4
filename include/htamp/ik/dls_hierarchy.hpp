#pragma once
// The prioritized damped-least-squares step, in which each level acts only in the null space of the
// levels above it (Siciliano-Slotine). Matrix-level only: no robot, no model. Everything is
// preallocated in a DlsLevelWorkspace per level so that a solve step allocates nothing.

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <vector>

#include "htamp/config.hpp"
#include "htamp/core/types.hpp"
#include "htamp/ik/dls.hpp"

namespace htamp::ik {

/// Scratch for one priority level with `rows` rows over `cols` velocity coordinates.
struct DlsLevelWorkspace {
  MatrixX JN;       // J_k N_{k-1}
  MatrixX A;        // (J N)(J N)^T
  VectorX r;        // e_k - J_k dq
  VectorX y;        // A^-1 r (through the eigen decomposition)
  VectorX tmp_col;  // one column of size cols
  // The eigen decomposition A = U diag(s2) U^T in three allocation-free steps: Householder
  // tridiagonalization A = Q T Q^T, the eigenvectors V of T, then U = Q V. (Eigen's
  // SelfAdjointEigenSolver::compute allocates a scratch vector when it forms Q.)
  Eigen::Tridiagonalization<MatrixX> tri;
  MatrixX Q, U;
  VectorX diag, subdiag, householder_scratch;
  Eigen::SelfAdjointEigenSolver<MatrixX> eig;

  DlsLevelWorkspace() = default;
  DlsLevelWorkspace(Index rows, Index cols)
      : JN(rows, cols), A(rows, rows), r(rows), y(rows), tmp_col(cols), tri(rows), Q(rows, rows), U(rows, rows),
        diag(rows), subdiag(rows > 1 ? rows - 1 : 0), householder_scratch(rows), eig(rows) {}

  /// U and the eigenvalues (eig.eigenvalues(), ascending) of the symmetric matrix A.
  void decompose_A();
};

/// Prioritized DLS over levels (J_k, e_k), k = 0 highest. `N` (cols x cols) enters as the initial
/// projector (identity, or a diagonal selection that freezes saturated joints) and leaves as the
/// projector onto the null space of all levels. Siciliano-Slotine recursion:
///   dq += (J_k N)^#_lambda (e_k - J_k dq),   N -= (J_k N)^+ (J_k N)
/// The null space is updated with the undamped, rank-truncated pseudo-inverse so that lower levels
/// do not leak into higher ones; the step itself is damped.
class DlsHierarchy {
 public:
  DlsHierarchy() = default;
  /// `rows[k]`: the row count of level k; `cols`: the velocity dimension.
  DlsHierarchy(const std::vector<Index>& rows, Index cols) { resize(rows, cols); }

  void resize(const std::vector<Index>& rows, Index cols) {
    levels_.clear();
    levels_.reserve(rows.size());
    for (Index m : rows) levels_.emplace_back(m, cols);
    cols_ = cols;
  }
  Index cols() const { return cols_; }
  std::size_t size() const { return levels_.size(); }
  DlsLevelWorkspace& level(std::size_t k) { return levels_[k]; }

  /// Accumulates the step of level k into dq and shrinks N. Call for k = 0, 1, ... in order.
  void add_level(std::size_t k, const Eigen::Ref<const MatrixX>& J,
                 const Eigen::Ref<const VectorX>& e, const DlsParams& p, Eigen::Ref<MatrixX> N,
                 Eigen::Ref<VectorX> dq);

 private:
  std::vector<DlsLevelWorkspace> levels_;
  Index cols_ = 0;
};

#if HTAMP_HEADER_DEFINITIONS

HTAMP_DECL void DlsLevelWorkspace::decompose_A() {
  if (A.rows() == 1) {  // nothing to tridiagonalize
    U(0, 0) = 1.0;
    diag[0] = A(0, 0);
    eig.computeFromTridiagonal(diag, subdiag, Eigen::EigenvaluesOnly);
    return;
  }
  tri.compute(A);
  diag = tri.diagonal();
  subdiag = tri.subDiagonal();
  tri.matrixQ().evalTo(Q, householder_scratch);
  eig.computeFromTridiagonal(diag, subdiag, Eigen::ComputeEigenvectors);
  U.noalias() = Q * eig.eigenvectors();
}

HTAMP_DECL void DlsHierarchy::add_level(std::size_t k, const Eigen::Ref<const MatrixX>& J,
                                         const Eigen::Ref<const VectorX>& e, const DlsParams& p, Eigen::Ref<MatrixX> N,
                                         Eigen::Ref<VectorX> dq) {
  DlsLevelWorkspace& w = levels_[k];
  w.JN.noalias() = J * N;
  w.r = e;
  w.r.noalias() -= J * dq;
  w.A.noalias() = w.JN * w.JN.transpose();
  w.decompose_A();  // sized once: no allocation for a fixed row count
  const auto& U = w.U;
  const auto& s2 = w.eig.eigenvalues();
  // y = U diag(gamma / (s^2 + lambda)) U^T r
  w.y.noalias() = U.transpose() * w.r;
  for (Index i = 0; i < w.y.size(); ++i) w.y[i] *= p.gain / (std::max(s2[i], 0.0) + p.damping);
  w.r.noalias() = U * w.y;
  dq.noalias() += w.JN.transpose() * w.r;
  // N -= sum_i v_i v_i^T over the kept directions, v_i = (J N)^T u_i / s_i.
  const double tol2 = p.rank_tolerance * p.rank_tolerance;
  for (Index i = 0; i < s2.size(); ++i) {
    if (s2[i] <= tol2) continue;
    w.tmp_col.noalias() = w.JN.transpose() * U.col(i);
    N.noalias() -= (w.tmp_col / s2[i]) * w.tmp_col.transpose();
  }
}

#endif  // HTAMP_HEADER_DEFINITIONS

}  // namespace htamp::ik
