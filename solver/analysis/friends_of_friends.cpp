#include "analysis/friends_of_friends.hpp"
#include "tree/buckets.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <memory>
#include <numeric>
#include <stdexcept>

#include "tree/octree.hpp"
#include "tree/periodicity.hpp"

namespace isph {

namespace {

// Union-find on integers shared by the threads (Anderson & Woll 1991, "Wait-free parallel
// algorithms for the union-find problem"): a root is linked below the smaller root by
// compare-and-swap, and find halves paths as it goes. The sets it ends with are the
// connected components whatever the order of the unions, so the labels are deterministic.
class ConcurrentUnionFind {
 public:
  explicit ConcurrentUnionFind(std::size_t n) : parent_(new std::atomic<std::uint32_t>[n]) {
    for (std::size_t i = 0; i < n; ++i) parent_[i].store(static_cast<std::uint32_t>(i), std::memory_order_relaxed);
  }

  std::uint32_t find(std::uint32_t a) const {
    for (;;) {
      const std::uint32_t p = parent_[a].load(std::memory_order_relaxed);
      if (p == a) return a;
      const std::uint32_t g = parent_[p].load(std::memory_order_relaxed);
      if (g != p) {
        std::uint32_t expected = p;  // halving: a skips to its grandparent (a failure is harmless)
        parent_[a].compare_exchange_weak(expected, g, std::memory_order_relaxed);
      }
      a = g;
    }
  }

  void unite(std::uint32_t a, std::uint32_t b) {
    for (;;) {
      a = find(a);
      b = find(b);
      if (a == b) return;
      if (a > b) std::swap(a, b);  // the larger root goes below the smaller one
      std::uint32_t expected = b;
      if (parent_[b].compare_exchange_weak(expected, a, std::memory_order_relaxed)) return;
    }
  }

 private:
  std::unique_ptr<std::atomic<std::uint32_t>[]> parent_;
};

// Nodes that share one tree walk, and nodes tested by their box before their particles;
// the neighbour search's sizes (tree/neighbours.cpp).
constexpr std::uint32_t kBucket = 64;
constexpr std::uint32_t kBlock = 32;

// Joins every pair of friends among the tree's particles (tree slots).
template <int D> void link_pairs(const Octree<D>& tree, double half_link, ConcurrentUnionFind& uf) {
  const auto& nodes = tree.nodes();
  if (nodes.empty()) return;
  std::vector<std::int32_t> buckets;
  collect_buckets<D>(nodes, kBucket, buckets);
  const Vec<D>* xs = tree.positions().data();
  const double* hs = tree.smoothing().data();
  const std::ptrdiff_t n_buckets = static_cast<std::ptrdiff_t>(buckets.size());

#pragma omp parallel
  {
    std::array<std::int32_t, Octree<D>::kMaxStack> stack;
    std::vector<std::int32_t> cand;
#pragma omp for schedule(dynamic, 8)
    for (std::ptrdiff_t bi = 0; bi < n_buckets; ++bi) {
      const TreeNode<D>& bucket = nodes[buckets[bi]];
      const Vec<D> bc = bucket.centre(), bh = bucket.half();
      cand.clear();
      int top = 0;
      stack[top++] = 0;
      while (top > 0) {
        const std::int32_t m = stack[--top];
        const TreeNode<D>& nd = nodes[m];
        // Pairs are tested from the particle earlier in the curve: a node wholly before the
        // bucket has none left for it.
        if (nd.end <= bucket.begin) continue;
        const double reach = half_link * (bucket.h_max + nd.h_max);
        if (box_distance2<D>(bc - nd.centre(), bh + nd.half()) >= reach * reach) continue;
        if (nd.leaf() || nd.end - nd.begin <= kBlock) cand.push_back(m);
        else
          for (int c = nd.n_children - 1; c >= 0; --c) stack[top++] = nd.first_child + c;
      }
      for (std::uint32_t k = bucket.begin; k < bucket.end; ++k) {
        const Vec<D> xi = xs[k];
        const double hi = hs[k];
        for (const std::int32_t m : cand) {
          const TreeNode<D>& nd = nodes[m];
          const std::uint32_t lo = std::max(nd.begin, k + 1);
          if (lo >= nd.end) continue;
          const double reach = half_link * (hi + nd.h_max);
          if (box_distance2<D>(xi - nd.centre(), nd.half()) >= reach * reach) continue;
          for (std::uint32_t kk = lo; kk < nd.end; ++kk) {
            const double r = half_link * (hi + hs[kk]);
            if ((xi - xs[kk]).squaredNorm() < r * r) uf.unite(k, kk);
          }
        }
      }
    }
  }
}

}  // namespace

template <int D>
std::vector<std::uint32_t> friends_of_friends(const std::vector<Vec<D>>& x, const std::vector<double>& h,
                                              const std::vector<std::uint8_t>& linkable, double linking) {
  const std::size_t n = x.size();
  if (h.size() != n || (!linkable.empty() && linkable.size() != n))
    throw std::invalid_argument("friends_of_friends: x, h and linkable differ in size");
  if (!(linking > 0.0)) throw std::invalid_argument("friends_of_friends: linking must be positive");
  if (n > std::size_t{0xffffffffu}) throw std::length_error("friends_of_friends: more than 2^32 particles");

  std::vector<std::uint32_t> label(n);
  std::iota(label.begin(), label.end(), std::uint32_t{0});
  // The tree holds the linkable particles only: the others are groups of one.
  std::vector<std::uint32_t> sub;
  std::vector<Vec<D>> xs;
  std::vector<double> hs;
  sub.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    if (linkable.empty() || linkable[i]) sub.push_back(static_cast<std::uint32_t>(i));
  if (sub.size() < 2) return label;
  xs.reserve(sub.size());
  hs.reserve(sub.size());
  for (const std::uint32_t i : sub) {
    xs.push_back(x[i]);
    hs.push_back(h[i]);
  }
  Octree<D> tree;
  tree.build(xs, hs);
  ConcurrentUnionFind uf(sub.size());
  link_pairs<D>(tree, 0.5 * linking, uf);

  // Canonical labels: the smallest particle index of each set.
  const std::vector<std::uint32_t>& index = tree.index();
  std::vector<std::uint32_t> first(sub.size(), 0xffffffffu);
  std::vector<std::uint32_t> root(sub.size());
  for (std::size_t k = 0; k < sub.size(); ++k) {
    root[k] = uf.find(static_cast<std::uint32_t>(k));
    first[root[k]] = std::min(first[root[k]], sub[index[k]]);
  }
  for (std::size_t k = 0; k < sub.size(); ++k) label[sub[index[k]]] = first[root[k]];
  return label;
}

template std::vector<std::uint32_t> friends_of_friends<1>(const std::vector<Vec<1>>&, const std::vector<double>&,
                                                          const std::vector<std::uint8_t>&, double);
template std::vector<std::uint32_t> friends_of_friends<2>(const std::vector<Vec<2>>&, const std::vector<double>&,
                                                          const std::vector<std::uint8_t>&, double);
template std::vector<std::uint32_t> friends_of_friends<3>(const std::vector<Vec<3>>&, const std::vector<double>&,
                                                          const std::vector<std::uint8_t>&, double);

}  // namespace isph
