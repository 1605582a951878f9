// physics.stiffness_scale, the reduced-stiffness technique for stiff, slow impacts: moduli
// scaled by f, so the longitudinal sound speed by sqrt(f) and the first Courant step by
// 1/sqrt(f); yield stress, density and gases untouched; out-of-range factors refused.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "integrate/model.hpp"
#include "scene/initial_state.hpp"
#include "scene/parse.hpp"

using namespace isph;

namespace {

std::string scene(const std::string& scale) {
  return R"(scene: soft
dimensions: 2
physics: {strength: true, plasticity: von_mises)" +
         scale + R"(}
time: {end: 1.0e-4}
materials:
  - {name: rock, eos: {type: murnaghan, rho0: 2860, K: 2.67e10, n: 5.5}, shear_modulus: 2.27e10, yield_stress: 3.5e9}
  - {name: basalt, eos: {type: tillotson, rho0: 2700, A: 2.67e10, B: 2.67e10, a: 0.5, b: 1.5, alpha: 5, beta: 5,
     u0: 4.87e8, u_iv: 4.72e6, u_cv: 1.82e7}, shear_modulus: 2.27e10, yield_stress: 3.5e9}
bodies:
  - {name: a, material: rock, shape: {type: sphere, radius: 0.02}, spacing: 2.0e-3}
  - {name: b, material: basalt, shape: {type: sphere, radius: 0.02}, spacing: 2.0e-3, position: [0.05, 0, 0]}
)";
}

double first_step(const Scene& sc) {
  Model<2> model(sc);
  State<2> s = make_initial_state<2>(sc, model.field_groups());
  model.derivatives(s);
  return model.time_step(s).dt;
}

}  // namespace

TEST(StiffnessScale, ScalesModuliAndTheSoundLimitedStep) {
  const Scene plain = parse_scene_text(scene(""), "s.yaml");
  const Scene soft = parse_scene_text(scene(", stiffness_scale: 0.04"), "s.yaml");
  EXPECT_DOUBLE_EQ(soft.materials[0].eos.K, 0.04 * plain.materials[0].eos.K);
  EXPECT_DOUBLE_EQ(soft.materials[0].shear_modulus, 0.04 * plain.materials[0].shear_modulus);
  EXPECT_DOUBLE_EQ(soft.materials[1].eos.A, 0.04 * plain.materials[1].eos.A);
  EXPECT_DOUBLE_EQ(soft.materials[1].eos.B, 0.04 * plain.materials[1].eos.B);
  EXPECT_DOUBLE_EQ(soft.materials[1].yield_stress, plain.materials[1].yield_stress);
  EXPECT_DOUBLE_EQ(soft.materials[1].eos.rho0, plain.materials[1].eos.rho0);
  // bodies at rest: the step is c_L-limited, c_L ~ sqrt(modulus)
  EXPECT_NEAR(first_step(soft) / first_step(plain), 5.0, 1e-6);
  for (const char* bad : {", stiffness_scale: 0", ", stiffness_scale: 1.5", ", stiffness_scale: -1"}) {
    try {
      parse_scene_text(scene(bad), "s.yaml");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("physics.stiffness_scale"), std::string::npos) << e.what();
    }
  }
}
