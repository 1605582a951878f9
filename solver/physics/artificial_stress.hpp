#pragma once
// Artificial stress against the tensile instability (Monaghan 2000, JCP 159, 290; Gray,
// Monaghan & Swift 2001, CMAME 190, 6641, eqs. 2.11-2.13). In the principal frame of sigma,
// R'_aa = -eps sigma'_aa where sigma'_aa > 0 (tension), 0 otherwise; R = Q R' Q^T. The force
// pass adds f_ij^n (R_i/rho_i^2 + R_j/rho_j^2) to the pair stress, f_ij = W(r_ij)/W(dp), and
// the matching work to du, half to each particle of the pair, so total energy is conserved.
#include <Eigen/Eigenvalues>

#include "core/vec.hpp"

namespace isph::physics {

template <int D>
inline Mat<D> artificial_stress(const Mat<D>& sigma, double eps) noexcept {
  if constexpr (D == 1) {
    Mat<D> r;
    r(0, 0) = sigma(0, 0) > 0.0 ? -eps * sigma(0, 0) : 0.0;
    return r;
  } else {
    Eigen::SelfAdjointEigenSolver<Mat<D>> es;
    es.computeDirect(sigma);
    Vec<D> lam = es.eigenvalues();
    bool any = false;
    for (int a = 0; a < D; ++a) {
      if (lam[a] > 0.0) {
        lam[a] *= -eps;
        any = true;
      } else {
        lam[a] = 0.0;
      }
    }
    if (!any) return Mat<D>::Zero();
    const Mat<D>& Q = es.eigenvectors();
    return Q * lam.asDiagonal() * Q.transpose();
  }
}

}  // namespace isph::physics
