#pragma once
// The Sedov-Taylor point blast: a shock of radius R(t) = xi0 (E t^2 / rho0)^(1/(d+2)) in d
// dimensions (spherical d = 3, cylindrical d = 2, E per unit length), with post-shock
// density rho0 (gamma + 1)/(gamma - 1) and post-shock speed 2/(gamma + 1) dR/dt (strong-shock
// jump conditions). xi0 from the similarity solution (Sedov 1959; Kamm & Timmes 2007):
// 1.03278 (gamma 1.4) and 1.15167 (5/3) spherical, 1.00402 (1.4) cylindrical.
#include <cmath>

namespace isph {

inline double sedov_xi0(int dimensions, double gamma) noexcept {
  auto is = [&](double g) { return std::abs(gamma - g) < 1e-6; };
  if (dimensions == 3 && is(1.4)) return 1.03278;
  if (dimensions == 3 && is(5.0 / 3.0)) return 1.15167;
  if (dimensions == 2 && is(1.4)) return 1.00402;
  return 0.0;
}

inline bool sedov_constant_known(int dimensions, double gamma) noexcept { return sedov_xi0(dimensions, gamma) > 0.0; }

inline double sedov_radius(int dimensions, double gamma, double energy, double rho0, double t) noexcept {
  return sedov_xi0(dimensions, gamma) * std::pow(energy * t * t / rho0, 1.0 / (dimensions + 2));
}

}  // namespace isph
