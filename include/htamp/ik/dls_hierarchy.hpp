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

}  // namespace htamp::ik

#if HTAMP_HEADER_ONLY
#include "htamp/ik/dls_hierarchy.ipp"
#endif
