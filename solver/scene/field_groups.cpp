#include "scene/field_groups.hpp"

#include <algorithm>

namespace isph {

FieldGroups field_groups(const Scene& scene) {
  FieldGroups g;
  g.strength = scene.physics.strength;
  g.plasticity = scene.physics.plasticity != Plasticity::none;
  g.damage = scene.physics.damage != DamageModel::none;
  g.gravity = scene.physics.gravity != GravityMethod::none;
  g.artificial_stress = scene.physics.artificial_stress;
  g.gradient_correction = scene.physics.strength && scene.sph.gradient_correction == GradientCorrection::full;
  g.xsph = scene.sph.xsph > 0.0;
  g.balsara = scene.sph.viscosity_switch == ViscositySwitch::balsara;
  g.alpha_visc = scene.sph.viscosity_switch == ViscositySwitch::morris_monaghan;
  g.rates_in_checkpoints = scene.time.integrator == Integrator::leapfrog;
  g.fixed = std::any_of(scene.bodies.begin(), scene.bodies.end(), [](const BodyConfig& b) { return b.fixed; });
  return g;
}

}  // namespace isph
