// Individual time steps (time.stepping: individual): hierarchical power-of-two time bins, as
// in Gadget-2 (Springel 2005, MNRAS 364, 1105, sect. 5) and SWIFT, on this code's
// kick-drift-kick form of the leapfrog (integrate/integrator.hpp).
//
// One call is one block, from all particles synchronised to all synchronised again, so that
// snapshots, checkpoints, diagnostics and the re-sort only ever see a synchronised state.
// At the block's start each particle takes the coarsest bin b whose step block / 2^b fits its
// own limit (Courant, force, damage: Model::particle_steps); the block is 2^k times the
// smallest step, with the largest k <= bins (time.bins, default 10) that keeps it within
// the longest particle step, and lands on the output time as a global step does. Time inside the block is counted in integer ticks of block / 2^40, so every
// step boundary is exact. With time.bins: 0 every particle takes the smallest step: the
// global leapfrog, bitwise.
//
// A sub-step ends where the earliest step ends. Every particle is first drifted to that time,
// with the values at the start of its own step (Y0, rate f0, tau since then):
//   x = x0 + tau xdot0 + tau^2/2 a0,   Y = Y0 + tau f0 (v, u, rho, S, D^(1/3), alpha)
// (the leapfrog's drift and its prediction). The particles whose step ends there (the active
// rows) are evaluated, the pair passes over their rows alone, and kicked,
//   Y1 = Y0 + dt/2 (f0 + f1),  the positions kept as drifted,
// then corrected (damage clamp, plastic return, h) and given their next bin: the coarsest
// that fits their new limit and on whose grid the current tick lies (a step never straddles
// the bin's boundaries, so the block ends synchronised). Particles that are not active keep
// their Y0, f0: their drifted values are only what their neighbours see.
//
// Time-step limiter (Saitoh & Makino 2009, ApJ 697, L99; SWIFT's limiter): no particle may
// step more than 2^2 times longer than a neighbour. At the block's start the bins are raised
// to that bound; during the block an active particle wakes every neighbour whose step is too
// long, shortening that step to end at the next tick of the bin it must have (the kick takes
// any step length, so nothing else changes). Without it a quiet target particle on a long
// step would not see an impactor arrive.
//
// Gravity on the block (gravity.every: K > 1): the block is the long step of the multirate
// scheme (integrate/multirate_gravity.cpp), its r-RESPA kicks v += T/2 a_grav before the first
// sub-step and after the last, gravity evaluated once per block at the synchronised positions
// and the sub-steps with the other forces alone. As there, every evaluation sees the velocity
// with the gravity of the block so far (the drift starts from y0 again at every sub-step, so v
// needs no restoring), and the block is at most K times its shortest step (the same meaning
// of K as for global steps) and within gravity's own limits (integrate/gravity_kicks.hpp).
// Without it, gravity is evaluated at every sub-step like the other passes.
//
// What this does not do, and why: the passes that sum over pairs compute the active rows only,
// but the per-particle passes (EOS, damage, stress), the drift and the neighbour-list test
// run over all particles at every sub-step, and with gravity at every sub-step the tree is
// rebuilt and the adaptive-softening sums taken for all (the walk is for the active rows);
// momentum is conserved by the pair terms only where both particles share a step
// (the scheme is not symplectic across bins), so its error grows with the bins in use.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "integrate/gravity_kicks.hpp"
#include "integrate/integrator.hpp"
#include "integrate/reorder.hpp"

namespace isph {

namespace {

constexpr int kMaxBin = 40;                                    // the finest bin: block / 2^40
constexpr std::int64_t kBlockTicks = std::int64_t{1} << kMaxBin;  // ticks in a block
constexpr int kLimiterBins = 2;    // neighbours' steps differ by at most 2^2

inline std::int64_t bin_ticks(int b) noexcept { return kBlockTicks >> b; }

// The coarsest bin whose step block / 2^b is within dt; kMaxBin + 1 when none is.
inline int bin_for(double dt, double block) noexcept {
  int b = 0;
  double step = block;
  while (b <= kMaxBin && step > dt) {
    step *= 0.5;
    ++b;
  }
  return b;
}

// The coarsest bin on whose grid tick t lies (t > 0).
inline int coarsest_aligned(std::int64_t t) noexcept {
  return kMaxBin - __builtin_ctzll(static_cast<unsigned long long>(t));
}

}  // namespace

template <int D>
void TimeIntegrator<D>::save_rows_start(State<D>& s, Rows rows) {
  const auto sl = slots(s);
  const std::size_t n = s.ps.n;
  for (std::size_t k = 0; k < sl.size(); ++k) {
    const std::size_t c = sl[k].len / std::max<std::size_t>(n, 1);
    double *y0 = y0_[k].data(), *f0 = f0_[k].data();
    const double *y = sl[k].y, *f = sl[k].dy;
#pragma omp parallel for schedule(static)
    for (std::int64_t r = 0; r < rows.count; ++r) {
      const std::size_t i = rows[r];
      for (std::size_t q = c * i; q < c * (i + 1); ++q) {
        y0[q] = y[q];
        f0[q] = f[q];
      }
    }
  }
}

template <int D>
StepReport TimeIntegrator<D>::step_individual(State<D>& s, double t_limit) {
  const auto& tc = model_.scene().time;
  auto& ps = s.ps;
  const std::size_t n = ps.n;
  const std::int64_t ni = static_cast<std::int64_t>(n);
  StepReport rep;

  // Gravity on the block: evaluated at the block's ends, the sub-steps without it.
  const bool slow = model_.scene().gravity.every > 1 && model_.scene().physics.gravity != GravityMethod::none;
  auto evaluate = [&] { slow ? model_.fast_derivatives(s) : model_.derivatives(s); };

  if (s.step == 0) sort_particles(s);
  model_.select_all_rows();
  if (s.step == 0 || !s.derived_current) model_.derivatives(s);  // with gravity, slow or not
  if (!model_.lists_complete()) model_.refresh_neighbours(s);  // the limiter reads every list
  const double dt_min = dt_floor();

  // The block and the bins at its start.
  dt_.assign(n, 0.0);
  rep.choice = model_.particle_steps(s, Rows::all(n), dt_);
  if (s.step == 0 && tc.dt_initial > 0.0) {
    for (double& d : dt_) d = std::min(d, tc.dt_initial);
    rep.choice.take(tc.dt_initial, StepLimit::maximum, -1);
  }
  if (!(rep.choice.dt > 0.0)) check_finite(s);  // a NaN rate names its particle there
  if (!(rep.choice.dt >= dt_min)) step_floor_error(s, rep.choice.dt, dt_min, rep.choice);
  double largest = 0.0;
#pragma omp parallel for schedule(static) reduction(max : largest)
  for (std::int64_t i = 0; i < ni; ++i) largest = std::max(largest, dt_[i]);
  // The smallest step sets the finest bin exactly (power-of-two rounding costs the particles
  // that limit the run nothing); the block is the largest 2^k of it within the longest step.
  // With gravity on the block it is the largest 2^k within K of the shortest steps and
  // gravity's limits instead, longer than the longest step if need be (the coarsest bin then
  // steps more than once in it): a body whose particles share one step (at rest, settling)
  // walks the tree once per K steps, not at each.
  int depth = 0;
  const double reach =
      slow ? std::min(model_.scene().gravity.every * rep.choice.dt,
                      gravity_step_limit(ps, tc.force_factor, model_.scene().gravity.G))
           : largest;
  while (depth < tc.bins && std::ldexp(rep.choice.dt, depth + 1) <= reach) ++depth;
  const double t0 = s.t;
  bool lands = false;
  const double block = fit_to_limit(std::min(std::ldexp(rep.choice.dt, depth), reach), t_limit - t0, lands);
  const double tick = std::ldexp(block, -kMaxBin);

  bin_.resize(n);
  woken_.assign(n, 0);
  t_begin_.assign(n, 0);
  t_end_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < ni; ++i) woken_[i] = static_cast<std::int8_t>(std::min(bin_for(dt_[i], block), kMaxBin));
  {  // the limiter over the lists: no bin coarser than a neighbour's by more than kLimiterBins
    const NeighbourList& nl = model_.neighbours();
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < ni; ++i) {
      int b = woken_[i];
      for (std::uint64_t k = nl.begin(i); k < nl.end(i); ++k) b = std::max(b, woken_[nl.index[k]] - kLimiterBins);
      bin_[i] = static_cast<std::int8_t>(b);
      t_end_[i] = bin_ticks(b);
    }
  }
  std::fill(woken_.begin(), woken_.end(), 0);

  if (slow) gravity_kick(ps, 0.5 * block);  // before the start is saved: v0 holds the kick
  auto sl = slots(s);
  save_start(sl);

  int finest = 0;
  for (;;) {
    // The next time a step ends; drift everyone there.
    std::int64_t now = kBlockTicks;
#pragma omp parallel for schedule(static) reduction(min : now)
    for (std::int64_t i = 0; i < ni; ++i) now = std::min(now, t_end_[i]);
    for (std::size_t k = 0; k < sl.size(); ++k) {
      const std::size_t c = sl[k].len / std::max<std::size_t>(n, 1);
      double* y = sl[k].y;
      const double *y0 = y0_[k].data(), *f0 = f0_[k].data(), *a0 = f0_[1].data();
      const bool position = k == 0;
#pragma omp parallel for schedule(static)
      for (std::int64_t i = 0; i < ni; ++i) {
        const double tau = static_cast<double>(now - t_begin_[i]) * tick;
        for (std::size_t q = c * i; q < c * (i + 1); ++q) y[q] = y0[q] + tau * f0[q];
        if (position)
          for (std::size_t q = c * i; q < c * (i + 1); ++q) y[q] += 0.5 * tau * tau * a0[q];
      }
    }
    s.t = now == kBlockTicks && lands ? t_limit : t0 + static_cast<double>(now) * tick;
    model_.wrap_positions(s);
    // The velocity with the gravity of the block so far, (t - t0) a_grav, not the kick T/2
    // a_grav taken ahead of it (the drift above started from y0: nothing to restore).
    if (slow) gravity_kick(ps, s.t - t0 - 0.5 * block);

    // The active rows: evaluate, kick, correct.
    active_.clear();
    for (std::size_t i = 0; i < n; ++i)
      if (t_end_[i] == now) active_.push_back(static_cast<std::uint32_t>(i));
    const bool everyone = active_.size() == n;
    if (everyone) model_.select_all_rows();
    else model_.select_rows(active_, n);
    const Rows rows = model_.neighbours().rows(n);  // the selection just made
    evaluate();
    sl = slots(s);
    for (std::size_t k = 1; k < sl.size(); ++k) {
      const std::size_t c = sl[k].len / std::max<std::size_t>(n, 1);
      double* y = sl[k].y;
      const double *y0 = y0_[k].data(), *f0 = f0_[k].data(), *f1 = sl[k].dy;
#pragma omp parallel for schedule(static)
      for (std::int64_t r = 0; r < rows.count; ++r) {
        const std::size_t i = rows[r];
        const double dt = static_cast<double>(now - t_begin_[i]) * tick;
        // (y0 + dt/2 f0) + dt/2 f1, the global step's sum (integrator.cpp) to the bit
        for (std::size_t q = c * i; q < c * (i + 1); ++q) y[q] = (y0[q] + 0.5 * dt * f0[q]) + 0.5 * dt * f1[q];
      }
    }
    model_.after_substep(s, rows);
    ++substeps_;
    particle_updates_ += rows.count;
    if (now == kBlockTicks) break;

    // Their next steps: the coarsest bin that fits and on whose grid `now` lies.
    const StepChoice c = model_.particle_steps(s, rows, dt_);
    if (!(c.dt > 0.0)) check_finite(s);
    if (!(c.dt >= dt_min)) step_floor_error(s, c.dt, dt_min, c);
    if (c.dt < rep.choice.dt) rep.choice = c;
    const int aligned = coarsest_aligned(now);
    for (std::int64_t r = 0; r < rows.count; ++r) {
      const std::size_t i = rows[r];
      const int b = std::max(bin_for(dt_[i], block), aligned);
      if (b > kMaxBin) step_floor_error(s, dt_[i], std::ldexp(block, -kMaxBin), c);
      bin_[i] = static_cast<std::int8_t>(b);
      woken_[i] = 1;  // here: active
    }
    // The limiter: wake the neighbours whose steps are too long (serial, so the order of
    // the rows cannot matter: bins only rise and ends only come earlier).
    const NeighbourList& nl = model_.neighbours();
    for (std::int64_t r = 0; r < rows.count; ++r) {
      const std::size_t i = rows[r];
      const int bound = bin_[i] - kLimiterBins;
      for (std::uint64_t k = nl.begin(i); k < nl.end(i); ++k) {
        const std::uint32_t j = nl.index[k];
        if (bin_[j] >= bound) continue;
        bin_[j] = static_cast<std::int8_t>(bound);
        if (woken_[j]) continue;  // active: its end is set below
        const std::int64_t step = bin_ticks(bound);
        t_end_[j] = std::min(t_end_[j], (now / step + 1) * step);
      }
    }
    for (std::int64_t r = 0; r < rows.count; ++r) {
      const std::size_t i = rows[r];
      t_begin_[i] = now;
      t_end_[i] = now + bin_ticks(bin_[i]);
      woken_[i] = 0;
      finest = std::max(finest, static_cast<int>(bin_[i]));
    }
    save_rows_start(s, rows);
  }

  finest_bin_ = std::max(finest_bin_, finest);
  if (slow) {  // gravity at the synchronised positions (every row), and the block's second kick
    model_.select_all_rows();
    model_.slow_derivatives(s);
    gravity_kick(ps, 0.5 * block);
  }
  s.dt_last = block;
  ++s.step;
  check_finite(s);
  if (s.step % kReorderEvery == 0) sort_particles(s);
  model_.select_all_rows();
  model_.equation_of_state(s);  // p and cs of the kicked state (the passes saw the drifted one)
  s.derived_current = true;
  return rep;
}

template StepReport TimeIntegrator<1>::step_individual(State<1>&, double);
template StepReport TimeIntegrator<2>::step_individual(State<2>&, double);
template StepReport TimeIntegrator<3>::step_individual(State<3>&, double);
template void TimeIntegrator<1>::save_rows_start(State<1>&, Rows);
template void TimeIntegrator<2>::save_rows_start(State<2>&, Rows);
template void TimeIntegrator<3>::save_rows_start(State<3>&, Rows);

}  // namespace isph
