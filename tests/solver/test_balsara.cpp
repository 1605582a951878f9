// Balsara's viscosity switch (physics/balsara.hpp): the factor against hand values, and on a
// lattice of gas in uniform compression (div v = -3 c, no curl: f -> 1) and in rigid
// rotation (no divergence, |curl v| = 2 Omega: f -> 0), away from the free surfaces; the
// pass exists only when asked for, and strength scenes refuse it.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/error.hpp"
#include "physics/balsara.hpp"
#include "sim_helpers.hpp"

using namespace isph;

TEST(Balsara, FactorAgainstHandValues) {
  EXPECT_DOUBLE_EQ(physics::balsara_factor(-3.0, 0.0, 0.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(physics::balsara_factor(0.0, 2.0, 1.0, 1.0), 0.0);
  // |div| = |curl|: one half, less the floor 1e-4 c/h = 1e-4.
  EXPECT_NEAR(physics::balsara_factor(2.0, 2.0, 1.0, 1.0), 2.0 / 4.0001, 1e-15);
  EXPECT_NEAR(physics::balsara_factor(1e-6, 0.0, 1.0, 0.1), 1e-6 / (1e-6 + 1e-3), 1e-15);
}

namespace {

std::string gas_ball(const char* sw) {
  return std::string("scene: balsara\ndimensions: 3\n"
                     "sph: {kernel: cubic_spline, smoothing: {eta: 1.2}, density: continuity, viscosity: {switch: ") +
         sw + "}}\ntime: {end: 1.0}\n"
              "materials:\n  - {name: gas, eos: {type: ideal_gas, gamma: 1.4}}\n"
              "bodies:\n  - {name: b, material: gas, shape: {type: sphere, radius: 1.0}, spacing: 0.1,\n"
              "     state: {density: 1.0, pressure: 1.0}}\n";
}

// f of the particles within 0.6 of the centre (the support reaches 0.24: no surface) after
// one evaluation with velocities v(x).
template <class F>
std::pair<double, double> interior_range(F&& velocity) {
  const Scene sc = parse_scene_text(gas_ball("balsara"), "balsara.yaml");
  Model<3> model(sc);
  State<3> s = make_initial_state<3>(sc, model.field_groups());
  for (std::size_t i = 0; i < s.ps.n; ++i) s.ps.v[i] = velocity(s.ps.x[i]);
  model.derivatives(s);
  double lo = 1e300, hi = -1e300;
  int count = 0;
  for (std::size_t i = 0; i < s.ps.n; ++i)
    if (s.ps.x[i].norm() < 0.6) {
      lo = std::min(lo, s.ps.balsara[i]);
      hi = std::max(hi, s.ps.balsara[i]);
      ++count;
    }
  EXPECT_GT(count, 300);
  return {lo, hi};
}

}  // namespace

TEST(Balsara, CompressionKeepsAndRotationRemovesTheViscosity) {
  // Uniform compression at 0.5 /s: div v = -1.5 /s, against a floor 1e-4 c/h ~ 1e-3 /s.
  const auto [clo, chi] = interior_range([](const Vec<3>& x) { return Vec<3>(-0.5 * x); });
  EXPECT_GT(clo, 0.99);
  EXPECT_LE(chi, 1.0);
  // Rigid rotation about z at 2 rad/s: div v = 0 on the lattice by symmetry, curl = 4 /s.
  const auto [rlo, rhi] = interior_range([](const Vec<3>& x) { return Vec<3>(-2.0 * x[1], 2.0 * x[0], 0.0); });
  EXPECT_GE(rlo, 0.0);
  EXPECT_LT(rhi, 0.01);
}

TEST(Balsara, PassOnlyWhenAskedAndHydroOnly) {
  Model<3> off(parse_scene_text(gas_ball("none"), "off.yaml"));
  Model<3> on(parse_scene_text(gas_ball("balsara"), "on.yaml"));
  const auto names_off = off.pass_names(), names_on = on.pass_names();
  EXPECT_EQ(std::count(names_off.begin(), names_off.end(), "balsara"), 0);
  EXPECT_EQ(std::count(names_on.begin(), names_on.end(), "balsara"), 1);
  EXPECT_FALSE(off.field_groups().balsara);
  EXPECT_TRUE(on.field_groups().balsara);
  std::string solid = gas_ball("balsara");
  solid.replace(solid.find("dimensions: 3\n"), 14, "dimensions: 3\nphysics: {strength: true}\n");
  try {
    parse_scene_text(solid, "solid.yaml");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sph.viscosity.switch"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("hydro scheme only"), std::string::npos) << e.what();
  }
}
