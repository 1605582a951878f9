#include <algorithm>
#include <cmath>
#include <limits>

#include "integrate/model.hpp"
#include "physics/solid_sound_speed.hpp"
#include "physics/plasticity.hpp"
#include "scene/field_groups.hpp"

namespace isph {

template <int D>
Model<D>::Model(const Scene& scene) : scene_(scene) {
  groups_ = isph::field_groups(scene);

  std::vector<EosConfig> eos;
  for (const auto& m : scene.materials) eos.push_back(m.eos);
  eos_ = make_eos_table(eos);
  for (const auto& m : scene.materials) {
    MaterialConstants c;
    c.solid = scene.physics.strength && m.eos.type != EosType::ideal_gas;
    c.shear_modulus = c.solid ? m.shear_modulus : 0.0;
    c.yield_stress = m.yield_stress;
    mat_.push_back(c);
    physics::DamageMaterial dm;
    if (groups_.damage && m.weibull && c.solid) {
      const double K = bulk_modulus(m.eos);
      dm.brittle = true;
      dm.young = physics::young_modulus(K, m.shear_modulus);
      dm.crack_speed = physics::crack_speed(K, m.shear_modulus, m.eos.rho0);
    }
    damage_mat_.push_back(dm);
    shear_modulus_.push_back(c.shear_modulus);
    yield_stress_.push_back(c.solid && scene.physics.plasticity == Plasticity::von_mises ? c.yield_stress : 0.0);
  }
  if (scene.domain) {
    Vec<D> lo, hi;
    for (int k = 0; k < D; ++k) {
      lo[k] = scene.domain->min[k];
      hi[k] = scene.domain->max[k];
    }
    per_ = Periodicity<D>::box(lo, hi, scene.domain->periodic);
    domain_min_ = lo;
  } else {
    per_ = Periodicity<D>::open();
  }
  support_ = kernel_support(scene.sph.kernel);
  finder_ = NeighbourFinder<D>(support_, scene.sph.neighbours_skin, per_);
  force_params_.alpha = scene.sph.alpha;
  force_params_.beta = scene.sph.beta;
  force_params_.per = per_;
  force_params_.shear_modulus = shear_modulus_;
  force_params_.art_n = scene.sph.artificial_stress_n;
  force_params_.mm = {scene.sph.alpha_min, scene.sph.alpha, scene.sph.alpha_decay};
  force_params_.art_w_dp = dispatch_kernel(scene.sph.kernel, [&](auto k) {
    using K = decltype(k);
    return 1.0 / K::template W<D>(1.0 / scene.sph.eta, 1.0);
  });
  build_passes();
}

template <int D>
std::vector<std::string> Model<D>::pass_names() const {
  std::vector<std::string> names;
  for (const auto& p : passes_) names.emplace_back(p.name);
  return names;
}

template <int D>
void Model<D>::find_neighbours(State<D>& s) {
  const bool gravity = scene_.physics.gravity != GravityMethod::none;
  // The adaptive-softening correction sums over every particle's list (physics/gravity.hpp):
  // an evaluation with gravity filters the lists for all rows, whichever rows the passes
  // compute. Without it (fast_derivatives: gravity on the long step or the block) the rows'
  // lists are enough: the evaluation that gravity then follows, at the block's end, has
  // every row active.
  const bool rows_only = !nl_.all_rows;
  const bool with_gravity = gravity && !fast_only_;
  if (with_gravity && rows_only) nl_.all_rows = true;
  finder_.update(tree_, s.ps.x, s.ps.h, with_gravity, nl_);
  lists_complete_ = nl_.all_rows;
  if (with_gravity && rows_only) nl_.all_rows = false;
}

template <int D>
void Model<D>::select_rows(const std::vector<std::uint32_t>& active, std::size_t n) {
  auto& mask = nl_.active_mask;
  if (mask.size() != n) mask.assign(n, 0);
  else
    for (const std::uint32_t i : nl_.active) mask[i] = 0;
  nl_.all_rows = false;
  nl_.active.assign(active.begin(), active.end());
  for (const std::uint32_t i : nl_.active) mask[i] = 1;
}

template <int D>
void Model<D>::refresh_neighbours(State<D>& s) {
  select_all_rows();
  find_neighbours(s);
}

template <int D>
void Model<D>::equation_of_state(State<D>& s) const {
  undamaged_equation_of_state(s);
  if (!groups_.damage) return;
  auto& ps = s.ps;
  for (std::size_t i = 0; i < ps.n; ++i) ps.p[i] = physics::damaged_pressure(ps.p[i], ps.damage[i]);
}

template <int D>
void Model<D>::undamaged_equation_of_state(State<D>& s) const {
  auto& ps = s.ps;
  const std::int64_t n = static_cast<std::int64_t>(ps.n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const int mi = ps.material[i];
    const auto r = eos_[mi].evaluate(ps.rho[i], ps.u[i]);
    ps.p[i] = r.p;
    // With strength the signal travels at the longitudinal speed (physics/solid_sound_speed.hpp).
    ps.cs[i] = physics::solid_sound_speed(r.cs, mat_[mi].shear_modulus, ps.rho[i], eos_[mi].cfg.rho0);
  }
}

template <int D>
StepChoice Model<D>::time_step(const State<D>& s) const {
  const auto& ps = s.ps;
  const auto& tc = scene_.time;
  StepChoice best;
  const std::int64_t n = static_cast<std::int64_t>(ps.n);
#pragma omp parallel
  {
    StepChoice local;
#pragma omp for schedule(static) nowait
    for (std::int64_t i = 0; i < n; ++i) take_step_limits(s, static_cast<std::size_t>(i), local);
#pragma omp critical
    best.take(local.dt, local.limit, local.particle);
  }
  if (tc.dt_max > 0.0 && tc.dt_max < best.dt) best = StepChoice{tc.dt_max, StepLimit::maximum, -1};
  return best;
}

template <int D>
void Model<D>::take_step_limits(const State<D>& s, std::size_t i, StepChoice& c) const {
  const auto& ps = s.ps;
  const auto& tc = scene_.time;
  const long li = static_cast<long>(i);
  c.take(courant_dt(tc.courant, ps.h[i], ps.vsig[i]), StepLimit::courant, li);
  c.take(force_dt(tc.force_factor, ps.h[i], ps.dv[i].norm()), StepLimit::force, li);
  if (groups_.damage) c.take(physics::damage_dt(tc.damage_step, damage_limit_rate(ps, i)), StepLimit::damage, li);
  if (scene_.sph.density == DensityMethod::continuity)
    c.take(expansion_dt(tc.courant, ps.rho[i], ps.drho[i]), StepLimit::expansion, li);
}

// The rate of D^(1/3) the damage limit uses: the particle's own, or with time.damage_onset
// the rate of all its flaws for one about to crack (physics::damage_onset_rate).
template <int D>
double Model<D>::damage_limit_rate(const ParticleSet<D>& ps, std::size_t i) const {
  if (!scene_.time.damage_onset) return ps.ddamage[i];
  const double full = full_crack_rate(ps, i);
  if (full == 0.0) return ps.ddamage[i];  // no flaws, or not brittle
  const std::int32_t na = ps.n_active_flaws[i];
  const bool current = scene_.physics.damage_active_flaws == DamageActiveFlaws::current;
  if (!current && na >= ps.n_flaws[i]) return ps.ddamage[i];  // nothing left to activate
  const float* eps = ps.flaw_eps.data() + ps.flaw_offset[i];
  const double gate = current ? eps[0] : eps[na];
  return physics::damage_onset_rate<D>(ps.ddamage[i], ps.p[i], ps.S[i].mat(), ps.damage[i], ps.damage_cbrt[i], gate,
                                       damage_mat_[ps.material[i]].young, full);
}

// d(D^(1/3))/dt of particle i with all its flaws active (0 without flaws).
template <int D>
double Model<D>::full_crack_rate(const ParticleSet<D>& ps, std::size_t i) const {
  const std::int32_t nf = ps.n_flaws[i];
  const physics::DamageMaterial& mat = damage_mat_[ps.material[i]];
  if (nf == 0 || !mat.brittle) return 0.0;
  const double r_s = physics::crack_length<D>(scene_.physics.damage_length, support_, ps.h[i], ps.m[i], ps.rho[i]);
  return scene_.physics.damage_growth == DamageGrowth::cube_root
             ? physics::damage_growth_rate<DamageGrowth::cube_root>(nf, mat.crack_speed, r_s)
             : physics::damage_growth_rate<DamageGrowth::linear>(nf, mat.crack_speed, r_s);
}

template <int D>
double Model<D>::cracking_dt(const State<D>& s) const {
  double rate = 0.0;
  if (groups_.damage)
    for (std::size_t i = 0; i < s.ps.n; ++i) rate = std::max(rate, full_crack_rate(s.ps, i));
  return physics::damage_dt(scene_.time.damage_step, rate);
}

template <int D>
StepChoice Model<D>::particle_steps(const State<D>& s, Rows rows, std::vector<double>& dt) const {
  const double dt_max = scene_.time.dt_max > 0.0 ? scene_.time.dt_max : std::numeric_limits<double>::infinity();
  StepChoice best;
#pragma omp parallel
  {
    StepChoice local;
#pragma omp for schedule(static) nowait
    for (std::int64_t r = 0; r < rows.count; ++r) {
      const std::size_t i = rows[r];
      StepChoice own;
      take_step_limits(s, i, own);
      dt[i] = std::min(own.dt, dt_max);
      local.take(own.dt, own.limit, own.particle);
    }
#pragma omp critical
    best.take(local.dt, local.limit, local.particle);
  }
  if (dt_max < best.dt) best = StepChoice{dt_max, StepLimit::maximum, -1};
  return best;
}

template <int D>
void Model<D>::wrap_positions(State<D>& s) const {
  if (!per_.any()) return;
  const std::int64_t n = static_cast<std::int64_t>(s.ps.n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i)
    for (int k = 0; k < D; ++k)
      if (per_.length[k] > 0.0) {
        double& xk = s.ps.x[i][k];
        const double rel = xk - domain_min_[k];
        xk = domain_min_[k] + (rel - per_.length[k] * std::floor(rel * per_.inv_length[k]));
        if (xk >= domain_min_[k] + per_.length[k]) xk -= per_.length[k];
      }
}

template <int D>
void Model<D>::update_smoothing_lengths(State<D>& s, Rows rows) const {
  if (!scene_.sph.adaptive_h) return;
  auto& ps = s.ps;
  const double eta = scene_.sph.eta;
  const double lo = scene_.sph.h_min > 0.0 ? scene_.sph.h_min : 0.0;
  const double hi = scene_.sph.h_max > 0.0 ? scene_.sph.h_max : std::numeric_limits<double>::infinity();
#pragma omp parallel for schedule(static)
  for (std::int64_t r = 0; r < rows.count; ++r) {
    const std::size_t i = rows[r];
    ps.h[i] = std::clamp(eta * std::pow(ps.m[i] / ps.rho[i], 1.0 / D), lo, hi);
  }
}

template <int D>
void Model<D>::after_step(State<D>& s) const {
  wrap_positions(s);
  after_substep(s, Rows::all(s.ps.n));
}

template <int D>
void Model<D>::after_substep(State<D>& s, Rows rows) const {
  if (groups_.damage) physics::clamp_damage(s.ps, rows);  // before the return, which uses the damaged yield
  if (groups_.plasticity) {
    if (groups_.damage)
      physics::plasticity_pass<D, true>(s.ps, yield_stress_, shear_modulus_, rows);
    else
      physics::plasticity_pass<D, false>(s.ps, yield_stress_, shear_modulus_, rows);
  }
  update_smoothing_lengths(s, rows);
}

template class Model<1>;
template class Model<2>;
template class Model<3>;

}  // namespace isph
