#pragma once
// Description of one particle field: what the registry, snapshots and checkpoints know of it.
#include <string>

namespace isph {

struct FieldDesc {
  const char* name;         // dataset name in snapshots and checkpoints
  const char* unit;         // SI unit string (core/units.hpp)
  const char* description;  // one line, for the snapshot attribute and the docs
  bool restart;             // part of the complete state (goes into checkpoints)
  bool output;              // written to snapshots
};

// Which optional groups of fields a scene needs. Resolved once from the scene; a field
// outside these groups is never allocated.
struct FieldGroups {
  bool strength = false;    // S, dS
  bool plasticity = false;  // plastic_strain
  bool artificial_stress = false;  // R_art
  bool gradient_correction = false;  // grad_corr (strength with sph.gradient_correction)
  bool damage = false;      // damage, its rate, flaw counts
  bool gravity = false;     // a_grav, phi
  bool xsph = false;        // smoothed velocity for XSPH
  bool fixed = false;       // per-particle fixed flag (clamps and walls)
  bool balsara = false;     // Balsara viscosity switch factor
  bool alpha_visc = false;  // Morris & Monaghan viscosity alpha per particle and its rate
  // Checkpoints hold every field, the derived ones too (the leapfrog starts a step from the
  // rates of the evaluation before; a resumed run continues bitwise without a new one).
  bool rates_in_checkpoints = false;
};

}  // namespace isph
