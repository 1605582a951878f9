#pragma once
// Balsara's (1995, J. Comput. Phys. 121, 357) viscosity switch: per particle
//   f_i = |div v|_i / (|div v|_i + |curl v|_i + 1e-4 c_i / h_i),
// with the SPH estimates (Monaghan 1992, eq. 3.3 and its curl)
//   div v_i  = -(1 / rho_i) sum_j m_j v_ij . grad_i W_ij,
//   curl v_i =  (1 / rho_i) sum_j m_j v_ij x grad_i W_ij,   v_ij = v_i - v_j,
// and the pair's viscosity Pi_ij scaled by (f_i + f_j) / 2 in the force pass (as SWIFT,
// Gadget-2 and miluphcuda do). In a compression (a shock, a head-on impact) f -> 1 and the
// viscosity stays; in a shear or rotation f -> 0 and it goes (a rotating or orbiting body no
// longer heats). In 1-D there is no curl: f = 1 but where div v is below the floor.
#include <algorithm>
#include <cmath>

#include "kernels/kernel.hpp"
#include "particles/particle_set.hpp"
#include "tree/neighbours.hpp"
#include "tree/periodicity.hpp"

namespace isph::physics {

// Balsara's factor from |div v| and |curl v| (1/s), the sound speed and h.
inline double balsara_factor(double div_v, double curl_v, double cs, double h) noexcept {
  const double d = std::abs(div_v);
  return d / (d + curl_v + 1e-4 * cs / h);
}

template <int D, class K>
void balsara_pass(ParticleSet<D>& ps, const NeighbourList& nl, const Periodicity<D>& per) {
  const std::int64_t n = static_cast<std::int64_t>(ps.n);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec<D> xi = ps.x[i], vi = ps.v[i];
    const double hi = ps.h[i];
    double div = 0.0;
    Vec<3> curl = Vec<3>::Zero();
    for (std::uint64_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      const std::uint32_t j = nl.index[k];
      const Vec<D> dx = per.wrap(Vec<D>(xi - ps.x[j]));
      const double r = dx.norm();
      const double dw = 0.5 * (K::template dWdr<D>(r, hi) + K::template dWdr<D>(r, ps.h[j]));
      const Vec<D> gW = (r > 0.0 ? dw / r : 0.0) * dx;
      const Vec<D> dv = vi - ps.v[j];
      const double mj = ps.m[j];
      div -= mj * dv.dot(gW);
      if constexpr (D == 2) curl[2] += mj * (dv[0] * gW[1] - dv[1] * gW[0]);
      if constexpr (D == 3) curl += mj * Vec<3>(dv.cross(gW));
    }
    const double irho = 1.0 / ps.rho[i];
    ps.balsara[i] = balsara_factor(div * irho, curl.norm() * irho, ps.cs[i], hi);
  }
}

}  // namespace isph::physics
