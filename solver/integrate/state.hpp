#pragma once
// The evolving state of one run: particles plus the integrator's clock. Everything here
// (with the restart fields of the particles) is what a checkpoint must hold.
#include "particles/particle_set.hpp"

namespace isph {

template <int D>
struct State {
  ParticleSet<D> ps;
  double t = 0.0;
  long step = 0;
  double dt_last = 0.0;  // the previous step's dt
  double dt_next = 0.0;  // rk2_adaptive: the step size its error control proposes (0: none yet)
  // Not part of the state proper (never checkpointed): the derived fields (p, cs, rates,
  // a_grav, phi, ...) belong to the current positions. The integrator sets it after the
  // evaluation that ends each step, so diagnostics see the energies of the final positions.
  // Whoever changes the state between steps (a drive, damping, a test) sets it to false.
  bool derived_current = false;
};

}  // namespace isph
