#pragma once
// Friends-of-friends groups (Davis, Efstathiou, Frenk & White 1985, ApJ 292, 371) with a
// linking length relative to the smoothing lengths, on the shared octree.
//
// Two linkable particles i, j are friends when |x_i - x_j| < linking * (h_i + h_j) / 2; a
// group is a connected component of the friend relation. The search is a bucket walk on
// the octree (one walk per node of at most 64 particles, as the neighbour search does)
// that tests each pair once, from the side of the particle that comes first along the
// curve, and joins friends in a union-find: O(N log N) for bounded neighbour counts.
// Components are unique, so the labels do not depend on the order pairs are found in.
// Space is open (distances are not wrapped in periodic domains).
#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace isph {

// label[i] = the smallest particle index in i's group (so label[i] <= i, and label[i] == i
// for the first particle of each group). A particle with linkable[i] == 0 is a group of
// its own. linkable empty: every particle is linkable. std::invalid_argument when sizes
// differ or linking is not positive.
template <int D>
std::vector<std::uint32_t> friends_of_friends(const std::vector<Vec<D>>& x, const std::vector<double>& h,
                                              const std::vector<std::uint8_t>& linkable, double linking);

extern template std::vector<std::uint32_t> friends_of_friends<1>(const std::vector<Vec<1>>&,
                                                                 const std::vector<double>&,
                                                                 const std::vector<std::uint8_t>&, double);
extern template std::vector<std::uint32_t> friends_of_friends<2>(const std::vector<Vec<2>>&,
                                                                 const std::vector<double>&,
                                                                 const std::vector<std::uint8_t>&, double);
extern template std::vector<std::uint32_t> friends_of_friends<3>(const std::vector<Vec<3>>&,
                                                                 const std::vector<double>&,
                                                                 const std::vector<std::uint8_t>&, double);

}  // namespace isph
