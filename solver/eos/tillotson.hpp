#pragma once
// Tillotson (1962) EOS as used by Benz & Asphaug (1999, Icarus 142, 5, eqs. A1-A3), with
// eta = rho/rho0, mu = eta - 1, z = rho0/rho - 1, w = u/(u0 eta^2) + 1:
//   compressed   (eta >= 1, or u <= u_iv):  p_c = (a + b/w) rho u + A mu + B mu^2
//   expanded     (eta < 1 and u >= u_cv):   p_e = a rho u + [b rho u/w + A mu e^(-beta z)] e^(-alpha z^2)
//   intermediate (eta < 1, u_iv < u < u_cv): p = ((u - u_iv) p_e + (u_cv - u) p_c) / (u_cv - u_iv)
// Sound speed, isentropic, region by region: c^2 = dp/drho|_u + (p/rho^2) dp/du|_rho.
//
// Floors (documented options, both off at 0):
//  - rho_min_fraction: cold expanded material (the compressed formula used at eta < 1) below
//    eta = rho_min_fraction carries no pressure: p_c = 0 with zero derivatives (Melosh 1989
//    cuts the cold expanded branch; brittle-fracture tests set the limit to 0). The same p_c
//    enters the intermediate blend, so p stays continuous across u = u_iv.
//  - cs_min_fraction: c^2 >= cs_min_fraction A / rho0 (applied by MaterialEos).
// A negative u (round-off in a nearly cold, expanding particle) is taken as 0: w must stay >= 1.
#include <algorithm>
#include <cmath>

#include "eos/ideal_gas.hpp"

namespace isph::eos {

struct TillotsonParams {
  double rho0, A, B, a, b, alpha, beta, u0, u_iv, u_cv;
  double rho_min_fraction = 0.0;
};

// Pressure and its partial derivatives dp/drho|_u and dp/du|_rho.
struct PressureDerivs {
  double p, dp_drho, dp_du;
};

// Compressed branch (Tillotson 1962; Benz & Asphaug 1999, eq. A1).
inline PressureDerivs tillotson_compressed(double rho, double u, const TillotsonParams& t) noexcept {
  const double eta = rho / t.rho0, mu = eta - 1.0;
  if (eta < 1.0 && eta < t.rho_min_fraction) return {0.0, 0.0, 0.0};  // cold expanded floor
  const double wm1 = u / (t.u0 * eta * eta), w = wm1 + 1.0;
  const double p = (t.a + t.b / w) * rho * u + t.A * mu + t.B * mu * mu;
  // dw/drho = -2 (w - 1)/rho, dw/du = 1/(u0 eta^2)
  const double dp_drho = (t.a + t.b / w) * u + 2.0 * t.b * u * wm1 / (w * w) + (t.A + 2.0 * t.B * mu) / t.rho0;
  const double dp_du = (t.a + t.b / w) * rho - t.b * rho * u / (w * w) / (t.u0 * eta * eta);
  return {p, dp_drho, dp_du};
}

// Expanded branch (Benz & Asphaug 1999, eq. A2).
inline PressureDerivs tillotson_expanded(double rho, double u, const TillotsonParams& t) noexcept {
  const double eta = rho / t.rho0, mu = eta - 1.0, z = 1.0 / eta - 1.0;
  const double wm1 = u / (t.u0 * eta * eta), w = wm1 + 1.0;
  const double e1 = std::exp(-t.beta * z), e2 = std::exp(-t.alpha * z * z);
  const double T = t.b * rho * u / w + t.A * mu * e1;
  const double p = t.a * rho * u + T * e2;
  // dz/drho = -(z + 1)/rho
  const double dT_drho = t.b * u / w + 2.0 * t.b * u * wm1 / (w * w) + t.A * e1 / t.rho0 +
                         t.A * mu * e1 * t.beta * (z + 1.0) / rho;
  const double de2_drho = e2 * 2.0 * t.alpha * z * (z + 1.0) / rho;
  const double dp_drho = t.a * u + dT_drho * e2 + T * de2_drho;
  const double dp_du = t.a * rho + e2 * (t.b * rho / w - t.b * rho * u / (w * w) / (t.u0 * eta * eta));
  return {p, dp_drho, dp_du};
}

// The whole EOS with its region choice; derivatives of the blend by the product rule.
inline PressureDerivs tillotson_derivs(double rho, double u_in, const TillotsonParams& t) noexcept {
  const double u = std::max(u_in, 0.0);
  const double eta = rho / t.rho0;
  if (eta >= 1.0 || u <= t.u_iv) return tillotson_compressed(rho, u, t);
  if (u >= t.u_cv) return tillotson_expanded(rho, u, t);
  const PressureDerivs c = tillotson_compressed(rho, u, t), e = tillotson_expanded(rho, u, t);
  const double inv = 1.0 / (t.u_cv - t.u_iv), fe = (u - t.u_iv) * inv, fc = (t.u_cv - u) * inv;
  return {fe * e.p + fc * c.p, fe * e.dp_drho + fc * c.dp_drho,
          fe * e.dp_du + fc * c.dp_du + (e.p - c.p) * inv};
}

// Pressure and isentropic sound speed; c^2 < 0 (an unstable corner of the fit) is taken as 0.
inline PressureSound tillotson(double rho, double u, const TillotsonParams& t) noexcept {
  const PressureDerivs d = tillotson_derivs(rho, u, t);
  const double c2 = d.dp_drho + d.p / (rho * rho) * d.dp_du;
  return {d.p, std::sqrt(std::max(c2, 0.0))};
}

}  // namespace isph::eos
