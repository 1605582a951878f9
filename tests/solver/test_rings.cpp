// Colliding rubber rings (Monaghan 2000, JCP 159, 290; Gray, Monaghan & Swift 2001, sec.
// 4.3), dimensionless: rings of radii 3 to 4, centres at x = -/+5, velocities +/-0.059 c0,
// rho0 = 1, K = 1, mu = 0.22, artificial stress eps = 0.3, n = 4. With the correction the rings
// collide, rebound and separate whole; without it the tensile instability breaks them.
// CI runs a coarse spacing (0.25 against the paper's 0.075) and a shorter gap (the rings start
// 0.5 apart instead of 2; the collision is the same).
// Outcome per ring: its centre-of-mass velocity after the run (rebound: reversed), its
// particles in friends-of-friends groups (linking 1.5 x spacing), and the gap between rings.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "sim_helpers.hpp"

using namespace isph;

namespace {

const char* kRings = R"(
scene: rings
dimensions: 2
physics: {strength: true, artificial_stress: @ART@}
sph: {kernel: cubic_spline, smoothing: {eta: 1.2, adaptive: false}, density: continuity,
      artificial_stress: {eps: 0.3, n: 4}}
time: {end: @END@, courant: 0.3}
materials:
  - {name: rubber, eos: {type: murnaghan, rho0: 1.0, K: 1.0, n: 1}, shear_modulus: 0.22}
bodies:
  - {name: left, material: rubber, shape: {type: shell, inner: 3.0, outer: 4.0}, spacing: @DX@,
     position: [-@X@, 0, 0], velocity: [0.059, 0, 0], state: {density: 1.0}}
  - {name: right, material: rubber, shape: {type: shell, inner: 3.0, outer: 4.0}, spacing: @DX@,
     position: [@X@, 0, 0], velocity: [-0.059, 0, 0], state: {density: 1.0}}
)";

struct RingsOutcome {
  long particles = 0;
  double v_left = 0, v_right = 0;   // centre-of-mass x velocities at the end
  int groups_left = 0, groups_right = 0;
  long largest_left = 0, largest_right = 0;
  double gap = 0;                   // closest pair of particles of different rings
  double energy_error = 0;          // |E(t) - E(0)| / E(0)
};

int find(std::vector<int>& p, int a) {
  while (p[a] != a) a = p[a] = p[p[a]];
  return a;
}

RingsOutcome collide(bool art, double dx, double x_centre, double end) {
  char dxs[32], xs[32], es[32];
  std::snprintf(dxs, sizeof dxs, "%.17g", dx);
  std::snprintf(xs, sizeof xs, "%.17g", x_centre);
  std::snprintf(es, sizeof es, "%.17g", end);
  const Scene sc = parse_scene_text(
      isph::testing::fill(kRings, {{"ART", art ? "true" : "false"}, {"DX", dxs}, {"X", xs}, {"END", es}}),
      "rings.yaml");
  Model<2> model(sc);
  State<2> s = make_initial_state<2>(sc, model.field_groups());
  auto energy = [&] {
    double e = 0;
    for (std::size_t i = 0; i < s.ps.n; ++i) e += s.ps.m[i] * (0.5 * s.ps.v[i].squaredNorm() + s.ps.u[i]);
    return e;  // elastic energy is in u (the work of sigma); p = K mu at u = 0 for n = 1
  };
  const double e0 = energy();
  TimeIntegrator<2> integ(model);
  while (s.t < end) integ.step(s, end);
  RingsOutcome o;
  o.particles = static_cast<long>(s.ps.n);
  o.energy_error = std::abs(energy() - e0) / e0;
  const auto n = s.ps.n;
  double m[2] = {0, 0}, mv[2] = {0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    m[s.ps.body[i]] += s.ps.m[i];
    mv[s.ps.body[i]] += s.ps.m[i] * s.ps.v[i][0];
  }
  o.v_left = mv[0] / m[0];
  o.v_right = mv[1] / m[1];
  // friends of friends within one ring, brute force (n is small)
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  o.gap = 1e300;
  const double link2 = (1.5 * dx) * (1.5 * dx);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double d2 = (s.ps.x[i] - s.ps.x[j]).squaredNorm();
      if (s.ps.body[i] != s.ps.body[j]) o.gap = std::min(o.gap, std::sqrt(d2));
      else if (d2 < link2) parent[find(parent, static_cast<int>(i))] = find(parent, static_cast<int>(j));
    }
  std::vector<long> size(n, 0);
  for (std::size_t i = 0; i < n; ++i) ++size[find(parent, static_cast<int>(i))];
  for (std::size_t i = 0; i < n; ++i)
    if (find(parent, static_cast<int>(i)) == static_cast<int>(i)) {
      const bool left = s.ps.body[i] == 0;
      (left ? o.groups_left : o.groups_right) += 1;
      long& big = left ? o.largest_left : o.largest_right;
      big = std::max(big, size[i]);
    }
  return o;
}

void report(const char* what, const RingsOutcome& o) {
  std::printf("%s: N = %ld, v_com = %+.4f / %+.4f, groups %d / %d (largest %ld / %ld of %ld), gap %.3f, "
              "energy error %.2e\n",
              what, o.particles, o.v_left, o.v_right, o.groups_left, o.groups_right, o.largest_left,
              o.largest_right, o.particles / 2, o.gap, o.energy_error);
}

}  // namespace

TEST(RubberRings, WithArtificialStressReboundAndSeparateWhole) {
  const RingsOutcome o = collide(true, 0.25, 4.25, 150.0);
  report("rings, artificial stress", o);
  EXPECT_LT(o.v_left, 0.0);  // rebound: the left ring moves left again
  EXPECT_GT(o.v_right, 0.0);
  EXPECT_EQ(o.groups_left, 1);
  EXPECT_EQ(o.groups_right, 1);
  EXPECT_GT(o.gap, 0.25);
}

// Without the correction, same resolution and time: the rings do not come apart. The
// tensile instability makes the particles of the contact zone attract across it (Monaghan
// 2000, sec. 1), so the rings stick: at t = 150 their centre-of-mass velocities are ~0
// (measured +/-0.0005) and the gap is below one spacing, where the corrected run has
// rebounded at -/+0.042 and is 0.7 apart. At this coarse spacing each ring still holds
// together (one group); the paper's 0.075, where Monaghan reports break-up, is the
// DISABLED_ test below (not run for this commit).
TEST(RubberRings, WithoutArtificialStressTheyStick) {
  const RingsOutcome o = collide(false, 0.25, 4.25, 150.0);
  report("rings, no artificial stress", o);
  EXPECT_GT(o.v_left, -0.25 * 0.059);  // no rebound
  EXPECT_LT(o.v_right, 0.25 * 0.059);
  EXPECT_LT(o.gap, 0.25);
}

// The paper's spacing and gap (about 7800 particles; tens of CPU minutes).
TEST(RubberRings, DISABLED_PaperResolution) {
  for (bool art : {true, false}) {
    const RingsOutcome o = collide(art, 0.075, 5.0, 200.0);
    report(art ? "rings 0.075, artificial stress" : "rings 0.075, no artificial stress", o);
  }
}
