#include "physics/gravity.hpp"
#include "tree/buckets.hpp"

#include <omp.h>

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/error.hpp"

namespace isph::physics {

namespace {

// Targets per tree walk: the largest nodes with at most kBucket particles. Larger buckets
// walk less but, judged by their worst-placed particle, open more nodes (bench_gravity).
constexpr std::uint32_t kBucket = 32;

// One thread's interaction lists, kept across calls: the nodes of a bucket's walk, and their
// data gathered into arrays (structure of arrays) for the loops the compiler vectorises.
struct WalkLists {
  std::vector<std::int32_t> cells, leaves, newton;
  // The accepted cells: centre of mass, mass and the quadrupole's six components.
  std::vector<double> cx, cy, cz, cm, q00, q01, q02, q11, q12, q22;
  // The particles of the opened leaves: first those whose every pair with the bucket is
  // unsoftened, then the others ("near", from n_far on), with their h and tree position.
  std::vector<double> px, py, pz, pm, near_h;
  std::vector<std::uint32_t> near_k, sel;
  std::size_t n_far = 0;
};

WalkLists& walk_lists() {
  static thread_local WalkLists wl;
  return wl;
}

// The accepted cells' moments into the arrays of wl (3-D).
template <int D>
void gather_cells(const std::vector<NodeMoments<D>>& mom, WalkLists& wl) {
  const std::size_t n = wl.cells.size();
  for (auto* v : {&wl.cx, &wl.cy, &wl.cz, &wl.cm, &wl.q00, &wl.q01, &wl.q02, &wl.q11, &wl.q12, &wl.q22}) v->resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    const NodeMoments<D>& mo = mom[wl.cells[c]];
    wl.cx[c] = mo.com[0];
    wl.cy[c] = mo.com[1];
    wl.cz[c] = mo.com[2];
    wl.cm[c] = mo.mass;
    wl.q00[c] = mo.quad(0, 0);
    wl.q01[c] = mo.quad(0, 1);
    wl.q02[c] = mo.quad(0, 2);
    wl.q11[c] = mo.quad(1, 1);
    wl.q12[c] = mo.quad(1, 2);
    wl.q22[c] = mo.quad(2, 2);
  }
}

// The particles of the opened leaves into the arrays of wl (3-D), in walk order: the
// unsoftened leaves' (wl.newton), then the others' (wl.leaves) with their h and position k.
template <int D>
void gather_leaves(const std::vector<TreeNode<D>>& nodes, const Vec<D>* xs, const double* ms, const double* hs,
                   WalkLists& wl) {
  wl.px.clear();
  wl.py.clear();
  wl.pz.clear();
  wl.pm.clear();
  wl.near_h.clear();
  wl.near_k.clear();
  auto add = [&](std::uint32_t kk) {
    wl.px.push_back(xs[kk][0]);
    wl.py.push_back(xs[kk][1]);
    wl.pz.push_back(xs[kk][2]);
    wl.pm.push_back(ms[kk]);
  };
  for (const std::int32_t l : wl.newton)
    for (std::uint32_t kk = nodes[l].begin; kk < nodes[l].end; ++kk) add(kk);
  wl.n_far = wl.px.size();
  for (const std::int32_t l : wl.leaves)
    for (std::uint32_t kk = nodes[l].begin; kk < nodes[l].end; ++kk) {
      add(kk);
      wl.near_h.push_back(hs[kk]);
      wl.near_k.push_back(kk);
    }
  wl.sel.resize(wl.near_k.size());
}

template <int D, class K>
void direct_range(const std::vector<Vec<D>>& x, const std::vector<double>& m, const std::vector<double>& h,
                  std::size_t i, Vec<D>& acc, double& pot) {
  const std::size_t n = x.size();
  const Vec<D> xi = x[i];
  const double hi = h[i];
  Vec<D> a = Vec<D>::Zero();
  double p = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    if (j == i) continue;
    const Vec<D> d = xi - x[j];
    const SoftGravity g = pair_gravity<K>(d.norm(), hi, h[j]);
    p -= m[j] * g.pot;
    a -= (m[j] * g.f_r) * d;
  }
  acc = a;
  pot = p;
}

}  // namespace

template <int D, class K>
void gravity_direct(const std::vector<Vec<D>>& x, const std::vector<double>& m, const std::vector<double>& h,
                    double G, std::vector<Vec<D>>& a, std::vector<double>& phi) {
  const std::size_t n = x.size();
  if (m.size() != n || h.size() != n) throw std::invalid_argument("gravity_direct: x, m and h differ in size");
  a.resize(n);
  phi.resize(n);
#pragma omp parallel for schedule(dynamic, 64)
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) {
    Vec<D> acc;
    double pot;
    direct_range<D, K>(x, m, h, static_cast<std::size_t>(i), acc, pot);
    a[i] = G * acc;
    phi[i] = G * pot;
  }
}

template <int D, class K>
void gravity_direct_at(const std::vector<Vec<D>>& x, const std::vector<double>& m, const std::vector<double>& h,
                       double G, const std::vector<std::size_t>& targets, std::vector<Vec<D>>& a,
                       std::vector<double>& phi) {
  const std::size_t n = x.size();
  if (m.size() != n || h.size() != n) throw std::invalid_argument("gravity_direct_at: x, m and h differ in size");
  for (const std::size_t t : targets)
    if (t >= n) throw std::out_of_range("gravity_direct_at: target beyond the particles");
  a.resize(targets.size());
  phi.resize(targets.size());
#pragma omp parallel for schedule(dynamic, 4)
  for (std::int64_t t = 0; t < static_cast<std::int64_t>(targets.size()); ++t) {
    Vec<D> acc;
    double pot;
    direct_range<D, K>(x, m, h, targets[t], acc, pot);
    a[t] = G * acc;
    phi[t] = G * pot;
  }
}

template <int D, class K>
void gravity_tree(const Octree<D>& tree, const GravityMoments<D>& moments, double G, std::vector<Vec<D>>& a,
                  std::vector<double>& phi, Rows rows) {
  const std::size_t n = tree.size();
  const auto& nodes = tree.nodes();
  const auto& mom = moments.nodes();
  if (mom.size() != nodes.size() || moments.mass_sorted().size() != n)
    throw std::invalid_argument("gravity_tree: the moments were not computed on this tree");
  a.resize(n);
  phi.resize(n);
  std::vector<std::int32_t> buckets;
  collect_buckets<D>(nodes, kBucket, buckets);
  const Vec<D>* xs = tree.positions().data();
  const double* hs = tree.smoothing().data();
  const double* ms = moments.mass_sorted().data();
  const std::uint32_t* index = tree.index().data();
  const std::int64_t n_buckets = static_cast<std::int64_t>(buckets.size());
  constexpr double support = K::support;

#pragma omp parallel
  {
    WalkLists& wl = walk_lists();
    std::array<std::int32_t, Octree<D>::kMaxStack> stack;
#pragma omp for schedule(dynamic, 4)
    for (std::int64_t bi = 0; bi < n_buckets; ++bi) {
      const TreeNode<D>& bucket = nodes[buckets[bi]];
      const Vec<D> bc = bucket.centre(), bh = bucket.half();
      bool any = false;  // a row in the bucket (all of them without individual steps)
      for (std::uint32_t k = bucket.begin; k < bucket.end && !any; ++k) any = rows.contains(index[k]);
      if (!any) continue;

      // The interaction lists of the bucket, in depth-first order.
      wl.cells.clear();
      wl.leaves.clear();
      wl.newton.clear();
      int top = 0;
      stack[top++] = 0;
      while (top > 0) {
        const std::int32_t m = stack[--top];
        const TreeNode<D>& nd = nodes[m];
        const NodeMoments<D>& mo = mom[m];
        if (mo.mass == 0.0) continue;
        const bool disjoint = nd.end <= bucket.begin || nd.begin >= bucket.end;
        if (disjoint) {
          const double reach = support * std::max(bucket.h_max, nd.h_max);
          const bool far = box_distance2<D>(Vec<D>(mo.com - bc), bh) > mo.r_open * mo.r_open;
          const bool unsoftened = box_distance2<D>(Vec<D>(nd.centre() - bc), Vec<D>(bh + nd.half())) >= reach * reach;
          if (far && unsoftened) {
            wl.cells.push_back(m);
            continue;
          }
          if (unsoftened && nd.leaf()) {  // near, but no pair within a kernel support
            wl.newton.push_back(m);
            continue;
          }
        }
        if (nd.leaf()) wl.leaves.push_back(m);
        else
          for (int c = nd.n_children - 1; c >= 0; --c) stack[top++] = nd.first_child + c;
      }

      gather_cells(mom, wl);
      gather_leaves(nodes, xs, ms, hs, wl);
      const std::size_t nc = wl.cells.size(), np = wl.px.size();
      const double *cx = wl.cx.data(), *cy = wl.cy.data(), *cz = wl.cz.data(), *cm = wl.cm.data();
      const double *q00 = wl.q00.data(), *q01 = wl.q01.data(), *q02 = wl.q02.data();
      const double *q11 = wl.q11.data(), *q12 = wl.q12.data(), *q22 = wl.q22.data();
      const double *px = wl.px.data(), *py = wl.py.data(), *pz = wl.pz.data(), *pm = wl.pm.data();

      for (std::uint32_t k = bucket.begin; k < bucket.end; ++k) {
        if (!rows.contains(index[k])) continue;
        const Vec<D> xi = xs[k];
        const double hi = hs[k];
        const double x0 = xi[0], x1 = xi[1], x2 = xi[2];
        // The multipoles: a node of mass M and traceless quadrupole Q = sum m (3 s s^T - |s|^2 I)
        // seen from d = x - com (G = 1) has phi = -M/r - (d.Q.d)/(2 r^5) and
        // a = -grad phi = -M d/r^3 + Q d/r^5 - 5/2 (d.Q.d) d/r^7 (Hernquist 1987, ApJS 64,
        // 715, §2); the lanes sum in their own order.
        double a0 = 0.0, a1 = 0.0, a2 = 0.0, pc = 0.0;
#pragma omp simd reduction(+ : a0, a1, a2, pc)
        for (std::size_t c = 0; c < nc; ++c) {
          const double d0 = x0 - cx[c], d1 = x1 - cy[c], d2 = x2 - cz[c];
          const double r2 = d0 * d0 + d1 * d1 + d2 * d2;
          const double ir2 = 1.0 / r2, ir = std::sqrt(ir2);
          const double ir3 = ir * ir2, ir5 = ir3 * ir2;
          const double Qd0 = q00[c] * d0 + q01[c] * d1 + q02[c] * d2;
          const double Qd1 = q01[c] * d0 + q11[c] * d1 + q12[c] * d2;
          const double Qd2 = q02[c] * d0 + q12[c] * d1 + q22[c] * d2;
          const double dQd = d0 * Qd0 + d1 * Qd1 + d2 * Qd2;
          pc -= cm[c] * ir + 0.5 * dQd * ir5;
          const double rad = cm[c] * ir3 + 2.5 * dQd * ir5 * ir2;
          a0 += ir5 * Qd0 - rad * d0;
          a1 += ir5 * Qd1 - rad * d1;
          a2 += ir5 * Qd2 - rad * d2;
        }
        // Every leaf particle by Newton's law (r = 0, the particle itself, adds nothing) ...
        double b0 = 0.0, b1 = 0.0, b2 = 0.0, pn = 0.0;
#pragma omp simd reduction(+ : b0, b1, b2, pn)
        for (std::size_t j = 0; j < np; ++j) {
          const double d0 = x0 - px[j], d1 = x1 - py[j], d2 = x2 - pz[j];
          const double r2 = d0 * d0 + d1 * d1 + d2 * d2;
          // 1/r^2, or 0 for r = 0, in arithmetic alone (a select here stops the vectoriser).
          const double w = static_cast<double>(r2 > 0.0);
          const double ir2 = w / (r2 + (1.0 - w)), ir = std::sqrt(ir2);
          const double mir = pm[j] * ir, f = mir * ir2;
          pn -= mir;
          b0 -= f * d0;
          b1 -= f * d1;
          b2 -= f * d2;
        }
        // ... and the pairs within a kernel support (the near leaves' few: most of their
        // particles lie beyond it) corrected to the softened law, pair_gravity - Newton.
        std::size_t n_sel = 0;
        for (std::size_t j = wl.n_far; j < np; ++j) {
          const double d0 = x0 - px[j], d1 = x1 - py[j], d2 = x2 - pz[j];
          const double reach = support * std::max(hi, wl.near_h[j - wl.n_far]);
          wl.sel[n_sel] = static_cast<std::uint32_t>(j);
          n_sel += (d0 * d0 + d1 * d1 + d2 * d2 < reach * reach) & (wl.near_k[j - wl.n_far] != k);
        }
        Vec<D> soft = Vec<D>::Zero();
        double ps = 0.0;
        for (std::size_t t = 0; t < n_sel; ++t) {
          const std::size_t j = wl.sel[t];
          const Vec<D> d(x0 - px[j], x1 - py[j], x2 - pz[j]);
          const double r = d.norm();
          const SoftGravity g = pair_gravity<K>(r, hi, wl.near_h[j - wl.n_far]);
          const SoftGravity nw = r > 0.0 ? detail::newtonian(r) : SoftGravity{};
          ps -= pm[j] * (g.pot - nw.pot);
          soft -= (pm[j] * (g.f_r - nw.f_r)) * d;
        }
        const Vec<D> acc = Vec<D>(a0 + b0, a1 + b1, a2 + b2) + soft;
        const double pot = pc + pn + ps;
        a[index[k]] = G * acc;
        phi[index[k]] = G * pot;
      }
    }
  }
}

template <int D, class K>
void adaptive_softening_correction(const ParticleSet<D>& ps, const NeighbourList& nl, double G, double h_min,
                                   double h_max, std::vector<double>& z, std::vector<Vec<D>>& a) {
  const std::int64_t n = static_cast<std::int64_t>(ps.n);
  z.resize(ps.n);
  const auto* x = ps.x.data();
  const double* m = ps.m.data();
  const double* h = ps.h.data();
#pragma omp parallel for schedule(dynamic, 256)
  for (std::int64_t i = 0; i < n; ++i) {
    const double hi = h[i];
    if ((h_min > 0.0 && hi <= h_min) || (h_max > 0.0 && hi >= h_max)) {
      z[i] = 0.0;
      continue;
    }
    double s = 0.0;  // sum_j m_j dPhi_ij/dh_i
    for (std::uint64_t k = nl.begin(i); k < nl.end(i); ++k) {
      const std::uint32_t j = nl.index[k];
      s += m[j] * kernel_gravity_dh<K>((x[i] - x[j]).norm(), hi);
    }
    // Z_i = -(h_i / (3 rho_i)) dW/dh_i with dW/dh_i = -(G/2) m_i s.
    z[i] = G * m[i] * hi * s / (6.0 * ps.rho[i]);
  }
  // z above for every particle (a neighbour's z enters the pair), the force for the rows.
  const Rows rows = nl.rows(ps.n);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::int64_t r = 0; r < rows.count; ++r) {
    const std::int64_t i = static_cast<std::int64_t>(rows[r]);
    const Vec<D> xi = x[i];
    const double hi = h[i], zi = z[i], mi = m[i];
    Vec<D> f = Vec<D>::Zero();
    for (std::uint64_t k = nl.begin(i); k < nl.end(i); ++k) {
      const std::uint32_t j = nl.index[k];
      const Vec<D> dx = xi - x[j];
      const double r = dx.norm();
      // The force pass's mean kernel gradient, so that the work matches its drho/dt.
      const double dw = 0.5 * (K::template dWdr<D>(r, hi) + K::template dWdr<D>(r, h[j]));
      const Vec<D> gW = (r > 0.0 ? dw / r : 0.0) * dx;
      f -= (zi * m[j] + z[j] * mi) * gW;
    }
    a[i] += f / mi;
  }
}

template <int D>
GravityPass<D>::GravityPass(const GravityParams& params, const Periodicity<D>& per)
    : G_(params.G),
      theta_(params.theta),
      adaptive_(params.adaptive_h),
      add_to_dv_(params.add_to_dv),
      h_min_(params.h_min),
      h_max_(params.h_max) {
  if constexpr (D != 3) {
    (void)per;
    throw InputError("physics.gravity: self-gravity needs dimensions: 3 (this scene has " + std::to_string(D) + ")");
  } else {
    if (per.any())
      throw InputError("physics.gravity: gravity in a periodic domain needs Ewald summation, which is not implemented");
    const bool direct = params.method == GravityMethod::direct;
    eval_ = dispatch_kernel(params.kernel, [direct](auto k) -> Eval {
      using Kern = decltype(k);
      return direct ? &GravityPass::eval_direct<Kern> : &GravityPass::eval_tree<Kern>;
    });
  }
}

template <int D>
template <class K>
void GravityPass<D>::eval_direct(GravityPass& g, ParticleSet<D>& ps, const Octree<D>&, const NeighbourList& nl) {
  gravity_direct<D, K>(ps.x, ps.m, ps.h, g.G_, ps.a_grav, ps.phi);
  g.correct<K>(ps, nl);
}

template <int D>
template <class K>
void GravityPass<D>::eval_tree(GravityPass& g, ParticleSet<D>& ps, const Octree<D>& tree, const NeighbourList& nl) {
  if (tree.size() != ps.n) throw std::logic_error("gravity: the tree was not built over these particles");
  g.moments_.compute(tree, ps.m, g.theta_);
  gravity_tree<D, K>(tree, g.moments_, g.G_, ps.a_grav, ps.phi, nl.rows(ps.n));
  g.correct<K>(ps, nl);
}

template <int D>
template <class K>
void GravityPass<D>::correct(ParticleSet<D>& ps, const NeighbourList& nl) {
  if (adaptive_) adaptive_softening_correction<D, K>(ps, nl, G_, h_min_, h_max_, z_, ps.a_grav);
}

template <int D>
void GravityPass<D>::operator()(ParticleSet<D>& ps, const Octree<D>& tree, const NeighbourList& nl) {
  eval_(*this, ps, tree, nl);
  if (!add_to_dv_) return;
  const Rows rows = nl.rows(ps.n);
#pragma omp parallel for schedule(static)
  for (std::int64_t r = 0; r < rows.count; ++r) ps.dv[rows[r]] += ps.a_grav[rows[r]];
}

#define ISPH_GRAVITY_KERNEL(K)                                                                                    \
  template void gravity_direct<3, K>(const std::vector<Vec<3>>&, const std::vector<double>&,                      \
                                     const std::vector<double>&, double, std::vector<Vec<3>>&,                   \
                                     std::vector<double>&);                                                       \
  template void gravity_direct_at<3, K>(const std::vector<Vec<3>>&, const std::vector<double>&,                   \
                                        const std::vector<double>&, double, const std::vector<std::size_t>&,      \
                                        std::vector<Vec<3>>&, std::vector<double>&);                              \
  template void gravity_tree<3, K>(const Octree<3>&, const GravityMoments<3>&, double, std::vector<Vec<3>>&,      \
                                   std::vector<double>&, Rows);                                                       \
  template void adaptive_softening_correction<3, K>(const ParticleSet<3>&, const NeighbourList&, double, double,  \
                                                    double, std::vector<double>&, std::vector<Vec<3>>&);
ISPH_GRAVITY_KERNEL(CubicSpline)
ISPH_GRAVITY_KERNEL(WendlandC2)
ISPH_GRAVITY_KERNEL(WendlandC4)
ISPH_GRAVITY_KERNEL(WendlandC6)
#undef ISPH_GRAVITY_KERNEL

template class GravityPass<1>;
template class GravityPass<2>;
template class GravityPass<3>;

}  // namespace isph::physics
