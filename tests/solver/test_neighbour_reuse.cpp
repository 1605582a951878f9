// Neighbour lists kept across evaluations (sph.neighbours.skin) change no result: runs with a
// fresh search at every evaluation and with candidate lists of two skins agree bitwise, in a
// 3-D solid collision (adaptive h, re-sorts every 16 steps) and a periodic gas tube (summation
// density), while the lists are searched far less often.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "sim_helpers.hpp"

using namespace isph;

namespace {

std::string collision(double skin) {
  return "scene: reuse-collision\ndimensions: 3\n"
         "physics: {strength: true, plasticity: von_mises}\n"
         "sph: {kernel: cubic_spline, smoothing: {eta: 1.3, adaptive: true}, density: continuity,\n"
         "      neighbours: {skin: " + std::to_string(skin) + "}}\n"
         "time: {end: 1.0, max_steps: 40, courant: 0.3}\n"
         "materials:\n"
         "  - {name: rock, eos: {type: murnaghan, rho0: 2700, K: 2.0e9, n: 4.0}, shear_modulus: 1.0e9, yield_stress: 5.0e7}\n"
         "bodies:\n"
         "  - {name: a, material: rock, shape: {type: sphere, radius: 0.3}, position: [-0.33, 0, 0], velocity: [300, 0, 0], spacing: 0.06}\n"
         "  - {name: b, material: rock, shape: {type: sphere, radius: 0.3}, position: [0.33, 0.05, 0], velocity: [-300, 0, 0], spacing: 0.06}\n";
}

std::string tube(double skin) {
  return "scene: reuse-tube\ndimensions: 3\n"
         "sph: {kernel: wendland_c2, smoothing: {eta: 1.3, adaptive: true}, density: summation,\n"
         "      neighbours: {skin: " + std::to_string(skin) + "}}\n"
         "time: {end: 1.0, max_steps: 40, courant: 0.3}\n"
         "materials:\n  - {name: gas, eos: {type: ideal_gas, gamma: 1.4}}\n"
         "bodies:\n"
         "  - {name: left, material: gas, shape: {type: box, min: [0, 0, 0], max: [0.5, 0.25, 0.25]}, spacing: 0.03125,\n"
         "     state: {density: 1.0, pressure: 1.0}}\n"
         "  - {name: right, material: gas, shape: {type: box, min: [0.5, 0, 0], max: [1.0, 0.25, 0.25]}, spacing: 0.0625,\n"
         "     state: {density: 0.125, pressure: 0.1}}\n"
         "domain: {min: [0, 0, 0], max: [1, 0.25, 0.25], periodic: [true, true, true]}\n";
}

struct Outcome {
  State<3> s;
  long searches = 0, reuses = 0;
};

Outcome run(const std::string& text) {
  const Scene sc = parse_scene_text(text, "reuse.yaml");
  Model<3> model(sc);
  Outcome o{isph::testing::run_to_end<3>(model, 40), 0, 0};
  o.searches = model.neighbour_searches();
  o.reuses = model.neighbour_reuses();
  return o;
}

void expect_bitwise(const State<3>& a, const State<3>& b) {
  ASSERT_EQ(a.ps.n, b.ps.n);
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.t, b.t);
  for (std::size_t i = 0; i < a.ps.n; ++i) {
    ASSERT_EQ(a.ps.id[i], b.ps.id[i]) << i;
    ASSERT_EQ(a.ps.x[i], b.ps.x[i]) << "particle " << i;
    ASSERT_EQ(a.ps.v[i], b.ps.v[i]) << "particle " << i;
    ASSERT_EQ(a.ps.u[i], b.ps.u[i]) << "particle " << i;
    ASSERT_EQ(a.ps.rho[i], b.ps.rho[i]) << "particle " << i;
    ASSERT_EQ(a.ps.h[i], b.ps.h[i]) << "particle " << i;
    ASSERT_EQ(a.ps.vsig[i], b.ps.vsig[i]) << "particle " << i;
    if (a.ps.groups.strength) {
      ASSERT_EQ(a.ps.S[i], b.ps.S[i]) << "particle " << i;
    }
  }
}

}  // namespace

TEST(NeighbourReuse, SolidCollisionBitwiseWithAndWithoutSkin) {
  const Outcome fresh = run(collision(0.0));
  const Outcome s1 = run(collision(0.1));
  const Outcome s3 = run(collision(0.3));
  ASSERT_EQ(fresh.s.step, 40);
  expect_bitwise(fresh.s, s1.s);
  expect_bitwise(fresh.s, s3.s);
  // 40 steps of two evaluations (and the first): a fresh search at each; with a skin at least
  // one per re-sort (every 16 steps), far fewer than that.
  EXPECT_EQ(fresh.searches, 2 * 40 + 1);
  EXPECT_EQ(fresh.reuses, 0);
  EXPECT_EQ(s1.searches + s1.reuses, fresh.searches);
  EXPECT_GE(s1.searches, 3);
  EXPECT_LT(s1.searches, fresh.searches / 4);
  EXPECT_LE(s3.searches, s1.searches);
}

TEST(NeighbourReuse, PeriodicTubeSummationDensityBitwise) {
  const Outcome fresh = run(tube(0.0));
  const Outcome s1 = run(tube(0.1));
  const Outcome s3 = run(tube(0.3));
  expect_bitwise(fresh.s, s1.s);
  expect_bitwise(fresh.s, s3.s);
  std::printf("tube: %ld evaluations, searches with skin 0.1: %ld, 0.3: %ld\n", fresh.searches, s1.searches,
              s3.searches);
  EXPECT_LT(s1.searches, fresh.searches);
  EXPECT_LT(s3.searches, s1.searches);
}
