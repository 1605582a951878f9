// Multiple time stepping for self-gravity (gravity.every: K > 1), the impulse form of r-RESPA
// (Tuckerman, Berne & Martyna 1992, J. Chem. Phys. 97, 1990). In a self-gravitating rocky
// body the hydrodynamic step follows the sound speed, C h / c, while gravity changes on the
// free-fall time 1/sqrt(G rho), hundreds of those steps; yet the tree walk costs more than the
// SPH forces. So gravity is evaluated once per long step T and applied as two half kicks
// around ordinary leapfrog steps with the other forces:
//   v += T/2 a_grav(x0);   leapfrog steps with the SPH forces alone over T;   v += T/2 a_grav(x1)
// which stays second order and time-reversible (a symplectic splitting of the two forces).
// The SPH forces depend on the velocity too (viscosity, the work in du): each inner
// evaluation sees v with the gravity of the long step so far, not the half kick taken
// ahead of it (without that the Evrard-like collapse of a gas ball lost 12 % of its energy
// at the bounce).
// T is K times the first inner step (its Courant, force and damage limits), at most the force
// limit of gravity alone, f sqrt(h / |a_grav|), and at most a tenth of the shortest free-fall
// time 1/sqrt(G rho) (integrate/gravity_kicks.hpp: so it shrinks where the matter is
// compressed, in a collapse or a bounce), and lands on the output times as a global step does; the inner steps choose their own lengths and land exactly on T's end. One call is one
// long step, so snapshots, checkpoints and diagnostics fall between long steps, where a_grav
// and phi belong to the positions; the checkpoint holds them (the leapfrog's derived fields),
// so a resumed run continues bitwise. `steps` counts long steps; result.json `substeps` the
// inner ones.
//
// What it does not do: the adaptive-softening correction rides with gravity on the long
// step (it is part of a_grav); a particle that must not feel gravity for a while (a fixed
// particle) is skipped in the kicks.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "integrate/gravity_kicks.hpp"
#include "integrate/integrator.hpp"
#include "integrate/reorder.hpp"

namespace isph {

template <int D>
StepReport TimeIntegrator<D>::step_multirate(State<D>& s, double t_limit) {
  const auto& tc = model_.scene().time;
  auto& ps = s.ps;
  const std::int64_t n = static_cast<std::int64_t>(ps.n);
  StepReport rep;
  if (s.step == 0) sort_particles(s);
  if (s.step == 0 || !s.derived_current) {
    model_.fast_derivatives(s);
    model_.slow_derivatives(s);
  }
  const double dt_min = dt_floor();

  // The long step.
  rep.choice = model_.time_step(s);  // the SPH forces' limits: dv holds them alone
  if (s.step == 0 && tc.dt_initial > 0.0) rep.choice.take(tc.dt_initial, StepLimit::maximum, -1);
  double big = model_.scene().gravity.every * rep.choice.dt;
  // Gravity's own limits (integrate/gravity_kicks.hpp).
  const double pull = gravity_step_limit(ps, tc.force_factor, model_.scene().gravity.G);
  const double t0 = s.t;
  bool lands = false;
  big = fit_to_limit(std::min(big, pull), t_limit - t0, lands);
  const double t_end = lands ? t_limit : t0 + big;

  gravity_kick(ps, 0.5 * big);
  for (bool last = false; !last;) {  // leapfrog steps with the SPH forces, landing on t_end
    StepChoice c = model_.time_step(s);
    const double dt = fit_to_limit(c.dt, t_end - s.t, last);
    if (!(dt >= dt_min) && !last) step_floor_error(s, dt, dt_min, c);
    auto sl = slots(s);
    save_start(sl);
    predict(sl, dt, true);
    s.t = last ? t_end : s.t + dt;
    model_.wrap_positions(s);
    // The SPH forces depend on velocity (viscosity, du): they see the velocity with the
    // gravity of the long step so far, (t - t0) a_grav, not the kick T/2 a_grav taken ahead
    // of it (the corrector below starts from y0 again, so v needs no restoring).
    gravity_kick(ps, s.t - t0 - 0.5 * big);
    model_.fast_derivatives(s);
    sl = slots(s);
    correct(sl, dt, true);
    model_.after_step(s);
    ++substeps_;
    particle_updates_ += n;
    if (c.dt < rep.choice.dt) rep.choice = c;
  }
  model_.slow_derivatives(s);
  gravity_kick(ps, 0.5 * big);

  s.dt_last = big;
  ++s.step;
  check_finite(s);
  if (s.step % kReorderEvery == 0) sort_particles(s);
  model_.equation_of_state(s);
  s.derived_current = true;
  return rep;
}

template StepReport TimeIntegrator<1>::step_multirate(State<1>&, double);
template StepReport TimeIntegrator<2>::step_multirate(State<2>&, double);
template StepReport TimeIntegrator<3>::step_multirate(State<3>&, double);

}  // namespace isph
