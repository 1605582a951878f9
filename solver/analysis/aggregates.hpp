#pragma once
// Gravitationally bound aggregates of friends-of-friends groups (the procedure of the shared
// REFERENCES.md, "Fragments and aggregates"):
//   start from the largest group; a group joins the aggregate when its speed relative to
//   the aggregate is below the mutual escape speed sqrt(2 G (m1 + m2) / r), r the distance
//   of the centres of mass; after each addition the aggregate's centre of mass and velocity
//   are recomputed; passes over the remaining groups (largest first) repeat until one adds
//   nothing. The second aggregate grows likewise from the largest group left unbound.
// Only two aggregates are grown: the figures of a collision need the two largest remnants,
// and more seeds would make the cost quadratic in the number of groups for a debris cloud.
#include <vector>

#include "analysis/fragments.hpp"

namespace isph {

// Whether b is bound to a: |v_b - v_a| < sqrt(2 G (m_a + m_b) / r); coincident centres
// (r = 0) count as bound.
bool gravitationally_bound(const Fragment& a, const Fragment& b, double G);

// a becomes the union of a and b: masses, particle counts and per-body/material masses add,
// centre of mass, velocity and mean damage are the mass-weighted means, first the smaller.
void merge_fragment(Fragment& a, const Fragment& b);

// groups sorted largest first (sort_fragments); returns them with the first `aggregates`
// aggregates grown and every merged group folded into its aggregate (bound = true when an
// aggregate holds more than one group), sorted again.
std::vector<Fragment> aggregate_bound(std::vector<Fragment> groups, double G, int aggregates = 2);

}  // namespace isph
