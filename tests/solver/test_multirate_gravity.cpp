// Multiple time stepping for self-gravity (gravity.every, integrate/multirate_gravity.cpp):
// the Evrard collapse with gravity every 4 steps against every step, the scenes that cannot
// have it, and (tests/solver/test_checkpoint_restart.cpp) a bitwise restart.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "analysis/conservation.hpp"
#include "core/error.hpp"
#include "integrate/gravity_kicks.hpp"
#include "sim_helpers.hpp"

using namespace isph;
using isph::testing::fill;

namespace {

const char* kEvrard = R"(scene: evrard
dimensions: 3
physics: {gravity: barnes_hut}
gravity: {theta: 0.5, G: 1.0, every: @EVERY@}
sph: {kernel: cubic_spline, smoothing: {eta: 1.2, adaptive: true}, density: summation,
      viscosity: {alpha: 1.0, beta: 2.0}}
time: {end: 0.8, courant: 0.3, integrator: leapfrog, stepping: @STEPPING@}
materials:
  - {name: gas, eos: {type: ideal_gas, gamma: 1.6666666666666667}}
bodies:
  - {name: cloud, material: gas, shape: {type: sphere, radius: 1.0}, spacing: 0.14, lattice: hcp,
     state: {density: 1.0, specific_energy: 0.05}}
)";

struct Collapse {
  Totals t0, t1;
  long gravity_calls = 0, steps = 0, substeps = 0;
};

Collapse collapse(int every, const std::string& stepping = "global") {
  const Scene sc = parse_scene_text(
      fill(kEvrard, {{"EVERY", std::to_string(every)}, {"STEPPING", stepping}}), "evrard.yaml");
  Collapse c;
  {  // the energies at the start: a first evaluation of the same state
    Model<3> m0(sc);
    State<3> s0 = isph::testing::evrard_state(m0);
    m0.derivatives(s0);
    c.t0 = compute_totals(s0.ps);
  }
  Model<3> model(sc);
  State<3> s = isph::testing::evrard_state(model);
  TimeIntegrator<3> integ(model);
  while (s.t < sc.time.end) integ.step(s, sc.time.end);
  c.t1 = compute_totals(s.ps);
  for (const auto& p : model.passes())
    if (std::strcmp(p.name, "gravity") == 0) c.gravity_calls = p.calls;
  c.steps = s.step;
  c.substeps = integ.substeps();
  return c;
}

}  // namespace

TEST(MultirateGravity, EvrardCollapseWithGravityEveryFourSteps) {
  // The collapse is gravity's own problem (free fall in t ~ 1, the steps a few hundredths),
  // the hardest case for a long gravity step: the kinetic energy at t = 0.8 and the energy
  // error stay near those of gravity at every step, for a quarter of the tree walks.
  // Measured (2,187 particles): every 1: 115 steps, 116 gravity evaluations, E_kin 0.26942,
  // energy error 2.2e-5; every 4: 32 long steps of 137 inner ones, 33 evaluations, E_kin
  // 0.26989 (+0.2 %), energy error 4.3e-4 (with the bound of h/4 moved relative to the centre
  // of mass that the free-fall bound replaced: 29 long steps, 6.0e-4). Bounds: 0.5 %, 1e-3,
  // 0.35 of the evaluations.
  const Collapse a = collapse(1), b = collapse(4);
  const double ea = std::abs(a.t1.e_total() - a.t0.e_total()) / std::abs(a.t0.e_total());
  const double eb = std::abs(b.t1.e_total() - b.t0.e_total()) / std::abs(b.t0.e_total());
  std::printf("Evrard to t = 0.8: every 1: %ld steps, %ld gravity evaluations, E_kin %.5f, energy error %.3e; "
              "every 4: %ld long steps, %ld inner, %ld gravity evaluations, E_kin %.5f, energy error %.3e\n",
              a.steps, a.gravity_calls, a.t1.e_kin, ea, b.steps, b.substeps, b.gravity_calls, b.t1.e_kin, eb);
  EXPECT_GT(a.t1.e_kin, 0.2);
  EXPECT_NEAR(b.t1.e_kin, a.t1.e_kin, 0.005 * a.t1.e_kin);
  EXPECT_LT(eb, 1e-3);
  EXPECT_LT(static_cast<double>(b.gravity_calls), 0.35 * static_cast<double>(a.gravity_calls));
}

TEST(MultirateGravity, TheLongStepBoundIsGalileanAndAFractionOfTheFreeFallTime) {
  // gravity_step_limit on a hand-made set: a_grav and rho given, G = 2. The bound is the
  // smaller of the force criterion f sqrt(h / |a|) and kGravityFreeFall / sqrt(G rho_max),
  // and it is the same for the set at rest and moving as a whole at any speed (the former
  // bound, h/4 moved relative to the centre of mass, made a hit-and-run runner leaving at
  // 2 v_esc walk the tree every few steps).
  FieldGroups g;
  g.gravity = true;
  ParticleSet<3> ps;
  ps.allocate(3, g);
  for (int i = 0; i < 3; ++i) {
    ps.x[i] = Vec<3>(i, 0.0, 0.0);
    ps.v[i] = Vec<3>::Zero();
    ps.m[i] = 1.0;
    ps.h[i] = 0.5;
    ps.rho[i] = 1.0 + i;  // rho_max = 3
    ps.a_grav[i] = Vec<3>(0.0, 1e-6, 0.0);
  }
  const double G = 2.0, f = 0.25;
  const double free_fall = kGravityFreeFall / std::sqrt(G * 3.0);
  EXPECT_DOUBLE_EQ(gravity_step_limit(ps, f, G), free_fall);  // force criterion 177: not binding
  ps.a_grav[1] = Vec<3>(30.0, 0.0, 40.0);                         // |a| = 50: f sqrt(0.01) = 0.025
  const double force = f * std::sqrt(0.5 / 50.0);
  ASSERT_LT(force, free_fall);
  EXPECT_DOUBLE_EQ(gravity_step_limit(ps, f, G), force);
  const double at_rest = gravity_step_limit(ps, f, G);
  for (int i = 0; i < 3; ++i) ps.v[i] = Vec<3>(1e4, -2e3, 7.0);  // the whole set in motion
  ps.v[2] += Vec<3>(0.0, 0.0, 1e3);                                // and one particle fast in it
  EXPECT_EQ(gravity_step_limit(ps, f, G), at_rest);
  EXPECT_EQ(gravity_step_limit(ps, f, 0.0), force);  // no G: the force criterion alone
}

TEST(MultirateGravity, RefusedWhereItCannotWork) {
  const char* text = R"(scene: s
dimensions: 3
physics: {gravity: @G@}
gravity: {every: 4}
time: {end: 1.0, @TIME@}
materials:
  - {name: gas, eos: {type: ideal_gas, gamma: 1.4}}
bodies:
  - {name: a, material: gas, shape: {type: sphere, radius: 1.0}, spacing: 0.5, state: {density: 1.0, pressure: 1.0}}
)";
  auto error_of = [&](const char* g, const char* time) -> std::string {
    try {
      parse_scene_text(fill(text, {{"G", g}, {"TIME", time}}), "s.yaml");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error_of("barnes_hut", "integrator: leapfrog"), "");
  EXPECT_NE(error_of("none", "integrator: leapfrog").find("gravity.every"), std::string::npos);
  EXPECT_NE(error_of("barnes_hut", "integrator: predictor_corrector").find("time.integrator"), std::string::npos);
  EXPECT_NE(error_of("barnes_hut", "stepping: individual, integrator: predictor_corrector").find("time.integrator"),
            std::string::npos);
  EXPECT_EQ(error_of("barnes_hut", "integrator: leapfrog, stepping: individual"), "");  // gravity on the block
}

TEST(MultirateGravity, EvrardCollapseWithGravityOnTheBlockOfIndividualSteps) {
  // The same collapse with individual steps: gravity once per block (at most 4 of its
  // shortest steps) against gravity at every sub-step. Measured (2,187 particles): every 1:
  // 15 blocks, 196 sub-steps, 197 gravity evaluations, E_kin 0.26910, energy error 1.29e-3;
  // every 4: 43 blocks, 179 sub-steps, 44 evaluations, E_kin 0.26897, energy error 8.2e-4
  // (with the former bound of h/4 moved relative to the centre of mass: 31 blocks, 1.15e-3).
  // The individual scheme's own energy error (not symplectic across bins) is the reference
  // here: the block's gravity may not make it worse by more than a fifth.
  const Collapse a = collapse(1, "individual"), b = collapse(4, "individual");
  const double ea = std::abs(a.t1.e_total() - a.t0.e_total()) / std::abs(a.t0.e_total());
  const double eb = std::abs(b.t1.e_total() - b.t0.e_total()) / std::abs(b.t0.e_total());
  std::printf("Evrard to t = 0.8, individual steps: every 1: %ld blocks, %ld sub-steps, %ld gravity evaluations, "
              "E_kin %.5f, energy error %.3e; every 4: %ld blocks, %ld sub-steps, %ld gravity evaluations, E_kin %.5f, "
              "energy error %.3e\n",
              a.steps, a.substeps, a.gravity_calls, a.t1.e_kin, ea, b.steps, b.substeps, b.gravity_calls, b.t1.e_kin, eb);
  EXPECT_GT(a.t1.e_kin, 0.2);
  EXPECT_NEAR(b.t1.e_kin, a.t1.e_kin, 0.005 * a.t1.e_kin);
  EXPECT_LT(eb, 1.2 * ea);
  EXPECT_LT(static_cast<double>(b.gravity_calls), 0.35 * static_cast<double>(a.gravity_calls));
  // Momentum: individual steps conserve it only where a pair shares a step, and the tree's
  // forces are not antisymmetric; the block's kicks, for every particle at once, add nothing
  // of their own. The drift, relative to sum m |v|, stays within twice that of every 1.
  auto drift = [](const Collapse& c) {
    double p = 0.0;
    for (int k = 0; k < 3; ++k) p += (c.t1.momentum[k] - c.t0.momentum[k]) * (c.t1.momentum[k] - c.t0.momentum[k]);
    return std::sqrt(p) / c.t1.momentum_scale;
  };
  std::printf("momentum drift / sum m|v|: every 1 %.3e, every 4 %.3e\n", drift(a), drift(b));
  EXPECT_LT(drift(b), 2.0 * drift(a) + 1e-12);
}
