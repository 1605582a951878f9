#pragma once
// Periodic boxes by the minimum-image convention, and the distances the tree prunes with.
#include <algorithm>
#include <array>
#include <cmath>

#include "core/vec.hpp"

namespace isph {

// rint(x) for |x| < 2^51 in the default rounding mode, in arithmetic the vectoriser can use
// (the portable build's SSE2 has no vector rint, and one rint in a pair loop keeps the whole
// loop scalar): adding and taking away 1.5 * 2^52 rounds x to the nearest integer, ties to
// even, exactly as rint does (the sum's ulp is 1, and the difference is exact).
inline double nearest_integer(double x) noexcept {
  constexpr double big = 6755399441055744.0;  // 1.5 * 2^52
  return (x + big) - big;
}

template <int D> struct Periodicity {
  Vec<D> length = Vec<D>::Zero();      // box length per axis, 0 on open axes
  Vec<D> inv_length = Vec<D>::Zero();  // 1/length, 0 on open axes (so wrap() is branch-free)

  static Periodicity open() { return Periodicity{}; }
  static Periodicity box(const Vec<D>& min, const Vec<D>& max, const std::array<bool, 3>& periodic) {
    Periodicity p;
    for (int k = 0; k < D; ++k) {
      if (!periodic[k]) continue;
      p.length[k] = max[k] - min[k];
      p.inv_length[k] = p.length[k] > 0.0 ? 1.0 / p.length[k] : 0.0;
      if (p.length[k] <= 0.0) p.length[k] = 0.0;
    }
    return p;
  }

  // The minimum image of a separation: dx - L nearbyint(dx / L) per axis (identity on open
  // axes), nearbyint as nearest_integer (the same value for any separation within 2^51 box
  // lengths).
  Vec<D> wrap(const Vec<D>& dx) const noexcept {
    Vec<D> r;
    for (int k = 0; k < D; ++k) r[k] = dx[k] - length[k] * nearest_integer(dx[k] * inv_length[k]);
    return r;
  }

  bool any() const { return (inv_length.array() != 0.0).any(); }
};

// Squared distance from a separation of centres dc (already minimum-imaged) to an
// axis-aligned box of half widths half: per axis max(|dc| - half, 0). With dc the wrapped
// centre separation this is the exact minimum-image distance to the box, since
// max(|dc + kL| - half, 0) is smallest for the smallest |dc + kL|.
template <int D> inline double box_distance2(const Vec<D>& dc, const Vec<D>& half) noexcept {
  double s = 0.0;
  for (int k = 0; k < D; ++k) {
    const double d = std::max(std::abs(dc[k]) - half[k], 0.0);
    s += d * d;
  }
  return s;
}

}  // namespace isph
