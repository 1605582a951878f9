#include "tree/neighbours.hpp"
#include "tree/buckets.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>

namespace isph {

namespace {

// A growable array without value-initialisation: the pair loop writes every candidate and
// advances only over accepted ones (branch-free), so it needs writable slack past the end.
class IndexBuffer {
 public:
  std::size_t size() const noexcept { return size_; }
  std::uint32_t* data() noexcept { return data_.get(); }
  const std::uint32_t* data() const noexcept { return data_.get(); }
  void clear() noexcept { size_ = 0; }
  void set_size(std::size_t n) noexcept { size_ = n; }
  // Room for `extra` more entries past size().
  void reserve_more(std::size_t extra) {
    if (size_ + extra <= cap_) return;
    const std::size_t cap = std::max(2 * cap_, size_ + extra + 1024);
    std::unique_ptr<std::uint32_t[]> d(new std::uint32_t[cap]);
    if (size_) std::memcpy(d.get(), data_.get(), size_ * sizeof(std::uint32_t));
    data_ = std::move(d);
    cap_ = cap;
  }

 private:
  std::unique_ptr<std::uint32_t[]> data_;
  std::size_t size_ = 0, cap_ = 0;
};

// The boxes of a bucket's candidate blocks as arrays (centre and half-width per axis, the
// largest h), and which of them a particle keeps: a particle tests them all in one tight
// loop over the arrays, then visits the kept ones (rather than a branch on each node's box
// between the pair loops).
struct BlockBoxes {
  std::vector<double> c[3], half[3], h_max;
  std::vector<double> keep;  // > 0: kept (reach^2 - distance^2)
};

// One thread's buffers: a bucket's lists back to back, and whose they are. Kept across calls
// (thread_local), so a search in a time-step loop reallocates nothing.
struct ThreadLists {
  IndexBuffer idx;
  std::vector<std::uint32_t> who;
  std::vector<std::int32_t> cand;
  BlockBoxes boxes;
};

// The placed search's buffers: one bucket's lists at a time (a few hundred kB).
ThreadLists& bucket_lists() {
  static thread_local ThreadLists tl;
  return tl;
}

// Granularity, independent of the tree's leaf size. A bucket (the particles that share one
// tree walk) is the largest node with at most kBucket particles; a block (the unit a
// particle tests by its box before testing its particles) the largest node with at most
// kBlock. Tuned on a 3-D perturbed lattice with 58 neighbours: the box tests of many small
// blocks cost more (in mispredicted branches) than the pair tests they save.
constexpr std::uint32_t kBucket = 64;
constexpr std::uint32_t kBlock = 32;

// The tree's buckets, one bucket's walk and its particles' lists: what the placed search's
// first pass and its second (when the lists outgrow the room) share.
template <int D, bool Periodic>
class BucketSearch {
 public:
  BucketSearch(const Octree<D>& tree, double support, const Periodicity<D>& per)
      : nodes_(tree.nodes()),
        xs_(tree.positions().data()),
        hs_(tree.smoothing().data()),
        index_(tree.index().data()),
        support_(support),
        s2_(support * support),
        per_(per) {
    // Slightly under half the period on periodic axes (the margin absorbs the rounding of
    // box centres), infinite on open ones.
    for (int a = 0; a < D; ++a)
      half_period_[a] =
          per.inv_length[a] != 0.0 ? 0.49 * per.length[a] : std::numeric_limits<double>::infinity();
    collect_buckets<D>(nodes_, kBucket, buckets_);
  }

  std::ptrdiff_t n_buckets() const { return static_cast<std::ptrdiff_t>(buckets_.size()); }
  std::int32_t bucket_node(std::ptrdiff_t b) const { return buckets_[b]; }
  const TreeNode<D>& node(std::int32_t m) const { return nodes_[m]; }

  // The lists of every particle of a bucket, appended to buf (cand: scratch for its
  // blocks); f(i, s0, cnt) for each, with its particle index, where its list starts in buf
  // and its length.
  template <class F>
  void bucket_lists(const TreeNode<D>& bucket, std::vector<std::int32_t>& cand, BlockBoxes& boxes, IndexBuffer& buf,
                    F&& f) const {
    const std::size_t n_cand = blocks(bucket, cand);
    if constexpr (!Periodic) gather_boxes(cand, boxes);
    for (std::uint32_t k = bucket.begin; k < bucket.end; ++k) {
      buf.reserve_more(n_cand);
      const std::size_t s0 = buf.size();
      std::size_t cnt;
      if constexpr (Periodic) cnt = list_periodic(k, cand, buf.data() + s0);
      else cnt = list_open(k, cand, boxes, buf.data() + s0);
      buf.set_size(s0 + cnt);
      f(index_[k], s0, cnt);
    }
  }

  // The blocks that can hold a neighbour of some particle of the bucket, into cand; returns
  // the particles they hold (room enough for any one list).
  std::size_t blocks(const TreeNode<D>& bucket, std::vector<std::int32_t>& cand) const {
    const Vec<D> bc = bucket.centre(), bh = bucket.half();
    std::array<std::int32_t, Octree<D>::kMaxStack> stack;
    cand.clear();
    std::size_t n_cand = 0;
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const std::int32_t m = stack[--top];
      const TreeNode<D>& nd = nodes_[m];
      Vec<D> dc = bc - nd.centre();
      if constexpr (Periodic) dc = per_.wrap(dc);
      const double reach = std::max(bucket.h_max, nd.h_max);
      if (box_distance2<D>(dc, bh + nd.half()) >= s2_ * reach * reach) continue;
      if (nd.leaf() || nd.end - nd.begin <= kBlock) {
        cand.push_back(m);
        n_cand += nd.end - nd.begin;
      } else {
        for (int c = nd.n_children - 1; c >= 0; --c) stack[top++] = nd.first_child + c;
      }
    }
    return n_cand;
  }

  // The candidate blocks' boxes into the arrays of boxes.
  void gather_boxes(const std::vector<std::int32_t>& cand, BlockBoxes& boxes) const {
    const std::size_t nb = cand.size();
    for (int a = 0; a < D; ++a) {
      boxes.c[a].resize(nb);
      boxes.half[a].resize(nb);
    }
    boxes.h_max.resize(nb);
    boxes.keep.resize(nb);
    for (std::size_t b = 0; b < nb; ++b) {
      const TreeNode<D>& nd = nodes_[cand[b]];
      const Vec<D> c = nd.centre(), hf = nd.half();
      for (int a = 0; a < D; ++a) {
        boxes.c[a][b] = c[a];
        boxes.half[a][b] = hf[a];
      }
      boxes.h_max[b] = nd.h_max;
    }
  }

  // The list without periodic axes: the blocks whose box is within reach (box_distance2, over
  // the arrays of boxes), then block_pairs; ascending; returns its length.
  std::size_t list_open(std::uint32_t k, const std::vector<std::int32_t>& cand, BlockBoxes& boxes,
                        std::uint32_t* dst) const {
    const Vec<D> xi = xs_[k];
    const double hi = hs_[k];
    const std::size_t nb = cand.size();
    constexpr int a1 = D > 1 ? 1 : 0, a2 = D > 2 ? 2 : 0;  // axes past D: read, then masked
    const double *c0 = boxes.c[0].data(), *c1 = boxes.c[a1].data(), *c2 = boxes.c[a2].data();
    const double *f0 = boxes.half[0].data(), *f1 = boxes.half[a1].data(), *f2 = boxes.half[a2].data();
    const double x0 = xi[0], x1 = xi[a1], x2 = xi[a2];
    const double* hm = boxes.h_max.data();
    double* keep = boxes.keep.data();
    const double s2 = s2_;
    // The selects need -fno-trapping-math (CMakeLists.txt) to vectorise.
#pragma omp simd
    for (std::size_t b = 0; b < nb; ++b) {
      const double e0 = std::abs(x0 - c0[b]) - f0[b], e1 = std::abs(x1 - c1[b]) - f1[b];
      const double e2 = std::abs(x2 - c2[b]) - f2[b];
      const double g0 = e0 > 0.0 ? e0 : 0.0, g1 = D >= 2 && e1 > 0.0 ? e1 : 0.0, g2 = D >= 3 && e2 > 0.0 ? e2 : 0.0;
      const double hb = hm[b], reach = hi > hb ? hi : hb;
      keep[b] = s2 * reach * reach - (g0 * g0 + g1 * g1 + g2 * g2);
    }
    std::size_t cnt = 0;
    for (std::size_t b = 0; b < nb; ++b)
      if (keep[b] > 0.0) cnt = block_pairs(k, nodes_[cand[b]], Vec<D>::Zero(), dst, cnt);
    if (!std::is_sorted(dst, dst + cnt)) std::sort(dst, dst + cnt);
    return cnt;
  }

  // The particles of block nd within the support of the particle at tree position k, their
  // separations taken as (x_k - x_j) - shift, appended to dst from cnt (every candidate is
  // written, the slot advances only over accepted ones); returns the new count.
  std::size_t block_pairs(std::uint32_t k, const TreeNode<D>& nd, const Vec<D>& shift, std::uint32_t* dst,
                          std::size_t cnt) const {
    const Vec<D> xi = xs_[k];
    const double hi = hs_[k];
    for (std::uint32_t kk = nd.begin; kk < nd.end; ++kk) {
      const Vec<D> dx = (xi - xs_[kk]) - shift;
      const double rj = std::max(hi, hs_[kk]);
      dst[cnt] = index_[kk];
      cnt += (dx.squaredNorm() < s2_ * rj * rj) & (kk != k);
    }
    return cnt;
  }

  // The list of the particle at tree position k from the bucket's blocks into dst (room for
  // the blocks' particles), with periodic axes (list_open without them); ascending; returns
  // its length.
  std::size_t list_periodic(std::uint32_t k, const std::vector<std::int32_t>& cand, std::uint32_t* dst) const {
    const Vec<D> xi = xs_[k];
    const double hi = hs_[k];
    std::size_t cnt = 0;
    for (const std::int32_t m : cand) {
      const TreeNode<D>& nd = nodes_[m];
      const Vec<D> half = nd.half();
      Vec<D> dc = xi - nd.centre();
      Vec<D> shift;  // L * (image number) of the block, seen from x_i
      for (int a = 0; a < D; ++a) shift[a] = per_.length[a] * std::rint(dc[a] * per_.inv_length[a]);
      dc -= shift;  // = per.wrap(dc)
      const double reach = std::max(hi, nd.h_max);
      if (box_distance2<D>(dc, half) >= s2_ * reach * reach) continue;
      // Every pair within reach has the block's image when reach + half < L/2 on each
      // periodic axis; then (x_i - x_j) - shift is bitwise per.wrap(x_i - x_j), so the
      // lists stay exactly symmetric, without a rint per pair.
      bool one_image = true;
      for (int a = 0; a < D; ++a) one_image &= support_ * reach + half[a] < half_period_[a];
      if (one_image) {
        cnt = block_pairs(k, nd, shift, dst, cnt);
      } else {
        for (std::uint32_t kk = nd.begin; kk < nd.end; ++kk) {
          const Vec<D> dx = per_.wrap(xi - xs_[kk]);
          const double rj = std::max(hi, hs_[kk]);
          dst[cnt] = index_[kk];
          cnt += (dx.squaredNorm() < s2_ * rj * rj) & (kk != k);
        }
      }
    }
    if (!std::is_sorted(dst, dst + cnt)) std::sort(dst, dst + cnt);
    return cnt;
  }

 private:
  const std::vector<TreeNode<D>>& nodes_;
  const Vec<D>* xs_;
  const double* hs_;
  const std::uint32_t* index_;
  double support_, s2_;
  const Periodicity<D>& per_;
  Vec<D> half_period_;
  std::vector<std::int32_t> buckets_;
};

// The lists in the search's order (PlacedLists): a bucket's lists go to a thread's bucket
// buffer, then to a range of out.index reserved for the bucket by one atomic add. When a
// bucket's range falls past the room out.index has, the room is made and every bucket is
// searched again into its range (known by then), so no list is ever stored twice over.
template <int D, bool Periodic>
void search_placed(const Octree<D>& tree, double support, const Periodicity<D>& per, PlacedLists& out) {
  const BucketSearch<D, Periodic> bs(tree, support, per);
  const std::ptrdiff_t n_buckets = bs.n_buckets();
  std::uint64_t* start = out.start.data();
  std::uint32_t* count = out.count.data();
  std::uint32_t* index = out.index.data();
  const std::uint64_t room = out.index.size();
  std::uint64_t used = 0;
  bool past_room = false;

#pragma omp parallel reduction(|| : past_room)
  {
    ThreadLists& tl = bucket_lists();

#pragma omp for schedule(dynamic, 8)
    for (std::ptrdiff_t bi = 0; bi < n_buckets; ++bi) {
      const TreeNode<D>& bucket = bs.node(bs.bucket_node(bi));
      tl.idx.clear();
      tl.who.clear();
      bs.bucket_lists(bucket, tl.cand, tl.boxes, tl.idx, [&](std::uint32_t i, std::size_t s0, std::size_t cnt) {
        start[i] = s0;  // within the bucket, for now
        count[i] = static_cast<std::uint32_t>(cnt);
        tl.who.push_back(i);
      });
      std::uint64_t at;
#pragma omp atomic capture
      {
        at = used;
        used += tl.idx.size();
      }
      for (const std::uint32_t i : tl.who) start[i] += at;
      if (at + tl.idx.size() <= room) {
        if (tl.idx.size()) std::memcpy(index + at, tl.idx.data(), tl.idx.size() * sizeof(std::uint32_t));
      } else {
        past_room = true;
      }
    }
  }

  out.used = used;
  if (!past_room) return;
  // Room for this search and a twentieth more, so that the next one (with adaptive h the
  // lists hardly grow between searches) writes in place. The old index is given back before
  // the new one is taken, so every bucket is searched again into the new one (growing it in
  // place would hold both arrays at once, twice the largest store of a run, at the run's
  // peak). This happens at the first search (room 0) and when the lists outgrow the room.
  out.index = std::vector<std::uint32_t>();
  out.index.resize(used + used / 20);
  index = out.index.data();
#pragma omp parallel
  {
    ThreadLists& tl = bucket_lists();
#pragma omp for schedule(dynamic, 8)
    for (std::ptrdiff_t bi = 0; bi < n_buckets; ++bi) {
      // The same lists as the first time (the same blocks, the same test), into their ranges.
      tl.idx.clear();
      bs.bucket_lists(bs.node(bs.bucket_node(bi)), tl.cand, tl.boxes, tl.idx, [&](std::uint32_t i, std::size_t s0, std::size_t cnt) {
        if (cnt) std::memcpy(index + start[i], tl.idx.data() + s0, cnt * sizeof(std::uint32_t));
      });
    }
  }
}

}  // namespace

void release_search_buffers() {
#pragma omp parallel
  {
    bucket_lists() = ThreadLists{};
  }
}

template <int D>
void find_neighbours(const Octree<D>& tree, const std::vector<Vec<D>>& x, const std::vector<double>& h,
                     double support, const Periodicity<D>& per, PlacedLists& out) {
  // The search reads the tree's copies of x and h: only their sizes are checked here (the
  // NeighbourList form comes through this one).
  const std::size_t n = tree.size();
  if (x.size() != n || h.size() != n)
    throw std::invalid_argument("find_neighbours: x, h and the tree differ in size");
  out.start.assign(n, 0);
  out.count.assign(n, 0);
  out.used = 0;
  if (n == 0) return;
  if (per.any()) search_placed<D, true>(tree, support, per, out);
  else search_placed<D, false>(tree, support, per, out);
}

template <int D>
void find_neighbours(const Octree<D>& tree, const std::vector<Vec<D>>& x, const std::vector<double>& h,
                     double support, const Periodicity<D>& per, NeighbourList& out) {
  find_neighbours(tree, x, h, support, per, out.own);
  out.view_own();
}

template void find_neighbours<1>(const Octree<1>&, const std::vector<Vec<1>>&, const std::vector<double>&,
                                 double, const Periodicity<1>&, NeighbourList&);
template void find_neighbours<2>(const Octree<2>&, const std::vector<Vec<2>>&, const std::vector<double>&,
                                 double, const Periodicity<2>&, NeighbourList&);
template void find_neighbours<3>(const Octree<3>&, const std::vector<Vec<3>>&, const std::vector<double>&,
                                 double, const Periodicity<3>&, NeighbourList&);
template void find_neighbours<1>(const Octree<1>&, const std::vector<Vec<1>>&, const std::vector<double>&,
                                 double, const Periodicity<1>&, PlacedLists&);
template void find_neighbours<2>(const Octree<2>&, const std::vector<Vec<2>>&, const std::vector<double>&,
                                 double, const Periodicity<2>&, PlacedLists&);
template void find_neighbours<3>(const Octree<3>&, const std::vector<Vec<3>>&, const std::vector<double>&,
                                 double, const Periodicity<3>&, PlacedLists&);

}  // namespace isph
