#pragma once
// First flexural mode of a cantilever (clamped at x = 0, free at x = L) as an initial
// transverse velocity, for the oscillating-plate test of Gray, Monaghan & Swift (2001,
// CMAME 190, 6641, eq. 4.3):
//   v_y(x) = V_f c0 [M (cos kx - cosh kx) - N (sin kx - sinh kx)] / Q,
//   M = sin kL + sinh kL, N = cos kL + cosh kL, Q = 2 (cos kL sinh kL - sin kL cosh kL),
// c0 = sqrt(K/rho0); kL = 1.875 is the first mode. Thin-plate theory (plane strain):
//   omega^2 = E H^2 k^4 / (12 rho (1 - nu^2)).
#include <cmath>

namespace isph {

inline double cantilever_mode_velocity(double x, double L, double kL, double V_f, double c0) noexcept {
  const double k = kL / L;
  const double M = std::sin(kL) + std::sinh(kL), N = std::cos(kL) + std::cosh(kL);
  const double Q = 2.0 * (std::cos(kL) * std::sinh(kL) - std::sin(kL) * std::cosh(kL));
  return V_f * c0 * (M * (std::cos(k * x) - std::cosh(k * x)) - N * (std::sin(k * x) - std::sinh(k * x))) / Q;
}

// Thin-plate period 2 pi / omega in plane strain, from K and mu.
inline double thin_plate_period(double L, double H, double kL, double rho, double K, double mu) noexcept {
  const double E = 9.0 * K * mu / (3.0 * K + mu), nu = (3.0 * K - 2.0 * mu) / (2.0 * (3.0 * K + mu));
  const double k = kL / L;
  const double omega = std::sqrt(E * H * H * k * k * k * k / (12.0 * rho * (1.0 - nu * nu)));
  return 2.0 * M_PI / omega;
}

}  // namespace isph
