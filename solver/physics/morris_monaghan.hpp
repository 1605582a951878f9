#pragma once
// Morris & Monaghan's (1997, J. Comput. Phys. 136, 41) time-dependent artificial viscosity:
// every particle carries its own alpha, integrated with the other fields,
//   d alpha_i / dt = -(alpha_i - alpha_min) / tau_i + max(-div v_i, 0) (alpha_max - alpha_i),
//   tau_i = h_i / (l c_i),
// with the source of Rosswog et al. (2000, A&A 360, 171) that keeps alpha below the ceiling,
// alpha_max = sph.viscosity.alpha, alpha_min = sph.viscosity.alpha_min (0.1), l =
// sph.viscosity.decay (0.1: alpha relaxes over ~10 sound-crossing times of h). A pair uses
// alpha_ij = (alpha_i + alpha_j) / 2 and beta_ij = alpha_ij beta / alpha (the ratio of the
// constant scheme kept). A shock raises alpha within a few h of its front; behind it, and in
// any flow that is not compressed, the viscosity decays to alpha_min.
#include <algorithm>
#include <cstdint>

#include "physics/velocity_div_curl.hpp"

namespace isph::physics {

struct MorrisMonaghanParams {
  double alpha_min = 0.1, alpha_max = 1.0, decay = 0.1;
};

// The rate of alpha from the velocity divergence (1/s), sound speed and h.
inline double alpha_rate(double alpha, double div_v, double cs, double h, const MorrisMonaghanParams& p) noexcept {
  const double tau = h / (p.decay * cs);
  return -(alpha - p.alpha_min) / tau + std::max(-div_v, 0.0) * (p.alpha_max - alpha);
}

template <int D, class K>
void morris_monaghan_pass(ParticleSet<D>& ps, const NeighbourList& nl, const Periodicity<D>& per,
                          const MorrisMonaghanParams& p) {
  const Rows rows = nl.rows(ps.n);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::int64_t r = 0; r < rows.count; ++r) {
    const std::int64_t i = static_cast<std::int64_t>(rows[r]);
    const DivCurl dc = velocity_div_curl<D, K>(ps, nl, per, static_cast<std::size_t>(i));
    ps.dalpha_visc[i] = alpha_rate(ps.alpha_visc[i], dc.div, ps.cs[i], ps.h[i], p);
  }
}

}  // namespace isph::physics
