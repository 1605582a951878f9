#pragma once
// The SPH pair loop: momentum, energy and continuity equations, written once and compiled for
// the kernel and for the physics a scene needs (template flags, never a run-time branch per
// pair). Gather form: particle i sums over its neighbours and writes only its own entries, so
// the result does not depend on the thread count. The loops run over the rows the list names
// (every particle, or with individual time steps the active ones: particles/rows.hpp).
//
//   dv_i/dt   = sum_j m_j (sigma_i/rho_i^2 + sigma_j/rho_j^2 - Pi_ij I) . grad_i W_ij
//   du_i/dt   = -sum_j m_j (sigma_i/rho_i^2) : (v_ij (x) grad_i W_ij) + 1/2 sum_j m_j Pi_ij v_ij . grad_i W_ij
//   drho_i/dt = sum_j m_j v_ij . grad_i W_ij   (held where rho_i has drifted below half its
//                                              summation density, continuity_floor.hpp)
// (Monaghan 1992, ARA&A 30, 543, eqs. 2.10, 2.23, 4.1; Benz & Asphaug 1994, Icarus 107, 98,
//  eqs. 2-4 for sigma = -p I + S.) With sigma = -p I this is the hydro scheme.
// grad_i W_ij is the mean of the kernel gradients with h_i and h_j (Hernquist & Katz 1989),
// which keeps every pair term antisymmetric: momentum is conserved to round-off.
#include <algorithm>
#include <cmath>

#include "kernels/kernel.hpp"
#include "particles/particle_set.hpp"
#include "physics/continuity_floor.hpp"
#include "physics/force_params.hpp"
#include "physics/gradient_correction.hpp"
#include "physics/morris_monaghan.hpp"
#include "physics/options.hpp"
#include "physics/viscosity.hpp"
#include "tree/neighbours.hpp"
#include "tree/octree.hpp"

namespace isph::physics {

// The hydro pair loop (sigma = -p I) written for the compiler's vector units: plain scalars
// over the arrays, no Eigen temporaries, the neighbour loop an `omp simd` reduction (check
// with ISPH_VECTORIZE_REPORT, on the line of the `for`: the pragma's own line reports the
// reduction's set-up, which vectorises either way). The same equations as the solid loop
// below with S = 0; the lanes sum the neighbours in another order, so results differ from a
// scalar loop at round-off only, and are the same for any thread count (each particle's sums
// are its own). Until 2026-12-25 the portable build left this loop scalar: std::rint in the
// minimum image (SSE2 has no vector rint; nearest_integer now) and its selects, which GCC
// does not if-convert under -ftrapping-math (CMakeLists.txt now says -fno-trapping-math).
// Measured on the 3-D Sod tube (32,768 particles, 119 neighbours, one thread): the force
// pass 13.9 s with Eigen vectors, 13.2 s in this form while it stayed scalar, 8.4 s
// vectorised (SSE2, two lanes); 11.2 s with -march=native (AVX-512, where rint had a vector
// form) before that. The solid loop written the same way vectorised (eight lanes) but
// ran no faster than this Eigen one (6.3 s against 6.0 s on 115,712 particles, 13 steps):
// its 20 gathered loads a pair, not the arithmetic, bound it; it was not kept.
// Sw: balsara scales each pair's viscosity by the mean of the two Balsara factors
// (physics/balsara.hpp); morris_monaghan takes alpha_ij as the mean of the particles' own
// alphas and beta_ij = alpha_ij beta / alpha (physics/morris_monaghan.hpp), and writes
// d alpha_i / dt at the row's end: its div v_i = -(1/rho_i) sum_j m_j v_ij . grad_i W_ij is the
// continuity sum this loop gathers anyway (physics/velocity_div_curl.hpp's estimate, the same
// pair gradient), so the switch costs no neighbour loop of its own. (It had one: 40.7 s of a
// 115 s water job, beside 47.6 s for this pass.)
// Floor (density: continuity): the continuity floor of continuity_floor.hpp, as in the solid
// loop, with the summation density gathered beside the sums (one more kernel value a pair);
// off (summation density) it costs nothing.
template <int D, class K, ViscositySwitch Sw = ViscositySwitch::none, bool Floor = false>
void hydro_force_pass(ParticleSet<D>& ps, const NeighbourList& nl, const ForceParams<D>& fp) {
  const Rows rows = nl.rows(ps.n);
  const double* x = ps.x.data()->data();
  const double* v = ps.v.data()->data();
  const double* m = ps.m.data();
  const double* rho = ps.rho.data();
  const double* h = ps.h.data();
  const double* p = ps.p.data();
  const double* cs = ps.cs.data();
  const double* fb = Sw == ViscositySwitch::balsara           ? ps.balsara.data()
                     : Sw == ViscositySwitch::morris_monaghan ? ps.alpha_visc.data()
                                                              : nullptr;
  const std::uint64_t* first = nl.start;
  const std::uint32_t* cnt = nl.count;
  const std::uint32_t* idx = nl.index;
  double L[3] = {0.0, 0.0, 0.0}, iL[3] = {0.0, 0.0, 0.0};
  for (int a = 0; a < D; ++a) {
    L[a] = fp.per.length[a];
    iL[a] = fp.per.inv_length[a];
  }
  const double alpha = fp.alpha, beta = fp.beta;
  const double beta_per_alpha = alpha > 0.0 ? beta / alpha : 0.0;
#pragma omp parallel for schedule(dynamic, 256)
  for (std::int64_t r = 0; r < rows.count; ++r) {
    const std::int64_t i = static_cast<std::int64_t>(rows[r]);
    double xi[3], vi[3];
    for (int a = 0; a < 3; ++a) {
      xi[a] = a < D ? x[D * i + a] : 0.0;
      vi[a] = a < D ? v[D * i + a] : 0.0;
    }
    const double hi = h[i], ci = cs[i], rhoi = rho[i];
    const double Pi = p[i] / (rhoi * rhoi);
    const double fi = Sw != ViscositySwitch::none ? fb[i] : 1.0;
    double a0 = 0.0, a1 = 0.0, a2 = 0.0, du = 0.0, drho = 0.0, vsig = ci;
    double rho_sum = Floor ? m[i] * K::template W<D>(0.0, hi) : 0.0;  // summation density, the particle included
    const std::uint64_t k0 = first[i], k1 = k0 + cnt[i];
#pragma omp simd reduction(+ : a0, a1, a2, du, drho, rho_sum) reduction(max : vsig)
    for (std::uint64_t k = k0; k < k1; ++k) {
      const std::uint32_t j = idx[k];
      // Components as named scalars (a local array's initialisation stops the vectoriser).
      double dx0 = xi[0] - x[D * j], dx1 = 0.0, dx2 = 0.0;
      dx0 -= L[0] * nearest_integer(dx0 * iL[0]);  // minimum image (identity on open axes)
      const double dv0 = vi[0] - v[D * j];
      double dv1 = 0.0, dv2 = 0.0;
      if constexpr (D >= 2) {
        dx1 = xi[1] - x[D * j + 1];
        dx1 -= L[1] * nearest_integer(dx1 * iL[1]);
        dv1 = vi[1] - v[D * j + 1];
      }
      if constexpr (D >= 3) {
        dx2 = xi[2] - x[D * j + 2];
        dx2 -= L[2] * nearest_integer(dx2 * iL[2]);
        dv2 = vi[2] - v[D * j + 2];
      }
      const double r2 = dx0 * dx0 + dx1 * dx1 + dx2 * dx2;
      const double vdotx = dv0 * dx0 + dv1 * dx1 + dv2 * dx2;
      const double r = std::sqrt(r2);
      const double hj = h[j];
      const double dw = 0.5 * (K::template dWdr<D>(r, hi) + K::template dWdr<D>(r, hj));
      const double s = r > 0.0 ? dw / r : 0.0;  // grad W = s dx
      const double h_ij = 0.5 * (hi + hj);
      const double mu = viscosity_mu(vdotx, r2, h_ij);
      double pi_ij;
      if constexpr (Sw == ViscositySwitch::morris_monaghan) {
        const double a_ij = 0.5 * (fi + fb[j]);
        pi_ij = viscosity_pi(mu, 0.5 * (ci + cs[j]), 0.5 * (rhoi + rho[j]), a_ij, a_ij * beta_per_alpha);
      } else {
        pi_ij = viscosity_pi(mu, 0.5 * (ci + cs[j]), 0.5 * (rhoi + rho[j]), alpha, beta);
        if constexpr (Sw == ViscositySwitch::balsara) pi_ij *= 0.5 * (fi + fb[j]);
      }
      const double mj = m[j];
      const double Pj = p[j] / (rho[j] * rho[j]);
      const double f = mj * (Pi + Pj + pi_ij) * s;
      a0 -= f * dx0;
      a1 -= f * dx1;
      a2 -= f * dx2;
      const double dvgW = s * vdotx;
      du += mj * (Pi + 0.5 * pi_ij) * dvgW;
      drho += mj * dvgW;
      if constexpr (Floor) rho_sum += mj * K::template W<D>(r, hi);
      vsig = std::max(vsig, signal_velocity(ci, cs[j], vdotx, r));
    }
    Vec<D> acc;
    acc[0] = a0;
    if constexpr (D >= 2) acc[1] = a1;
    if constexpr (D >= 3) acc[2] = a2;
    ps.dv[i] = acc;
    ps.du[i] = du;
    ps.drho[i] = Floor ? floored_density_rate(rhoi, rho_sum, drho) : drho;
    ps.vsig[i] = vsig;
    ps.n_neighbours[i] = static_cast<std::int32_t>(cnt[i]);
    if constexpr (Sw == ViscositySwitch::morris_monaghan) ps.dalpha_visc[i] = alpha_rate(fi, -drho / rhoi, ci, hi, fp.mm);
  }
}

// Flags chosen once per run: Strength uses the full stress tensor and gathers the velocity
// gradient; ArtStress adds Monaghan's (2000) anti-clumping term, and its work to du, half to
// each particle of the pair (-1/2 m_j f^n (R_i + R_j) : (v_ij (x) grad W)), so that the total
// energy is conserved as for the physical stress. Corr (with Strength, sph.gradient_correction):
//  - strain_rate: grad_v_i = sum_j V_j (v_j - v_i) (x) grad_i W_ij times M_i^-1 (Randles &
//    Libersky 1996; M_i gathered here, see physics/gradient_correction.hpp), exact for a linear
//    velocity field, also at free surfaces. Only the stress rate changes; where |det M_i| <=
//    0.05 the raw sum is kept.
//  - full: grad_i W_ij becomes L_i grad_i W_ij in particle i's own terms (its stress, du, drho,
//    grad_v) and L_j grad_i W_ij in the neighbour's stress, L from gradient_correction_pass:
//    momentum, continuity and velocity gradient are exact for linear fields, the pair force
//    stays antisymmetric and du is still its work. The viscosity and the artificial stress
//    keep the plain gradient.
template <int D, class K, bool ArtStress, GradientCorrection Corr>
void solid_force_pass(ParticleSet<D>& ps, const NeighbourList& nl, const ForceParams<D>& fp) {
  const Rows rows = nl.rows(ps.n);
  const auto* x = ps.x.data();
  const auto* v = ps.v.data();
  const double* m = ps.m.data();
  const double* rho = ps.rho.data();
  const double* h = ps.h.data();
  const double* cs = ps.cs.data();
#pragma omp parallel for schedule(dynamic, 256)
  for (std::int64_t r = 0; r < rows.count; ++r) {
    const std::int64_t i = static_cast<std::int64_t>(rows[r]);
    const Vec<D> xi = x[i], vi = v[i];
    const double hi = h[i], ci = cs[i], rhoi = rho[i];
    Vec<D> acc = Vec<D>::Zero();
    Mat<D> gv = Mat<D>::Zero();
    Mat<D> gx = Mat<D>::Zero();  // M_i (strain_rate)
    const Sym<D> si = ps.sigma_rho2[i];
    Mat<D> Li;
    if constexpr (Corr == GradientCorrection::full) Li = ps.grad_corr[i];
    double du = 0.0, drho = 0.0, vsig = ci;
    double rho_sum = m[i] * K::template W<D>(0.0, hi);  // summation density (continuity_floor.hpp)
    const std::uint64_t b = nl.begin(i), e = nl.end(i);
    for (std::uint64_t k = b; k < e; ++k) {
      const std::uint32_t j = nl.index[k];
      const Vec<D> dx = fp.per.wrap(Vec<D>(xi - x[j]));
      const double r2 = dx.squaredNorm();
      const double r = std::sqrt(r2);
      const double hj = h[j];
      const double dw = 0.5 * (K::template dWdr<D>(r, hi) + K::template dWdr<D>(r, hj));
      const Vec<D> gW = (r > 0.0 ? dw / r : 0.0) * dx;
      const Vec<D> dv = vi - v[j];
      const double vdotx = dv.dot(dx);
      const double h_ij = 0.5 * (hi + hj);
      const double mu = viscosity_mu(vdotx, r2, h_ij);
      const double pi_ij = viscosity_pi(mu, 0.5 * (ci + cs[j]), 0.5 * (rhoi + rho[j]), fp.alpha, fp.beta);
      const double mj = m[j];
      const double dvgW = dv.dot(gW);
      rho_sum += mj * K::template W<D>(r, hi);
      {
        Vec<D> gWi = gW, gWj = gW;  // grad W for particle i's terms and for the neighbour's stress
        if constexpr (Corr == GradientCorrection::full) {
          gWi = Li * gW;
          gWj = ps.grad_corr[j] * gW;
        }
        const Vec<D> si_g = si.times(gWi);
        acc += mj * (si_g + ps.sigma_rho2[j].times(gWj) - pi_ij * gW);
        if constexpr (ArtStress) {
          // f = W(r, h) / W(dp, h): the h^-D factors cancel, so evaluate both at h = 1.
          const double f = K::template W<D>(r / h_ij, 1.0) * fp.art_w_dp;
          const Mat<D> art = std::pow(f, fp.art_n) * (ps.R_art[i] + ps.R_art[j]);
          acc += mj * (art * gW);
          du -= 0.5 * mj * dv.dot(art * gW);
        }
        du += -mj * dv.dot(si_g) + 0.5 * mj * pi_ij * dvgW;
        drho += mj * dv.dot(gWi);
        gv -= (mj / rho[j]) * dv * gWi.transpose();
        if constexpr (Corr == GradientCorrection::strain_rate) gx -= (mj / rho[j]) * dx * gW.transpose();
      }
      vsig = std::max(vsig, signal_velocity(ci, cs[j], vdotx, r));
    }
    ps.dv[i] = acc;
    ps.du[i] = du;
    ps.drho[i] = floored_density_rate(rhoi, rho_sum, drho);
    ps.vsig[i] = vsig;
    ps.n_neighbours[i] = static_cast<std::int32_t>(e - b);
    if constexpr (Corr == GradientCorrection::strain_rate)
      if (std::abs(gx.determinant()) > kCorrectionMinDet) gv = (gv * gx.inverse()).eval();
    // Hooke with the Jaumann rate from this row's velocity gradient (strength.hpp), so that no
    // field holds the gradient between passes.
    ps.dS[i] = Sym<D>(deviatoric_stress_rate<D>(gv, ps.S[i].mat(), fp.shear_modulus[ps.material[i]]));
  }
}

template <int D, class K, bool Strength, bool ArtStress, GradientCorrection Corr = GradientCorrection::none>
void force_pass(ParticleSet<D>& ps, const NeighbourList& nl, const ForceParams<D>& fp) {
  if constexpr (Strength) solid_force_pass<D, K, ArtStress, Corr>(ps, nl, fp);
  else hydro_force_pass<D, K>(ps, nl, fp);
}

}  // namespace isph::physics
