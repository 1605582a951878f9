// A plane compression pulse in an elastic solid travels at the longitudinal speed
// c_L = sqrt((K + 4 mu/3)/rho) (REFERENCES.md). 2-D strip, periodic across, plane strain: the
// 3-D trace in the deviator is what gives 4 mu/3 (a 2-D trace would give K + mu, 5 % slower
// here, and no strength K alone, 23 % slower).
// A Gaussian velocity pulse splits into a right- and a left-going half; the centroid of v_x
// over the right half of the strip is followed between two times after they separated.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_helpers.hpp"

using namespace isph;

namespace {

const char* kStrip = R"(
scene: pulse
dimensions: 2
physics: {strength: @STRENGTH@}
sph: {kernel: cubic_spline, smoothing: {eta: 1.2, adaptive: false}, density: continuity}
time: {end: 1.0, courant: 0.3}
materials:
  - {name: rock, eos: {type: murnaghan, rho0: 1000, K: 1.0e7, n: 1}, shear_modulus: 5.0e6}
bodies:
  - {name: strip, material: rock, shape: {type: box, min: [0, 0, 0], max: [2, 0.08, 0]}, spacing: 0.01,
     state: {density: 1000}}
domain: {min: [0, 0, 0], max: [2, 0.08, 0], periodic: [true, true, false]}
)";

double measured_speed(bool strength) {
  const Scene sc = parse_scene_text(isph::testing::fill(kStrip, {{"STRENGTH", strength ? "true" : "false"}}),
                                    "pulse.yaml");
  Model<2> model(sc);
  State<2> s = make_initial_state<2>(sc, model.field_groups());
  const double w = 0.06, A = 0.1;  // width 6 dx; A / c_L ~ 1e-3: linear
  for (std::size_t i = 0; i < s.ps.n; ++i) {
    const double q = (s.ps.x[i][0] - 1.0) / w;
    s.ps.v[i][0] = A * std::exp(-q * q);
  }
  TimeIntegrator<2> integ(model);
  auto centroid = [&] {
    double sx = 0.0, sw = 0.0;
    for (std::size_t i = 0; i < s.ps.n; ++i)
      if (s.ps.x[i][0] > 1.0) {
        sx += s.ps.v[i][0] * s.ps.x[i][0];
        sw += s.ps.v[i][0];
      }
    return sx / sw;
  };
  const double c_guess = std::sqrt((1e7 + (strength ? 4.0 / 3.0 * 5e6 : 0.0)) / 1000.0);
  const double t1 = 4.0 * w / c_guess, t2 = 0.75 / c_guess;  // separated; still inside the strip
  while (s.t < t1) integ.step(s, t1);
  const double x1 = centroid();
  while (s.t < t2) integ.step(s, t2);
  const double x2 = centroid();
  return (x2 - x1) / (t2 - t1);
}

}  // namespace

TEST(ElasticWave, PlaneCompressionPulseTravelsAtLongitudinalSpeed) {
  const double cL = std::sqrt((1e7 + 4.0 / 3.0 * 5e6) / 1000.0);
  const double c = measured_speed(true);
  std::printf("pulse speed %.3f m/s, c_L %.3f m/s, error %+.2f %%\n", c, cL, 100.0 * (c / cL - 1.0));
  RecordProperty("speed_error_percent", std::to_string(100.0 * (c / cL - 1.0)));
  EXPECT_LT(std::abs(c / cL - 1.0), 0.03);
  // told apart from the 2-D-trace deviator's sqrt((K + mu)/rho)
  EXPECT_GT(c, 0.5 * (cL + std::sqrt((1e7 + 5e6) / 1000.0)));
}

TEST(ElasticWave, HydroPulseTravelsAtBulkSoundSpeed) {
  const double c0 = std::sqrt(1e7 / 1000.0);
  const double c = measured_speed(false);
  std::printf("pulse speed %.3f m/s, c0 %.3f m/s, error %+.2f %%\n", c, c0, 100.0 * (c / c0 - 1.0));
  EXPECT_LT(std::abs(c / c0 - 1.0), 0.03);
}
