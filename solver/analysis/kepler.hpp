#pragma once
// The two-body problem: the relative position and velocity after time t of a bound orbit,
// by the Lagrange f and g functions with the eccentric-anomaly change from Kepler's equation
// (Battin 1999, ch. 4; Vallado 2013, alg. 8), valid for any eccentricity below 1 including
// circular orbits.
#include <cmath>
#include <stdexcept>

#include "core/vec.hpp"

namespace isph {

struct KeplerState {
  Vec<3> r, v;
};

// mu = G (m1 + m2); r0, v0 the relative position and velocity at t = 0.
inline KeplerState kepler_propagate(const Vec<3>& r0, const Vec<3>& v0, double mu, double t) {
  const double r0n = r0.norm();
  const double a = 1.0 / (2.0 / r0n - v0.squaredNorm() / mu);
  if (!(a > 0.0) || !std::isfinite(a)) throw std::invalid_argument("kepler_propagate: the orbit is not bound");
  const double n = std::sqrt(mu / (a * a * a));
  const double sigma = r0.dot(v0) / std::sqrt(mu * a);  // e sin E0
  const double ecos = 1.0 - r0n / a;                    // e cos E0
  // n t = dE + sigma (1 - cos dE) - ecos sin dE (Kepler's equation in the change dE).
  const double M = n * t;
  double dE = M;
  for (int it = 0; it < 100; ++it) {
    const double f = dE + sigma * (1.0 - std::cos(dE)) - ecos * std::sin(dE) - M;
    const double fp = 1.0 + sigma * std::sin(dE) - ecos * std::cos(dE);
    const double step = f / fp;
    dE -= step;
    if (std::abs(step) < 1e-15 * std::max(1.0, std::abs(dE))) break;
  }
  const double f = 1.0 - a / r0n * (1.0 - std::cos(dE));
  const double g = t - (dE - std::sin(dE)) / n;
  const Vec<3> r = f * r0 + g * v0;
  const double rn = r.norm();
  const double fdot = -std::sqrt(mu * a) / (rn * r0n) * std::sin(dE);
  const double gdot = 1.0 - a / rn * (1.0 - std::cos(dE));
  return {r, fdot * r0 + gdot * v0};
}

}  // namespace isph
