#pragma once
// Balsara's (1995, J. Comput. Phys. 121, 357) viscosity switch: per particle
//   f_i = |div v|_i / (|div v|_i + |curl v|_i + 1e-4 c_i / h_i),
// with the SPH estimates of physics/velocity_div_curl.hpp, and the pair's viscosity Pi_ij
// scaled by (f_i + f_j) / 2 in the force pass (as SWIFT, Gadget-2 and miluphcuda do). In a compression (a shock, a head-on impact) f -> 1 and the
// viscosity stays; in a shear or rotation f -> 0 and it goes (a rotating or orbiting body no
// longer heats). In 1-D there is no curl: f = 1 but where div v is below the floor.
#include <algorithm>
#include <cmath>

#include "physics/velocity_div_curl.hpp"

namespace isph::physics {

// Balsara's factor from |div v| and |curl v| (1/s), the sound speed and h.
inline double balsara_factor(double div_v, double curl_v, double cs, double h) noexcept {
  const double d = std::abs(div_v);
  return d / (d + curl_v + 1e-4 * cs / h);
}

template <int D, class K>
void balsara_pass(ParticleSet<D>& ps, const NeighbourList& nl, const Periodicity<D>& per) {
  const Rows rows = nl.rows(ps.n);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::int64_t r = 0; r < rows.count; ++r) {
    const std::int64_t i = static_cast<std::int64_t>(rows[r]);
    const DivCurl dc = velocity_div_curl<D, K>(ps, nl, per, static_cast<std::size_t>(i));
    ps.balsara[i] = balsara_factor(dc.div, dc.curl, ps.cs[i], ps.h[i]);
  }
}

}  // namespace isph::physics
