#pragma once
// The definitions of ik/dls_hierarchy.hpp's HTAMP_DECL functions (config.hpp: inline through the
// header, or compiled once by src/robots.cpp).
#include "htamp/ik/dls_hierarchy.hpp"

namespace htamp::ik {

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

}  // namespace htamp::ik
