// Self-gravity: the kernel-softened pair law, node moments, Barnes-Hut against direct
// summation, thread-count independence, and the uniform sphere (REFERENCES.md: interior
// acceleration (4/3) pi G rho r, U = -3 G M^2 / (5 R)).
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "analysis/conservation.hpp"
#include "physics/gravity.hpp"
#include "sim_helpers.hpp"
#include "tree/gravity_moments.hpp"
#include "tree/octree.hpp"

using namespace isph;
using physics::SoftGravity;

namespace {

constexpr double kPi = std::numbers::pi;

struct Cloud {
  std::vector<Vec<3>> x;
  std::vector<double> m, h;
};

// Uniform random points in the unit ball (equal masses summing to 1), h = eta (V/N)^(1/3).
Cloud uniform_ball(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Cloud c;
  const double h = 1.2 * std::cbrt(4.0 / 3.0 * kPi / double(n));
  while (c.x.size() < n) {
    const Vec<3> p(U(rng), U(rng), U(rng));
    if (p.squaredNorm() >= 1.0) continue;
    c.x.push_back(p);
    c.m.push_back(1.0 / double(n));
    c.h.push_back(h);
  }
  return c;
}

// A Plummer sphere of scale 0.1 (Aarseth, Henon & Wielen 1974 sampling of the radius),
// truncated at 20 scale radii, with h from the local density: clustered and far from
// uniform, the harder case for a tree.
Cloud plummer(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U01(0.0, 1.0);
  const double a = 0.1;
  Cloud c;
  while (c.x.size() < n) {
    const double X = U01(rng);
    if (X <= 0.0) continue;
    const double r = a / std::sqrt(std::pow(X, -2.0 / 3.0) - 1.0);
    if (!(r < 20.0 * a)) continue;
    const double ct = 2.0 * U01(rng) - 1.0, ph = 2.0 * kPi * U01(rng);
    const double st = std::sqrt(1.0 - ct * ct);
    c.x.emplace_back(r * st * std::cos(ph), r * st * std::sin(ph), r * ct);
    const double rho = 3.0 / (4.0 * kPi * a * a * a) * std::pow(1.0 + r * r / (a * a), -2.5);
    c.m.push_back(1.0 / double(n));
    c.h.push_back(1.2 * std::cbrt((1.0 / double(n)) / rho));
  }
  return c;
}

struct Errors {
  double rms_rel = 0.0;     // sqrt(mean_i |da_i|^2 / |a_i|^2)
  double global_rel = 0.0;  // sqrt(sum |da|^2 / sum |a|^2)
  double max_rel = 0.0;
  double phi_rms_rel = 0.0;
};

// Barnes-Hut at theta against direct summation at a sample of targets.
template <class K = CubicSpline>
Errors tree_errors(const Cloud& c, double theta, std::size_t n_sample) {
  Octree<3> tree;
  tree.build(c.x, c.h);
  GravityMoments<3> mom;
  mom.compute(tree, c.m, theta);
  std::vector<Vec<3>> a;
  std::vector<double> phi;
  physics::gravity_tree<3, K>(tree, mom, 1.0, a, phi);
  std::vector<std::size_t> targets;
  const std::size_t stride = std::max<std::size_t>(1, c.x.size() / n_sample);
  for (std::size_t i = 0; i < c.x.size(); i += stride) targets.push_back(i);
  std::vector<Vec<3>> ad;
  std::vector<double> phid;
  physics::gravity_direct_at<3, K>(c.x, c.m, c.h, 1.0, targets, ad, phid);
  Errors e;
  double s_da = 0.0, s_a = 0.0;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const std::size_t i = targets[t];
    const double da2 = (a[i] - ad[t]).squaredNorm(), a2 = ad[t].squaredNorm();
    e.rms_rel += da2 / a2;
    e.max_rel = std::max(e.max_rel, std::sqrt(da2 / a2));
    e.phi_rms_rel += std::pow((phi[i] - phid[t]) / phid[t], 2);
    s_da += da2;
    s_a += a2;
  }
  e.rms_rel = std::sqrt(e.rms_rel / double(targets.size()));
  e.phi_rms_rel = std::sqrt(e.phi_rms_rel / double(targets.size()));
  e.global_rel = std::sqrt(s_da / s_a);
  return e;
}

// 4 pi int_0^r W(s) s^2 ds by composite Simpson.
template <class K> double enclosed_mass(double r, double h) {
  const int n = 4000;
  const double dx = r / n;
  double s = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double x = k * dx;
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    s += w * K::template W<3>(x, h) * x * x;
  }
  return 4.0 * kPi * s * dx / 3.0;
}

template <class K> void check_softening() {
  const double h = 0.37;
  for (double q = 0.05; q < 2.0; q += 0.05) {
    const double r = q * h;
    const SoftGravity g = physics::kernel_gravity<K>(r, h);
    // f_r = M(r)/r^3
    EXPECT_NEAR(g.f_r * r * r * r, enclosed_mass<K>(r, h), 1e-10) << K::name << " q = " << q;
    // -dPhi/dr = M(r)/r^2 = r f_r
    const double e = 1e-5 * h;
    const double dpot = (physics::kernel_gravity<K>(r + e, h).pot - physics::kernel_gravity<K>(r - e, h).pot) / (2 * e);
    EXPECT_NEAR(-dpot, r * g.f_r, 1e-7 * g.f_r * r + 1e-9) << K::name << " q = " << q;
  }
  // Continuous into Newton at the support, finite at the centre.
  const double H = 2.0 * h;
  const SoftGravity in = physics::kernel_gravity<K>(H * (1 - 1e-12), h);
  EXPECT_NEAR(in.pot * H, 1.0, 1e-9) << K::name;
  EXPECT_NEAR(in.f_r * H * H * H, 1.0, 1e-9) << K::name;
  const SoftGravity out = physics::kernel_gravity<K>(H * 1.5, h);
  EXPECT_DOUBLE_EQ(out.pot, 1.0 / (1.5 * H));
  const SoftGravity c = physics::kernel_gravity<K>(0.0, h);
  EXPECT_TRUE(std::isfinite(c.pot) && std::isfinite(c.f_r) && c.pot > 0.0) << K::name;
}

}  // namespace

TEST(GravitySoftening, CubicSplineMatchesQuadrature) { check_softening<CubicSpline>(); }
TEST(GravitySoftening, WendlandC2MatchesQuadrature) { check_softening<WendlandC2>(); }
TEST(GravitySoftening, WendlandC4MatchesQuadrature) { check_softening<WendlandC4>(); }
TEST(GravitySoftening, WendlandC6MatchesQuadrature) { check_softening<WendlandC6>(); }

TEST(GravitySoftening, DerivativeInHMatchesFiniteDifference) {
  const double r = 0.3;
  for (double h : {0.16, 0.2, 0.25, 0.4}) {
    const double e = 1e-6 * h;
    const auto fd = [&](auto k) {
      using K = decltype(k);
      return (physics::kernel_gravity<K>(r, h + e).pot - physics::kernel_gravity<K>(r, h - e).pot) / (2 * e);
    };
    EXPECT_NEAR(physics::kernel_gravity_dh<CubicSpline>(r, h), fd(CubicSpline{}), 1e-6) << h;
    EXPECT_NEAR(physics::kernel_gravity_dh<WendlandC2>(r, h), fd(WendlandC2{}), 1e-6) << h;
    EXPECT_NEAR(physics::kernel_gravity_dh<WendlandC6>(r, h), fd(WendlandC6{}), 1e-6) << h;
  }
  EXPECT_EQ(physics::kernel_gravity_dh<CubicSpline>(0.5, 0.2), 0.0);  // beyond the support
}

TEST(GravitySoftening, CubicSplineKnownValues) {
  // Phi(0) = 7/(5h) (Price & Monaghan 2007); at q = 1: Phi = (7/5 - 2/3 + 3/10 - 1/10)/h.
  EXPECT_NEAR(physics::kernel_gravity<CubicSpline>(0.0, 1.0).pot, 1.4, 1e-15);
  EXPECT_NEAR(physics::kernel_gravity<CubicSpline>(1.0 - 1e-13, 1.0).pot,
              physics::kernel_gravity<CubicSpline>(1.0, 1.0).pot, 1e-12);
  EXPECT_NEAR(physics::kernel_gravity<CubicSpline>(1.0, 1.0).pot, 7.0 / 5.0 - 2.0 / 3.0 + 0.3 - 0.1, 1e-14);
}

TEST(GravityDirect, PairForcesAntisymmetricAndNewtonianApart) {
  // Unequal smoothing lengths and masses, inside each other's support.
  const std::vector<Vec<3>> x{Vec<3>(0.1, 0.2, -0.3), Vec<3>(0.35, 0.1, -0.2)};
  const std::vector<double> m{2.0, 0.7}, h{0.2, 0.15};
  std::vector<Vec<3>> a;
  std::vector<double> phi;
  physics::gravity_direct<3, WendlandC4>(x, m, h, 3.0, a, phi);
  // The pair term is a symmetric function times x_i - x_j: equal and opposite up to the
  // rounding of the mass products.
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(m[0] * a[0][k], -(m[1] * a[1][k]));
  EXPECT_DOUBLE_EQ(phi[0] / m[1], phi[1] / m[0]);
  // Far apart: Newton exactly.
  const std::vector<Vec<3>> y{Vec<3>(0, 0, 0), Vec<3>(2.0, 0, 0)};
  physics::gravity_direct<3, CubicSpline>(y, m, h, 3.0, a, phi);
  EXPECT_DOUBLE_EQ(a[0][0], 3.0 * 0.7 / 4.0);
  EXPECT_DOUBLE_EQ(phi[1], -3.0 * 2.0 / 2.0);
}

TEST(GravityDirect, MomentumConservedToRoundOff) {
  const Cloud c = uniform_ball(2000, 3);
  std::vector<Vec<3>> a;
  std::vector<double> phi;
  physics::gravity_direct<3, CubicSpline>(c.x, c.m, c.h, 1.0, a, phi);
  Vec<3> p = Vec<3>::Zero();
  double scale = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    p += c.m[i] * a[i];
    scale += c.m[i] * a[i].norm();
  }
  EXPECT_LT(p.norm() / scale, 1e-13);
}

TEST(GravityMoments, RootMomentsMatchDirectSums) {
  Cloud c = plummer(5000, 11);
  for (std::size_t i = 0; i < c.m.size(); ++i) c.m[i] *= 1.0 + 0.5 * std::sin(double(i));  // unequal masses
  Octree<3> tree;
  tree.build(c.x, c.h);
  GravityMoments<3> mom;
  mom.compute(tree, c.m, 0.5);
  double M = 0.0;
  Vec<3> com = Vec<3>::Zero();
  for (std::size_t i = 0; i < c.m.size(); ++i) {
    M += c.m[i];
    com += c.m[i] * c.x[i];
  }
  com /= M;
  Mat<3> Q = Mat<3>::Zero();
  for (std::size_t i = 0; i < c.m.size(); ++i) {
    const Vec<3> s = c.x[i] - com;
    Q += c.m[i] * (3.0 * s * s.transpose() - s.squaredNorm() * Mat<3>::Identity());
  }
  const auto& root = mom.nodes()[0];
  EXPECT_NEAR(root.mass, M, 1e-13 * M);
  EXPECT_LT((root.com - com).norm(), 1e-13);
  EXPECT_LT((root.quad - Q).norm(), 1e-12 * Q.norm());
  EXPECT_NEAR(root.quad.trace(), 0.0, 1e-13 * Q.norm());
  // Every node: l/theta + delta with theta = 0.5.
  for (std::size_t k = 0; k < tree.nodes().size(); ++k) {
    const auto& nd = tree.nodes()[k];
    const auto& mo = mom.nodes()[k];
    EXPECT_NEAR(mo.r_open, 2.0 * (2.0 * nd.half().maxCoeff()) + (mo.com - nd.centre()).norm(), 1e-12);
  }
}

// The issue's acceptance figure: RMS relative force error <= 1e-3 at theta = 0.5.
TEST(GravityTree, ForceErrorAtTheta05UniformBall) {
  const Errors e = tree_errors(uniform_ball(20000, 1), 0.5, 2000);
  std::printf("uniform ball N=2e4 theta=0.5: rms rel %.3e, global %.3e, max %.3e, phi rms %.3e\n", e.rms_rel,
              e.global_rel, e.max_rel, e.phi_rms_rel);
  EXPECT_LT(e.rms_rel, 1e-3);
  EXPECT_LT(e.phi_rms_rel, 1e-4);
}

TEST(GravityTree, ForceErrorAtTheta05Plummer) {
  const Errors e = tree_errors<WendlandC2>(plummer(20000, 2), 0.5, 2000);
  std::printf("Plummer N=2e4 theta=0.5: rms rel %.3e, global %.3e, max %.3e, phi rms %.3e\n", e.rms_rel,
              e.global_rel, e.max_rel, e.phi_rms_rel);
  EXPECT_LT(e.rms_rel, 1e-3);
  EXPECT_LT(e.phi_rms_rel, 1e-4);
}

TEST(GravityTree, ErrorFallsWithThetaAndVanishesAtZero) {
  const Cloud c = uniform_ball(5000, 4);
  const Errors e10 = tree_errors(c, 1.0, 500), e05 = tree_errors(c, 0.5, 500), e03 = tree_errors(c, 0.3, 500);
  const Errors e0 = tree_errors(c, 0.0, 500);
  EXPECT_LT(e05.rms_rel, e10.rms_rel);
  EXPECT_LT(e03.rms_rel, e05.rms_rel);
  EXPECT_LT(e0.rms_rel, 1e-12);  // every node opened: the direct sum in another order
}

TEST(GravityTree, BitwiseSameForOneAndTwoThreads) {
  const Cloud c = plummer(20000, 5);
  Octree<3> tree;
  tree.build(c.x, c.h);
  std::vector<Vec<3>> a1, a2;
  std::vector<double> p1, p2;
  const int saved = omp_get_max_threads();
  GravityMoments<3> m1, m2;
  omp_set_num_threads(1);
  m1.compute(tree, c.m, 0.6);
  physics::gravity_tree<3, CubicSpline>(tree, m1, 1.0, a1, p1);
  omp_set_num_threads(2);
  m2.compute(tree, c.m, 0.6);
  physics::gravity_tree<3, CubicSpline>(tree, m2, 1.0, a2, p2);
  omp_set_num_threads(saved);
  for (std::size_t i = 0; i < a1.size(); ++i) {
    ASSERT_EQ(p1[i], p2[i]) << i;
    for (int k = 0; k < 3; ++k) ASSERT_EQ(a1[i][k], a2[i][k]) << i;
  }
}

TEST(GravityTree, RowsOnlyGetTheirSumsTheOthersAreLeft) {
  // Individual time steps walk the tree for the active particles alone (Rows with a mask):
  // theirs are the full walk's values to the bit, everyone else's entries are not touched.
  const Cloud c = plummer(3000, 6);
  Octree<3> tree;
  tree.build(c.x, c.h);
  GravityMoments<3> mom;
  mom.compute(tree, c.m, 0.6);
  std::vector<Vec<3>> a_all, a_rows;
  std::vector<double> p_all, p_rows;
  physics::gravity_tree<3, CubicSpline>(tree, mom, 1.0, a_all, p_all);
  std::vector<std::uint32_t> list;
  std::vector<std::uint8_t> mask(c.x.size(), 0);
  for (std::uint32_t i = 0; i < c.x.size(); i += 7) {
    list.push_back(i);
    mask[i] = 1;
  }
  a_rows.assign(c.x.size(), Vec<3>::Constant(-1.0));
  p_rows.assign(c.x.size(), -1.0);
  physics::gravity_tree<3, CubicSpline>(tree, mom, 1.0, a_rows, p_rows,
                                        Rows{list.data(), static_cast<std::int64_t>(list.size()), mask.data()});
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    if (mask[i]) {
      ASSERT_EQ(p_rows[i], p_all[i]) << i;
      for (int k = 0; k < 3; ++k) ASSERT_EQ(a_rows[i][k], a_all[i][k]) << i;
    } else {
      ASSERT_EQ(p_rows[i], -1.0) << i;
      ASSERT_EQ(a_rows[i][0], -1.0) << i;
    }
  }
}

namespace {

const char* kSphere = R"(
scene: gravity-sphere
dimensions: 3
physics: {gravity: @METHOD@}
gravity: {theta: 0.5, G: 1.0}
sph: {kernel: cubic_spline, smoothing: {eta: 1.2, adaptive: true}, density: continuity}
time: {end: 1.0}
materials:
  - {name: gas, eos: {type: ideal_gas, gamma: 1.6666666666666667}}
bodies:
  - {name: ball, material: gas, shape: {type: sphere, radius: 1.0}, spacing: @SPACING@, lattice: hcp,
     state: {density: 1.0, pressure: 1.0}}
)";

}  // namespace

// About 3e4 particles (hcp, spacing 0.058): one evaluation of the Barnes-Hut pass.
TEST(GravitySphere, PotentialEnergyAndInteriorAcceleration) {
  const Scene sc =
      parse_scene_text(isph::testing::fill(kSphere, {{"METHOD", "barnes_hut"}, {"SPACING", "0.058"}}), "s.yaml");
  Model<3> model(sc);
  State<3> s = make_initial_state<3>(sc, model.field_groups());
  model.derivatives(s);
  const Totals t = compute_totals(s.ps);
  const double M = t.mass, R = 1.0, rho = 1.0;
  const double U = -3.0 * M * M / (5.0 * R);
  std::printf("uniform sphere N=%zu: W = %.6f, -3GM^2/(5R) = %.6f, rel err %.3e\n", s.ps.n, t.e_pot, U,
              (t.e_pot - U) / std::abs(U));
  EXPECT_GT(s.ps.n, 25000u);
  EXPECT_LT(std::abs(t.e_pot - U) / std::abs(U), 0.01);
  // Radial acceleration -(4/3) pi G rho r inside, away from the surface layer.
  double err2 = 0.0;
  long cnt = 0;
  for (std::size_t i = 0; i < s.ps.n; ++i) {
    const double r = s.ps.x[i].norm();
    if (r < 0.2 || r > 0.8) continue;
    const Vec<3> expect = -(4.0 / 3.0) * kPi * rho * s.ps.x[i];
    err2 += (s.ps.a_grav[i] - expect).squaredNorm() / expect.squaredNorm();
    ++cnt;
    EXPECT_EQ(s.ps.dv[i], s.ps.dv[i]);  // finite
  }
  const double rms = std::sqrt(err2 / double(cnt));
  std::printf("interior acceleration rms rel deviation from (4/3) pi G rho r: %.3e over %ld particles\n", rms, cnt);
  EXPECT_LT(rms, 0.01);
}

TEST(GravitySphere, PassOrderAndDirectMatchesTree) {
  const Scene sd = parse_scene_text(isph::testing::fill(kSphere, {{"METHOD", "direct"}, {"SPACING", "0.2"}}), "d.yaml");
  const Scene sb =
      parse_scene_text(isph::testing::fill(kSphere, {{"METHOD", "barnes_hut"}, {"SPACING", "0.2"}}), "b.yaml");
  Model<3> md(sd), mb(sb);
  const auto names = mb.pass_names();
  const auto f = std::find(names.begin(), names.end(), "force"), g = std::find(names.begin(), names.end(), "gravity");
  ASSERT_NE(g, names.end());
  EXPECT_LT(f - names.begin(), g - names.begin());
  State<3> s1 = make_initial_state<3>(sd, md.field_groups()), s2 = make_initial_state<3>(sb, mb.field_groups());
  md.derivatives(s1);
  mb.derivatives(s2);
  double worst = 0.0, a_max = 0.0, a_scale = 0.0;
  Vec<3> p = Vec<3>::Zero();
  for (std::size_t i = 0; i < s1.ps.n; ++i) {
    a_max = std::max(a_max, s1.ps.a_grav[i].norm());
    p += s1.ps.m[i] * s1.ps.a_grav[i];
    a_scale += s1.ps.m[i] * s1.ps.a_grav[i].norm();
  }
  // Direct pair forces and the adaptive-softening correction are antisymmetric.
  EXPECT_LT(p.norm() / a_scale, 1e-13);
  for (std::size_t i = 0; i < s1.ps.n; ++i) {
    worst = std::max(worst, (s1.ps.a_grav[i] - s2.ps.a_grav[i]).norm() / a_max);
    // dv = hydro + gravity: the pass adds.
    EXPECT_NEAR((s1.ps.dv[i] - s1.ps.a_grav[i]).norm(), (s2.ps.dv[i] - s2.ps.a_grav[i]).norm(), 1e-12);
  }
  EXPECT_LT(worst, 5e-3);  // largest single deviation, relative to the largest |a|
  Model<3> none(parse_scene_text(isph::testing::fill(kSphere, {{"METHOD", "none"}, {"SPACING", "0.2"}}), "n.yaml"));
  const auto nn = none.pass_names();
  EXPECT_EQ(std::find(nn.begin(), nn.end(), "gravity"), nn.end());
  EXPECT_FALSE(none.field_groups().gravity);
}
