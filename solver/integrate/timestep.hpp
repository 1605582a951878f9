#pragma once
// Time-step criteria, per particle, and the deterministic minimum over all particles.
#include <cmath>
#include <limits>
#include <string>

namespace isph {

enum class StepLimit { courant, force, damage, adaptive, output, end, maximum, expansion };

inline const char* to_string(StepLimit l) {
  switch (l) {
    case StepLimit::courant: return "courant";
    case StepLimit::force: return "force";
    case StepLimit::damage: return "damage";
    case StepLimit::adaptive: return "error_control";
    case StepLimit::output: return "output_time";
    case StepLimit::end: return "end_time";
    case StepLimit::maximum: return "dt_max";
    case StepLimit::expansion: return "expansion";
  }
  return "?";
}

struct StepChoice {
  double dt = std::numeric_limits<double>::infinity();
  StepLimit limit = StepLimit::maximum;
  long particle = -1;  // index of the limiting particle (-1: not a particle criterion)

  // Deterministic: the smaller dt wins, ties go to the lower particle index.
  void take(double cand, StepLimit why, long i) noexcept {
    if (cand < dt || (cand == dt && i >= 0 && (particle < 0 || i < particle))) {
      dt = cand;
      limit = why;
      particle = i;
    }
  }
};

// A step cut to land exactly on a limit `remaining` ahead (an output time, the end of a
// block) without leaving a sliver before it: the whole remainder once dt reaches it (lands),
// half of it when dt would leave less than half.
inline double fit_to_limit(double dt, double remaining, bool& lands) noexcept {
  lands = dt >= remaining * (1.0 - 1e-12);
  if (lands) return remaining;
  return dt > 0.5 * remaining ? 0.5 * remaining : dt;
}

// Courant: dt = C h / v_sig (Monaghan 1997, JCP 136, 298, eq. 2.17).
inline double courant_dt(double courant, double h, double vsig) noexcept {
  return courant * h / vsig;
}

// Expansion (continuity density): dt = C rho / |drho/dt| = C / |div v|, so that the
// integrated density changes by at most the fraction C in a step. The Courant limit does not
// bound it where neighbours recede (ejecta, a free surface flying apart: v_sig is then the
// sound speed alone, which expanded rock lowers, while |div v| h is the receding speed); a
// step past 1 / |div v| drives the density through zero.
inline double expansion_dt(double courant, double rho, double drho) noexcept {
  return drho != 0.0 ? courant * rho / std::abs(drho) : std::numeric_limits<double>::infinity();
}

// Force: dt = f sqrt(h / |a|) (Monaghan 1992, eq. 10.2).
inline double force_dt(double factor, double h, double a_norm) noexcept {
  return a_norm > 0.0 ? factor * std::sqrt(h / a_norm) : std::numeric_limits<double>::infinity();
}

}  // namespace isph
