#pragma once
// Self-gravity: Newton's law between particles whose mass is spread by the SPH kernel, so
// close pairs stay finite (Price & Monaghan 2007, MNRAS 374, 1347, §2 and appendix A: the
// potential of a kernel-smoothed mass). Two evaluations of the same sums:
//   direct      every pair, O(N^2): the reference;
//   barnes_hut  the shared octree: a node far enough away acts as its monopole and quadrupole
//               about its centre of mass (Barnes & Hut 1986, Nature 324, 446).
// Convention: phi_i = -G sum_{j != i} m_j Phi(r_ij), a_i = -grad_i phi_i, so the potential
// energy is W = 1/2 sum_i m_i phi_i (no self-energy term). Pair terms are symmetric in i and
// j (the softened kernels averaged over h_i and h_j), so direct pair forces are exactly
// antisymmetric to round-off. With adaptive h the softening changes as h follows the
// density; the correction force of Price & Monaghan (2007, §2.3, their "zeta" terms) puts the
// work of that change back, adapted here to h = eta (m/rho)^(1/3) with drho/dt the continuity
// sum of the force pass (see adaptive_softening_correction).
// Three dimensions only; gravity in a periodic domain (Ewald sums) is not implemented.
#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

#include "kernels/kernel.hpp"
#include "particles/particle_set.hpp"
#include "physics/options.hpp"
#include "tree/neighbours.hpp"
#include "tree/gravity_moments.hpp"
#include "tree/octree.hpp"
#include "tree/periodicity.hpp"

namespace isph::physics {

// Gravity of a unit mass smoothed by a kernel, G = 1, at distance r: potential -pot and
// acceleration -f_r (x - x_source). Beyond the support pot = 1/r and f_r = 1/r^3 exactly.
struct SoftGravity {
  double pot = 0.0;
  double f_r = 0.0;
};

namespace detail {

inline SoftGravity newtonian(double r) noexcept {
  const double ir = 1.0 / r;
  return {ir, ir * ir * ir};
}

// Horner's rule for c[0] + c[1] x + ... .
template <std::size_t N> inline double poly(const double (&c)[N], double x) noexcept {
  double s = c[N - 1];
  for (std::size_t k = N - 1; k-- > 0;) s = s * x + c[k];
  return s;
}

}  // namespace detail

// The 3-D kernel's enclosed mass M(r) and potential, M(r) = 4 pi int_0^r W s^2 ds and
// Phi(r) = int_r^inf M(s)/s^2 ds, integrated exactly for each kernel: f_r = M(r)/r^3.
// Cubic spline in q = r/h (Price & Monaghan 2007, appendix A; Hernquist & Katz 1989, ApJS
// 70, 419, appendix); Wendland kernels in u = r/(2h) (the same integrals of Dehnen & Aly 2012's
// normalised forms, derived with a computer algebra system; tests check all four against
// quadrature of the kernel and -dPhi/dr = r f_r).
template <class K> inline SoftGravity kernel_gravity(double r, double h) noexcept {
  if (r >= 2.0 * h) return detail::newtonian(r);
  if constexpr (std::is_same_v<K, CubicSpline>) {
    const double ih = 1.0 / h, q = r * ih, ih3 = ih * ih * ih;
    if (q < 1.0) {
      static constexpr double f[] = {4.0 / 3.0, 0.0, -6.0 / 5.0, 0.5};
      static constexpr double p[] = {7.0 / 5.0, 0.0, -2.0 / 3.0, 0.0, 3.0 / 10.0, -1.0 / 10.0};
      return {ih * detail::poly(p, q), ih3 * detail::poly(f, q)};
    }
    static constexpr double f[] = {8.0 / 3.0, -3.0, 6.0 / 5.0, -1.0 / 6.0};
    static constexpr double p[] = {8.0 / 5.0, 0.0, -4.0 / 3.0, 1.0, -3.0 / 10.0, 1.0 / 30.0};
    const double iq = 1.0 / q;
    return {ih * (detail::poly(p, q) - iq / 15.0), ih3 * (detail::poly(f, q) - iq * iq * iq / 15.0)};
  } else {
    const double iH = 0.5 / h, u = r * iH, iH3 = iH * iH * iH;
    if constexpr (std::is_same_v<K, WendlandC2>) {
      static constexpr double f[] = {14.0, 0.0, -84.0, 140.0, -90.0, 21.0};
      static constexpr double p[] = {3.0, 0.0, -7.0, 0.0, 21.0, -28.0, 15.0, -3.0};
      return {iH * detail::poly(p, u), iH3 * detail::poly(f, u)};
    } else if constexpr (std::is_same_v<K, WendlandC4>) {
      static constexpr double f[] = {165.0 / 8.0, 0.0, -231.0 / 2.0, 0.0, 2475.0 / 4.0, -1155.0, 1925.0 / 2.0,
                                     -396.0, 525.0 / 8.0};
      static constexpr double p[] = {55.0 / 16.0, 0.0, -165.0 / 16.0, 0.0,    231.0 / 8.0,   0.0,
                                     -825.0 / 8.0, 165.0, -1925.0 / 16.0, 44.0, -105.0 / 16.0};
      return {iH * detail::poly(p, u), iH3 * detail::poly(f, u)};
    } else {
      static_assert(std::is_same_v<K, WendlandC6>, "kernel_gravity: no softened potential for this kernel");
      static constexpr double f[] = {455.0 / 16.0, 0.0,    -3003.0 / 16.0, 0.0,    6435.0 / 8.0,     0.0,
                                     -35035.0 / 8.0, 9009.0, -143325.0 / 16.0, 5005.0, -24255.0 / 16.0, 195.0};
      static constexpr double p[] = {245.0 / 64.0, 0.0,     -455.0 / 32.0, 0.0,    3003.0 / 64.0,
                                     0.0,          -2145.0 / 16.0, 0.0,   35035.0 / 64.0, -1001.0,
                                     28665.0 / 32.0, -455.0, 8085.0 / 64.0, -15.0};
      return {iH * detail::poly(p, u), iH3 * detail::poly(f, u)};
    }
  }
}

// dPhi/dh of a unit mass at distance r: with Phi = P(r/h)/h and -dPhi/dr = r f_r,
// dPhi/dh = -(pot - r^2 f_r)/h, zero beyond the support (for every kernel here).
template <class K> inline double kernel_gravity_dh(double r, double h) noexcept {
  if (r >= 2.0 * h) return 0.0;
  const SoftGravity g = kernel_gravity<K>(r, h);
  return -(g.pot - r * r * g.f_r) / h;
}

// A pair with smoothing lengths hi and hj: the mean of the two softened interactions
// (symmetric in i and j, so the pair force is antisymmetric); Newton beyond both supports.
template <class K> inline SoftGravity pair_gravity(double r, double hi, double hj) noexcept {
  if (r >= 2.0 * std::max(hi, hj)) return detail::newtonian(r);
  const SoftGravity a = kernel_gravity<K>(r, hi), b = kernel_gravity<K>(r, hj);
  return {0.5 * (a.pot + b.pot), 0.5 * (a.f_r + b.f_r)};
}

// Direct summation, O(N^2): a[i] and phi[i] for every particle (j in ascending order).
template <int D, class K>
void gravity_direct(const std::vector<Vec<D>>& x, const std::vector<double>& m, const std::vector<double>& h,
                    double G, std::vector<Vec<D>>& a, std::vector<double>& phi);

// Direct summation at the listed particles only: a[t], phi[t] for targets[t] (error checks
// of the tree at large N).
template <int D, class K>
void gravity_direct_at(const std::vector<Vec<D>>& x, const std::vector<double>& m, const std::vector<double>& h,
                       double G, const std::vector<std::size_t>& targets, std::vector<Vec<D>>& a,
                       std::vector<double>& phi);

// Barnes-Hut on a built tree with its moments (GravityMoments::compute with the same tree):
// a[i], phi[i] in particle order. Targets are walked in buckets (the largest nodes of at most
// 32 particles): a node becomes a multipole for the whole bucket when the bucket's box is
// farther than its opening radius from its centre of mass and no pair between bucket and node
// is within a kernel support (so the multipole sees only unsoftened pairs); otherwise its
// leaves are summed pair by pair. The cells and the leaves' particles are gathered into
// arrays per bucket: each target sums the multipoles, then Newton's law over every leaf
// particle (vectorised loops), then corrects the pairs within a kernel support to the
// softened law (pair_gravity minus Newton). Every particle's sum is gathered by one thread
// in the fixed walk order: bitwise the same for any thread count. Only the particles
// in `rows` are summed (individual time steps: the active ones; a bucket without one is not
// walked); the others keep their a and phi.
template <int D, class K>
void gravity_tree(const Octree<D>& tree, const GravityMoments<D>& moments, double G, std::vector<Vec<D>>& a,
                  std::vector<double>& phi, Rows rows = {});

// The correction for adaptive softening (Price & Monaghan 2007, §2.3), for h_i = eta
// (m_i/rho_i)^(1/3) and drho_i/dt = sum_j m_j v_ij . g_ij with g_ij the mean kernel gradient
// (the force pass's continuity sum). W = 1/2 sum m phi changes with h at the rate
// sum_i Z_i drho_i/dt, Z_i = -(h_i/(3 rho_i)) dW/dh_i, dW/dh_i = -(G/2) m_i sum_j m_j dPhi_ij/dh_i;
// the pair force m_i a_i = -sum_j (Z_i m_j + Z_j m_i) g_ij does the opposite work and is
// antisymmetric, so energy and momentum are conserved in continuous time. Particles whose h
// sits at h_min or h_max (> 0) have Z = 0. Adds to a (acceleration) of the rows nl names and
// uses z as scratch; Z is summed for every particle, so every list must be complete.
template <int D, class K>
void adaptive_softening_correction(const ParticleSet<D>& ps, const NeighbourList& nl, double G, double h_min,
                                   double h_max, std::vector<double>& z, std::vector<Vec<D>>& a);

// The "gravity" pass: fills a_grav (with the adaptive-softening correction when h is
// adaptive) and phi, and adds a_grav to dv. Resolves method and kernel once; throws
// InputError for fewer than three dimensions or a periodic domain.
// What the gravity pass needs of the scene (its `gravity:`, physics.gravity and sph blocks).
struct GravityParams {
  double theta = 0.5;            // Barnes-Hut opening angle
  double G = 6.674e-11;
  GravityMethod method = GravityMethod::barnes_hut;
  KernelType kernel = KernelType::cubic_spline;  // the softening kernel (the run's kernel)
  bool adaptive_h = true;        // with it, the adaptive-softening correction
  double h_min = 0.0, h_max = 0.0;
  bool add_to_dv = true;         // false: a_grav only (multiple time stepping kicks with it)
};

template <int D> class GravityPass {
 public:
  GravityPass(const GravityParams& params, const Periodicity<D>& per);
  // tree and nl: built over ps.x and ps.h (the neighbour pass of the same evaluation).
  void operator()(ParticleSet<D>& ps, const Octree<D>& tree, const NeighbourList& nl);

 private:
  using Eval = void (*)(GravityPass&, ParticleSet<D>&, const Octree<D>&, const NeighbourList&);
  template <class K>
  static void eval_direct(GravityPass& g, ParticleSet<D>& ps, const Octree<D>& tree, const NeighbourList& nl);
  template <class K>
  static void eval_tree(GravityPass& g, ParticleSet<D>& ps, const Octree<D>& tree, const NeighbourList& nl);
  template <class K> void correct(ParticleSet<D>& ps, const NeighbourList& nl);

  double G_ = 0.0, theta_ = 0.5;
  bool adaptive_ = false, add_to_dv_ = true;
  double h_min_ = 0.0, h_max_ = 0.0;
  Eval eval_ = nullptr;
  GravityMoments<D> moments_;
  std::vector<double> z_;
};

extern template class GravityPass<1>;
extern template class GravityPass<2>;
extern template class GravityPass<3>;

}  // namespace isph::physics
