// The expansion limit of the time step (integrate/timestep.hpp): with continuity density a
// particle whose neighbours recede may not integrate its density through zero. The Courant
// limit does not see it (v_sig is the sound speed alone where nothing approaches).
#include <gtest/gtest.h>

#include <cmath>

#include "sim_helpers.hpp"

using namespace isph;
using isph::testing::fill;

namespace {

const char* kGas = R"(scene: gas
dimensions: 1
sph: {kernel: cubic_spline, density: @DENSITY@}
time: {end: 1.0, courant: 0.3}
materials:
  - {name: gas, eos: {type: ideal_gas, gamma: 1.4}}
bodies:
  - {name: a, material: gas, shape: {type: box, min: [0, 0, 0], max: [1, 0, 0]}, spacing: 0.01,
     state: {density: 1.0, pressure: 1.0}}
)";

}  // namespace

TEST(TimeStep, ExpansionLimitsAParticleWhoseDensityFallsFast) {
  const Scene sc = parse_scene_text(fill(kGas, {{"DENSITY", "continuity"}}), "gas.yaml");
  Model<1> model(sc);
  State<1> s = make_initial_state<1>(sc, model.field_groups());
  model.derivatives(s);
  const StepChoice calm = model.time_step(s);
  EXPECT_NE(calm.limit, StepLimit::expansion);
  // One particle's density falls at 1e3 / s: C rho / |drho| = 0.3 * 1 / 1e3 = 3e-4 s, far
  // below its Courant step (0.3 * h / c ~ 3e-3 s).
  const std::size_t k = s.ps.n / 2;
  s.ps.drho[k] = -1.0e3 * s.ps.rho[k];
  const StepChoice c = model.time_step(s);
  EXPECT_EQ(c.limit, StepLimit::expansion);
  EXPECT_EQ(c.particle, static_cast<long>(k));
  EXPECT_DOUBLE_EQ(c.dt, 0.3 * s.ps.rho[k] / std::abs(s.ps.drho[k]));
  EXPECT_LT(c.dt, 0.5 * calm.dt);
  EXPECT_STREQ(to_string(c.limit), "expansion");
  // With summation density there is no integrated density to run through zero.
  const Scene ss = parse_scene_text(fill(kGas, {{"DENSITY", "summation"}}), "gas.yaml");
  Model<1> ms(ss);
  State<1> t = make_initial_state<1>(ss, ms.field_groups());
  ms.derivatives(t);
  t.ps.drho[k] = -1.0e3 * t.ps.rho[k];
  EXPECT_NE(ms.time_step(t).limit, StepLimit::expansion);
}
