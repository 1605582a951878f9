#pragma once
// Buckets of the octree: the nodes of at most `max_size` particles (or leaves) reached from
// the root, in curve order. The neighbour search, the gravity walk and the fragment finder
// each walk the tree once per bucket.
#include <array>
#include <cstdint>
#include <vector>

#include "tree/octree.hpp"

namespace isph {

template <int D>
void collect_buckets(const std::vector<TreeNode<D>>& nodes, std::uint32_t max_size, std::vector<std::int32_t>& out) {
  out.clear();
  if (nodes.empty()) return;
  std::array<std::int32_t, Octree<D>::kMaxStack> stack;
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const std::int32_t m = stack[--top];
    const TreeNode<D>& nd = nodes[m];
    if (nd.leaf() || nd.end - nd.begin <= max_size) out.push_back(m);
    else
      for (int c = nd.n_children - 1; c >= 0; --c) stack[top++] = nd.first_child + c;
  }
}

}  // namespace isph
