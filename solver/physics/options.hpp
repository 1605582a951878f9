#pragma once
// The physics' run-time options (the scene's `physics:` and `sph:` choices), kept with the
// physics so the scene depends on them and never the reverse. Each is resolved once per run
// into the loop compiled for it (DESIGN, principle 4).

namespace isph {

// sph.density: drho/dt from the velocity divergence, or rho as the kernel sum of the masses.
enum class DensityMethod { continuity, summation };
enum class Plasticity { none, von_mises };
enum class DamageModel { none, grady_kipp };
// Growth of D^(1/3) with the active flaws: n_act^(1/3) c_g / R_s (OpenSPH) or n_act c_g / R_s
// (miluphcuda, Schaefer et al. 2016); see physics/damage.hpp.
enum class DamageGrowth { cube_root, linear };
// Which active flaws drive the growth of D^(1/3):
//   current     the flaws whose threshold the local strain exceeds now (Benz & Asphaug 1995
//               as miluphcuda and SWIFT implement it): cracks grow only under tension
//   cumulative  every flaw ever activated, also after the tension has gone (the model of
//               this code before the fragmentation validation; over-damages, see
//               campaigns/validation/README.md)
enum class DamageActiveFlaws { current, cumulative };

// The length R_s that a crack at c_g takes R_s / c_g to cross (d(D^(1/3))/dt ~ c_g / R_s):
//   support  the kernel's support radius (2 h for the kernels here; miluphcuda's `sml`)
//   h        the smoothing length
//   spacing  the particle's own size (m / rho)^(1/d) (SWIFT)
enum class DamageLength { support, h, spacing };

enum class GravityMethod { none, barnes_hut, direct };
// Kernel-gradient correction with strength (physics/gradient_correction.hpp): none; the
// velocity gradient only (strain_rate, the default, robust in impacts); or every gradient of
// the solid's equations (full: momentum, continuity, energy; for elastic, small-strain scenes).
enum class GradientCorrection { none, strain_rate, full };
// Artificial viscosity limiter (hydro scheme only): none; Balsara's (1995) factor that keeps
// the viscosity in compression and takes it out of shear (physics/balsara.hpp); or Morris &
// Monaghan's (1997) alpha per particle, raised in compression and decaying elsewhere
// (physics/morris_monaghan.hpp).
enum class ViscositySwitch { none, balsara, morris_monaghan };

// A material's Weibull flaw distribution, n(eps) = k eps^m per unit volume (Benz & Asphaug 1994).
struct WeibullConfig {
  double k = 0.0;
  double m = 0.0;
};

}  // namespace isph
