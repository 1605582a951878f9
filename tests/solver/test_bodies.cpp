// Bodies: every shape's mass is rho x its volume, rotations, particle counts, and the
// optional settling phase.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "integrate/model.hpp"
#include "scene/initial_state.hpp"
#include "scene/lattice.hpp"
#include "scene/parse.hpp"
#include "scene/settle.hpp"
#include "scene/shapes.hpp"
#include "sim_helpers.hpp"

using namespace isph;
using isph::testing::fill;

namespace {

const char* kOneBody = R"(scene: body-test
dimensions: @D@
time: {end: 1.0e-3}
materials:
  - {name: rock, eos: {type: murnaghan, rho0: 2500, K: 1.0e9}}
bodies:
  - name: b
    material: rock
    shape: @SHAPE@
    @SIZE@
    lattice: @LATTICE@
@EXTRA@)";

std::string one_body(int d, const std::string& shape, const std::string& size, const std::string& lattice,
                     const std::string& extra = "") {
  return fill(kOneBody,
              {{"D", std::to_string(d)}, {"SHAPE", shape}, {"SIZE", size}, {"LATTICE", lattice}, {"EXTRA", extra}});
}

template <int D>
double total_mass(const State<D>& s) {
  double m = 0.0;
  for (double x : s.ps.m) m += x;
  return m;
}

std::string error_of(const std::string& yaml) {
  try {
    parse_scene_text(yaml, "test.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

}  // namespace

TEST(BodiesMass, EveryShapeGetsRhoTimesItsVolume) {
  struct Case {
    int d;
    const char* shape;
    double volume;
  };
  const double pi = std::acos(-1.0);
  const std::vector<Case> cases{
      {3, "{type: sphere, radius: 0.05}", 4.0 / 3.0 * pi * 1.25e-4},
      {3, "{type: spheroid, semi_axes: [0.1, 0.05, 0.03]}", 4.0 / 3.0 * pi * 0.1 * 0.05 * 0.03},
      {3, "{type: box, min: [0, 0, 0], max: [0.1, 0.06, 0.04]}", 0.1 * 0.06 * 0.04},
      {3, "{type: shell, inner: 0.03, outer: 0.05}", 4.0 / 3.0 * pi * (1.25e-4 - 2.7e-5)},
      {2, "{type: sphere, radius: 0.05}", pi * 0.0025},
      {2, "{type: spheroid, semi_axes: [0.1, 0.05]}", pi * 0.005},
      {2, "{type: shell, inner: 0.02, outer: 0.05}", pi * (0.0025 - 0.0004)},
      {1, "{type: sphere, radius: 0.05}", 0.1},
  };
  for (const Case& c : cases)
    for (const char* lattice : {"cubic", "hcp"}) {
      const Scene sc = parse_scene_text(one_body(c.d, c.shape, "spacing: 0.004", lattice), "m.yaml");
      const std::string what = std::string(c.shape) + " " + lattice + " d=" + std::to_string(c.d);
      EXPECT_NEAR(shape_volume(sc.bodies[0].shape, c.d), c.volume, 1e-12 * c.volume) << what;
      double m = 0.0;
      long n = 0;
      if (c.d == 3) {
        const State<3> s = make_initial_state<3>(sc, FieldGroups{});
        m = total_mass(s);
        n = static_cast<long>(s.ps.n);
      } else if (c.d == 2) {
        const State<2> s = make_initial_state<2>(sc, FieldGroups{});
        m = total_mass(s);
        n = static_cast<long>(s.ps.n);
      } else {
        const State<1> s = make_initial_state<1>(sc, FieldGroups{});
        m = total_mass(s);
        n = static_cast<long>(s.ps.n);
      }
      EXPECT_NEAR(m, 2500.0 * c.volume, 1e-12 * 2500.0 * c.volume) << what;
      // the particle mass is close to rho x cell volume: the lattice fills the shape
      const BodyInfo info = describe_bodies(sc)[0];
      EXPECT_EQ(info.particles, n);
      // (hcp rows meet the flat faces of a thin box badly: 4 % here)
      EXPECT_LT(std::fabs(info.volume_error()), 0.05) << what << " volume error " << info.volume_error();
    }
}

TEST(BodiesMass, ParticleCountOption) {
  for (const char* lattice : {"cubic", "hcp"}) {
    const Scene sc =
        parse_scene_text(one_body(3, "{type: spheroid, semi_axes: [0.1, 0.05, 0.05]}", "particles: 8000", lattice),
                         "n.yaml");
    const auto n = static_cast<double>(count_particles(sc));
    EXPECT_NEAR(n, 8000.0, 0.01 * 8000.0) << lattice;
    const State<3> s = make_initial_state<3>(sc, FieldGroups{});
    EXPECT_EQ(static_cast<double>(s.ps.n), n);
  }
}

TEST(BodiesRotation, TurnsTheLatticeAboutXThenYThenZThenMovesIt) {
  const std::string shape = "{type: spheroid, semi_axes: [0.1, 0.05, 0.03]}";
  const Scene plain = parse_scene_text(one_body(3, shape, "spacing: 0.01", "hcp"), "a.yaml");
  std::string y = one_body(3, shape, "spacing: 0.01\n    rotation_deg: [10, 20, 30]\n    position: [1, 2, 3]", "hcp");
  const Scene turned = parse_scene_text(y, "b.yaml");
  const State<3> s0 = make_initial_state<3>(plain, FieldGroups{});
  const State<3> s1 = make_initial_state<3>(turned, FieldGroups{});
  ASSERT_EQ(s0.ps.n, s1.ps.n);
  for (std::size_t i = 0; i < s0.ps.n; ++i) {
    const Point3 r = rotate_xyz({s0.ps.x[i][0], s0.ps.x[i][1], s0.ps.x[i][2]}, {10, 20, 30});
    EXPECT_LT((s1.ps.x[i] - Vec<3>(r[0] + 1, r[1] + 2, r[2] + 3)).norm(), 1e-15);
  }
  // a quarter turn about z lays the long axis along y
  const Scene quarter =
      parse_scene_text(one_body(3, shape, "spacing: 0.01\n    rotation_deg: [0, 0, 90]", "hcp"), "c.yaml");
  const State<3> sq = make_initial_state<3>(quarter, FieldGroups{});
  double xmax = 0.0, ymax = 0.0;
  for (const auto& x : sq.ps.x) {
    xmax = std::max(xmax, std::fabs(x[0]));
    ymax = std::max(ymax, std::fabs(x[1]));
  }
  EXPECT_LE(xmax, 0.05 + 1e-12);
  EXPECT_GT(ymax, 0.09);
}

TEST(BodiesRotation, LowerDimensionsTurnInTheirPlaneOnly) {
  const std::string e2 =
      error_of(one_body(2, "{type: sphere, radius: 0.05}", "spacing: 0.01\n    rotation_deg: [10, 0, 0]", "hcp"));
  EXPECT_NE(e2.find("bodies[0].rotation_deg: a 2-D body turns about z only"), std::string::npos) << e2;
  const std::string e1 =
      error_of(one_body(1, "{type: sphere, radius: 0.05}", "spacing: 0.01\n    rotation_deg: [0, 0, 30]", "cubic"));
  EXPECT_NE(e1.find("bodies[0].rotation_deg: a 1-D body cannot turn"), std::string::npos) << e1;
  EXPECT_NO_THROW(
      parse_scene_text(one_body(2, "{type: sphere, radius: 0.05}", "spacing: 0.01\n    rotation_deg: [0, 0, 30]", "hcp"),
                       "ok.yaml"));
}

// ---- settling ----

namespace {

// Two identical discs, compressed 2 % (so they push outwards), close enough for their kernels
// to overlap; the second one moving. @SETTLE@ is the settle block.
const char* kTwoDiscs = R"(scene: settle-test
dimensions: 2
time: {end: 1.0e-3}
materials:
  - {name: rock, eos: {type: murnaghan, rho0: 1000, K: 1.0e6, n: 4}}
bodies:
  - {name: a, material: rock, shape: {type: sphere, radius: 0.02}, spacing: 0.004, lattice: hcp,
     state: {density: 1020}}
  - {name: b, material: rock, shape: {type: sphere, radius: 0.02}, spacing: 0.004, lattice: hcp,
     state: {density: 1020}, position: [0.044, 0, 0], velocity: [-0.5, 0.1, 0]}
  - {name: wall, material: rock, shape: {type: box, min: [-0.04, -0.04, 0], max: [0.04, -0.03, 0]}, spacing: 0.004,
     fixed: true}
@SETTLE@)";

template <int D>
Vec<D> body_centre(const State<D>& s, int b) {
  Vec<D> mx = Vec<D>::Zero();
  double m = 0.0;
  for (std::size_t i = 0; i < s.ps.n; ++i)
    if (s.ps.body[i] == b) {
      mx += s.ps.m[i] * s.ps.x[i];
      m += s.ps.m[i];
    }
  return mx / m;
}

}  // namespace

TEST(BodiesSettle, OffByDefaultAndByZeroTime) {
  EXPECT_FALSE(parse_scene_text(fill(kTwoDiscs, {{"SETTLE", ""}}), "s.yaml").settle.has_value());
  EXPECT_FALSE(parse_scene_text(fill(kTwoDiscs, {{"SETTLE", "settle: {time: 0}"}}), "s.yaml").settle.has_value());
  const Scene sc = parse_scene_text(fill(kTwoDiscs, {{"SETTLE", "settle: {time: 0.01}"}}), "s.yaml");
  ASSERT_TRUE(sc.settle.has_value());
  EXPECT_DOUBLE_EQ(sc.settle->damping_time, 1e-3);
  const std::string e = error_of(fill(kTwoDiscs, {{"SETTLE", "settle: {time: 0.01, damping: 2}"}}));
  EXPECT_NE(e.find("settle.damping: unknown key"), std::string::npos) << e;
  // without a settle block the call changes nothing
  const Scene off = parse_scene_text(fill(kTwoDiscs, {{"SETTLE", ""}}), "s.yaml");
  Model<2> model(off);
  State<2> s = make_initial_state<2>(off, model.field_groups());
  const auto x0 = s.ps.x;
  EXPECT_EQ(settle_bodies<2>(off, s).steps, 0);
  EXPECT_EQ(s.ps.x, x0);
}

TEST(BodiesSettle, RelaxesEachBodyAloneAndKeepsPlacementAndVelocities) {
  const Scene sc =
      parse_scene_text(fill(kTwoDiscs, {{"SETTLE", "settle: {time: 4.0e-3, damping_time: 4.0e-4}"}}), "s.yaml");
  Model<2> model(sc);
  State<2> s = make_initial_state<2>(sc, model.field_groups());
  const State<2> before = s;
  const SettleReport rep = settle_bodies<2>(sc, s);
  EXPECT_EQ(rep.bodies, 2);  // the fixed wall is left alone
  EXPECT_GT(rep.steps, 10);
  EXPECT_EQ(s.t, 0.0);
  EXPECT_EQ(s.step, 0);
  // a 2 % compression relaxes: the discs grow, their density falls towards rho0
  EXPECT_GT(rep.max_shift, 1e-5);
  double rho_a = 0.0;
  long na = 0;
  for (std::size_t i = 0; i < s.ps.n; ++i)
    if (s.ps.body[i] == 0) {
      rho_a += s.ps.rho[i];
      ++na;
    }
  EXPECT_LT(rho_a / na, 1010.0);
  // the acoustic speed scale is 0.02 c = 0.6 m/s; the damping leaves little of it
  EXPECT_LT(rep.max_speed, 0.03);
  // centres and velocities as placed; the wall untouched
  for (int b = 0; b < 2; ++b) EXPECT_LT((body_centre(s, b) - body_centre(before, b)).norm(), 1e-15);
  ASSERT_EQ(s.ps.n, before.ps.n);
  std::vector<std::size_t> at(s.ps.n);
  for (std::size_t i = 0; i < s.ps.n; ++i) at[s.ps.id[i]] = i;
  for (std::size_t k = 0; k < before.ps.n; ++k) {
    const std::size_t i = at[before.ps.id[k]];
    EXPECT_EQ(s.ps.v[i], before.ps.v[k]);
    EXPECT_EQ(s.ps.body[i], before.ps.body[k]);
    if (before.ps.body[k] == 2) {
      EXPECT_EQ(s.ps.x[i], before.ps.x[k]);
    }
  }
  // each disc settled alone: both relax alike, the facing sides did not feel each other
  std::vector<Vec<2>> ra, rb;
  const Vec<2> ca = body_centre(s, 0), cb = body_centre(s, 1);
  for (std::size_t k = 0; k < before.ps.n; ++k) {
    const std::size_t i = at[before.ps.id[k]];
    if (before.ps.body[k] == 0) ra.push_back(s.ps.x[i] - ca);
    if (before.ps.body[k] == 1) rb.push_back(s.ps.x[i] - cb);
  }
  ASSERT_EQ(ra.size(), rb.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < ra.size(); ++k) worst = std::max(worst, (ra[k] - rb[k]).norm());
  EXPECT_LT(worst, 1e-9);
}

// A body's angular_velocity is a rigid spin about its centre: v = w x r, so a disc of radius
// R spins with angular momentum close to I w = M R^2 w / 2 and no net momentum; a 2-D body
// spins about z only.
TEST(BodiesSpin, AngularVelocityIsARigidSpinAboutTheBodyCentre) {
  const char* yaml = R"(scene: spin
dimensions: 2
time: {end: 1.0e-3}
materials:
  - {name: rock, eos: {type: murnaghan, rho0: 1000, K: 1.0e6, n: 4}}
bodies:
  - {name: disc, material: rock, shape: {type: sphere, radius: 0.05}, spacing: 0.002, position: [1, 2, 0],
     velocity: [3, 0, 0], angular_velocity: [0, 0, 10]}
)";
  const Scene sc = parse_scene_text(yaml, "spin.yaml");
  Model<2> model(sc);
  const State<2> s = make_initial_state<2>(sc, model.field_groups());
  double M = 0.0, Lz = 0.0;
  Vec<2> P = Vec<2>::Zero();
  for (std::size_t i = 0; i < s.ps.n; ++i) {
    const Vec<2> r = s.ps.x[i] - Vec<2>(1, 2);
    const Vec<2> u = s.ps.v[i] - Vec<2>(3, 0);
    EXPECT_NEAR(u[0], -10.0 * r[1], 1e-12);
    EXPECT_NEAR(u[1], 10.0 * r[0], 1e-12);
    M += s.ps.m[i];
    P += s.ps.m[i] * u;
    Lz += s.ps.m[i] * (r[0] * u[1] - r[1] * u[0]);
  }
  EXPECT_LT(P.norm(), 1e-12 * M);
  EXPECT_NEAR(Lz / (0.5 * M * 0.05 * 0.05 * 10.0), 1.0, 0.01);
  std::string bad = yaml;
  bad.replace(bad.find("[0, 0, 10]"), 10, "[1, 0, 10]");
  EXPECT_THROW(parse_scene_text(bad, "spin.yaml"), InputError);
}
