// Self-gravity in time: a two-particle orbit over ten periods, the Evrard (1988) collapse,
// the time step, thread-count independence of whole steps, scenes that are refused, and the
// gravity scenes under campaigns/scenes/.
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

#include "analysis/conservation.hpp"
#include "core/error.hpp"
#include "sim_helpers.hpp"

using namespace isph;

namespace {

constexpr double kPi = std::numbers::pi;

const char* kOrbit = R"(
scene: gravity-orbit
dimensions: 3
physics: {gravity: @METHOD@}
gravity: {theta: 0.5, G: 1.0}
sph: {kernel: cubic_spline, smoothing: {eta: 1.2, adaptive: false}, density: continuity}
time: {end: @END@}
materials:
  - {name: dust, eos: {type: ideal_gas, gamma: 1.4}}
bodies:
  - {name: a, material: dust, shape: {type: sphere, radius: 0.01}, spacing: 0.01,
     state: {density: 1.0, specific_energy: 1.0e-8}}
)";

// Two equal masses (G M = 1) on a relative orbit of eccentricity e, starting at apocentre
// r = 1: semi-major axis 1/(1 + e), period 2 pi a^(3/2). h far below the pericentre.
State<3> two_body(const Model<3>& model, double e, double h) {
  State<3> s;
  s.ps.allocate(2, model.field_groups());
  const double v_rel = std::sqrt(1.0 - e);  // vis-viva at apocentre with GM = 1, r = 1
  for (int i = 0; i < 2; ++i) {
    const double sgn = i == 0 ? -1.0 : 1.0;
    s.ps.id[i] = i;
    s.ps.x[i] = Vec<3>(0.5 * sgn, 0.0, 0.0);
    s.ps.v[i] = Vec<3>(0.0, 0.5 * sgn * v_rel, 0.0);
    s.ps.m[i] = 0.5;
    s.ps.rho[i] = 1.0;
    s.ps.u[i] = 1e-8;
    s.ps.h[i] = h;
  }
  return s;
}

struct Drift {
  double energy, angular_momentum;
  long steps;
};

Drift orbit_drift(const std::string& method, double e, double h, int orbits) {
  const double a = 1.0 / (1.0 + e), T = 2.0 * kPi * std::pow(a, 1.5);
  const Scene sc = parse_scene_text(
      isph::testing::fill(kOrbit, {{"METHOD", method}, {"END", std::to_string(orbits * T)}}), "orbit.yaml");
  Model<3> model(sc);
  State<3> s = two_body(model, e, h);
  model.derivatives(s);
  const Totals t0 = compute_totals(s.ps);
  TimeIntegrator<3> integ(model);
  while (s.t < sc.time.end) integ.step(s, sc.time.end);
  const Totals t1 = compute_totals(s.ps);
  const double l0 = t0.angular_momentum[2], l1 = t1.angular_momentum[2];
  // Back at apocentre after whole periods.
  EXPECT_NEAR((s.ps.x[1] - s.ps.x[0]).norm(), 1.0, 0.02);
  return {std::abs(t1.e_total() - t0.e_total()) / std::abs(t0.e_total()), std::abs(l1 - l0) / std::abs(l0), s.step};
}

}  // namespace

TEST(GravityOrbit, TwoParticlesTenEccentricOrbits) {
  for (const std::string method : {"direct", "barnes_hut"}) {
    const Drift d = orbit_drift(method, 0.5, 2e-3, 10);
    std::printf("%s: e = 0.5, ten orbits in %ld steps: energy drift %.3e, angular momentum drift %.3e\n",
                method.c_str(), d.steps, d.energy, d.angular_momentum);
    // Heun's method is not symplectic: both drift, at O(dt^2). Measured 4e-4 / 1e-4 with the
    // default force_factor 0.25 and h = 2e-3 (about 340 steps per orbit).
    EXPECT_LT(d.energy, 2e-3) << method;
    EXPECT_LT(d.angular_momentum, 1e-3) << method;
  }
}

TEST(GravityOrbit, TimeStepSeesGravity) {
  const Scene sc = parse_scene_text(isph::testing::fill(kOrbit, {{"METHOD", "direct"}, {"END", "1.0"}}), "orbit.yaml");
  Model<3> model(sc);
  State<3> s = two_body(model, 0.0, 1e-3);
  model.derivatives(s);
  const StepChoice c = model.time_step(s);
  // |a| = G m / r^2 = 0.5; the force criterion on the total acceleration limits the step.
  EXPECT_EQ(c.limit, StepLimit::force);
  EXPECT_NEAR(c.dt, sc.time.force_factor * std::sqrt(1e-3 / 0.5), 1e-12);
  EXPECT_DOUBLE_EQ(s.ps.a_grav[0][0], 0.5);
  EXPECT_DOUBLE_EQ(s.ps.dv[0][0], 0.5);
  EXPECT_DOUBLE_EQ(s.ps.phi[0], -0.5);
}

namespace {

const char* kEvrard = R"(
scene: evrard
dimensions: 3
physics: {gravity: @METHOD@}
gravity: {theta: 0.5, G: 1.0}
sph: {kernel: cubic_spline, smoothing: {eta: 1.2, adaptive: true}, density: summation,
      viscosity: {alpha: 1.0, beta: 2.0}}
time: {end: @END@, courant: 0.3}
materials:
  - {name: gas, eos: {type: ideal_gas, gamma: 1.6666666666666667}}
bodies:
  - {name: cloud, material: gas, shape: {type: sphere, radius: 1.0}, spacing: @SPACING@, lattice: hcp,
     state: {density: 1.0, specific_energy: 0.05}}
)";

}  // namespace

TEST(GravityEvrard, CollapseConservesEnergy) {
  const Scene sc = parse_scene_text(
      isph::testing::fill(kEvrard, {{"METHOD", "barnes_hut"}, {"END", "0.8"}, {"SPACING", "0.14"}}), "evrard.yaml");
  Model<3> model(sc);
  State<3> s = isph::testing::evrard_state(model);
  model.derivatives(s);
  const Totals t0 = compute_totals(s.ps);
  std::printf("Evrard N = %zu: W(0) = %.5f (continuum -2/3), E(0) = %.5f (continuum -0.61667)\n", s.ps.n, t0.e_pot,
              t0.e_total());
  // Discreteness and softening make |W| smaller than the continuum's by a few per cent.
  EXPECT_NEAR(t0.e_pot, -2.0 / 3.0, 0.05);
  TimeIntegrator<3> integ(model);
  while (s.t < sc.time.end) integ.step(s, sc.time.end);
  model.derivatives(s);
  const Totals t1 = compute_totals(s.ps);
  const double err = std::abs(t1.e_total() - t0.e_total()) / std::abs(t0.e_total());
  std::printf("Evrard t = %.2f after %ld steps: E_kin %.4f, E_int %.4f, W %.4f, E %.5f, energy error %.3e\n", s.t,
              s.step, t1.e_kin, t1.e_int, t1.e_pot, t1.e_total(), err);
  // The collapse is well under way (its kinetic energy peaks near t = 0.9).
  EXPECT_GT(t1.e_kin, 0.2);
  // Measured 7e-5 (1.2e-2 without the adaptive-softening correction, independent of the
  // step size and of barnes_hut or direct: the work of the changing softening).
  EXPECT_LT(err, 1e-3);
}

TEST(GravityEvrard, StepsBitwiseSameForOneAndTwoThreads) {
  const Scene sc = parse_scene_text(
      isph::testing::fill(kEvrard, {{"METHOD", "barnes_hut"}, {"END", "1.0"}, {"SPACING", "0.2"}}), "evrard.yaml");
  const int saved = omp_get_max_threads();
  std::vector<State<3>> out;
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    Model<3> model(sc);
    State<3> s = isph::testing::evrard_state(model);
    TimeIntegrator<3> integ(model);
    for (int k = 0; k < 8; ++k) integ.step(s, sc.time.end);
    out.push_back(std::move(s));
  }
  omp_set_num_threads(saved);
  ASSERT_EQ(out[0].t, out[1].t);
  for (std::size_t i = 0; i < out[0].ps.n; ++i) {
    ASSERT_EQ(out[0].ps.phi[i], out[1].ps.phi[i]) << i;
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(out[0].ps.x[i][k], out[1].ps.x[i][k]) << i;
      ASSERT_EQ(out[0].ps.a_grav[i][k], out[1].ps.a_grav[i][k]) << i;
    }
  }
}

TEST(GravityScene, RefusesTwoDimensionsAndPeriodicDomains) {
  const char* two_d = R"(
scene: g2
dimensions: 2
physics: {gravity: barnes_hut}
time: {end: 1.0}
materials: [{name: gas, eos: {type: ideal_gas, gamma: 1.4}}]
bodies: [{name: b, material: gas, shape: {type: box, min: [0, 0, 0], max: [1, 1, 0]}, spacing: 0.1,
          state: {density: 1.0, pressure: 1.0}}]
)";
  EXPECT_THROW(Model<2>(parse_scene_text(two_d, "g2.yaml")), InputError);
  const char* periodic = R"(
scene: gp
dimensions: 3
physics: {gravity: direct}
time: {end: 1.0}
materials: [{name: gas, eos: {type: ideal_gas, gamma: 1.4}}]
bodies: [{name: b, material: gas, shape: {type: box, min: [0, 0, 0], max: [1, 1, 1]}, spacing: 0.25,
          state: {density: 1.0, pressure: 1.0}}]
domain: {min: [0, 0, 0], max: [1, 1, 1], periodic: [true, true, true]}
)";
  EXPECT_THROW(Model<3>(parse_scene_text(periodic, "gp.yaml")), InputError);
}

// Every gravity scene of the campaigns parses and builds a model with a gravity pass.
TEST(GravityScene, CampaignScenesBuild) {
  const auto dir = std::filesystem::path(__FILE__).parent_path() / ".." / ".." / "campaigns" / "scenes";
  int found = 0;
  for (const auto& f : std::filesystem::directory_iterator(dir)) {
    if (f.path().filename().string().rfind("gravity_", 0) != 0) continue;
    ++found;
    const Scene sc = parse_scene_file(f.path().string());
    EXPECT_NE(sc.physics.gravity, GravityMethod::none) << f.path();
    Model<3> model(sc);
    const auto names = model.pass_names();
    EXPECT_NE(std::find(names.begin(), names.end(), "gravity"), names.end()) << f.path();
  }
  EXPECT_GE(found, 2);
}

// A step ends with the derived fields of its final positions: the potential the diagnostics
// sum is the one a fresh evaluation of the same state gives, bitwise.
TEST(GravityDynamics, AfterAStepThePotentialBelongsToTheFinalPositions) {
  const Scene sc = parse_scene_text(isph::testing::fill(kOrbit, {{"METHOD", "direct"}, {"END", "10"}}), "orbit.yaml");
  Model<3> model(sc);
  State<3> s = two_body(model, 0.5, 0.01);
  TimeIntegrator<3> integ(model);
  for (int k = 0; k < 20; ++k) integ.step(s, sc.time.end);
  ASSERT_TRUE(s.derived_current);
  State<3> fresh = s;
  model.derivatives(fresh);
  for (std::size_t i = 0; i < s.ps.n; ++i) {
    EXPECT_EQ(s.ps.phi[i], fresh.ps.phi[i]);
    EXPECT_EQ(s.ps.dv[i], fresh.ps.dv[i]);
  }
  EXPECT_EQ(compute_totals(s.ps).e_pot, compute_totals(fresh.ps).e_pot);
}
