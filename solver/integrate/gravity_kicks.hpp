#pragma once
// The long gravity step's pieces (gravity.every > 1), shared by the global multirate step
// (multirate_gravity.cpp) and individual steps (individual_steps.cpp): the kicks with a_grav,
// and gravity's own bounds on the long step.
#include <algorithm>
#include <cstdint>
#include <limits>

#include "integrate/timestep.hpp"
#include "particles/particle_set.hpp"

namespace isph {

// The long step as a fraction of the shortest local free-fall time 1/sqrt(G rho) (see
// gravity_step_limit).
inline constexpr double kGravityFreeFall = 0.1;

// v += w a_grav for every particle that moves.
template <int D>
void gravity_kick(ParticleSet<D>& ps, double w) {
  const std::int64_t n = static_cast<std::int64_t>(ps.n);
  const bool fixed = ps.groups.fixed;
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i)
    if (!fixed || !ps.fixed[i]) ps.v[i] += w * ps.a_grav[i];
}

// Gravity's bounds on the long step: its force criterion, f sqrt(h / |a_grav|), and a
// fraction kGravityFreeFall of the shortest free-fall time 1/sqrt(G rho_i). The splitting's
// error is that of a leapfrog step T for gravity alone: of order (T omega)^2, where omega is
// the fastest rate gravity drives, the Jeans rate sqrt(4 pi G rho) of the densest matter
// (Tuckerman, Berne & Martyna 1992 for the splitting's stability, T omega < 2). In a
// collapse or a bounce the density rises and the long step falls back towards the short one.
// How fast the mass moves does not enter: a body that moves as a whole (a hit-and-run
// runner, an ejecta plume) drags its own field along, and the field of the others changes
// on their distance, not on h. (Until 2026-12-25 the bound was that no particle move more
// than h/4 relative to the centre of mass, which held a runner leaving at 2 v_esc to three
// short steps a tree walk: bench/scaling/README.md has the comparison.)
template <int D>
double gravity_step_limit(const ParticleSet<D>& ps, double force_factor, double G) {
  const std::int64_t n = static_cast<std::int64_t>(ps.n);
  double pull = std::numeric_limits<double>::infinity(), rho_max = 0.0;
#pragma omp parallel for schedule(static) reduction(min : pull) reduction(max : rho_max)
  for (std::int64_t i = 0; i < n; ++i) {
    pull = std::min(pull, force_dt(force_factor, ps.h[i], ps.a_grav[i].norm()));
    rho_max = std::max(rho_max, ps.rho[i]);
  }
  if (G > 0.0 && rho_max > 0.0) pull = std::min(pull, kGravityFreeFall / std::sqrt(G * rho_max));
  return pull;
}

}  // namespace isph
