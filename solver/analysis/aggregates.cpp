#include "analysis/aggregates.hpp"

#include <algorithm>
#include <cmath>

namespace isph {

bool gravitationally_bound(const Fragment& a, const Fragment& b, double G) {
  double r2 = 0.0, v2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    r2 += (b.x[k] - a.x[k]) * (b.x[k] - a.x[k]);
    v2 += (b.v[k] - a.v[k]) * (b.v[k] - a.v[k]);
  }
  if (r2 == 0.0) return true;
  // Mutual escape speed squared: 2 G (m1 + m2) / r.
  return v2 < 2.0 * G * (a.mass + b.mass) / std::sqrt(r2);
}

void merge_fragment(Fragment& a, const Fragment& b) {
  const double m = a.mass + b.mass;
  if (m > 0.0) {
    const double wa = a.mass / m, wb = b.mass / m;
    for (int k = 0; k < 3; ++k) {
      a.x[k] = wa * a.x[k] + wb * b.x[k];
      a.v[k] = wa * a.v[k] + wb * b.v[k];
    }
    a.mean_damage = wa * a.mean_damage + wb * b.mean_damage;
  }
  a.mass = m;
  a.particles += b.particles;
  a.mass_body.resize(std::max(a.mass_body.size(), b.mass_body.size()), 0.0);
  a.mass_material.resize(std::max(a.mass_material.size(), b.mass_material.size()), 0.0);
  for (std::size_t k = 0; k < b.mass_body.size(); ++k) a.mass_body[k] += b.mass_body[k];
  for (std::size_t k = 0; k < b.mass_material.size(); ++k) a.mass_material[k] += b.mass_material[k];
  a.first = std::min(a.first, b.first);
}

std::vector<Fragment> aggregate_bound(std::vector<Fragment> groups, double G, int aggregates) {
  std::vector<char> used(groups.size(), 0);
  std::vector<Fragment> out;
  std::size_t seed = 0;
  for (int a = 0; a < aggregates; ++a) {
    while (seed < groups.size() && used[seed]) ++seed;  // the largest group still free
    if (seed == groups.size()) break;
    used[seed] = 1;
    Fragment agg = groups[seed];
    long members = 1;
    for (bool added = true; added;) {
      added = false;
      for (std::size_t k = seed + 1; k < groups.size(); ++k) {
        if (used[k] || !gravitationally_bound(agg, groups[k], G)) continue;
        merge_fragment(agg, groups[k]);
        used[k] = 1;
        ++members;
        added = true;
      }
    }
    agg.bound = members > 1;
    out.push_back(std::move(agg));
  }
  for (std::size_t k = 0; k < groups.size(); ++k)
    if (!used[k]) out.push_back(std::move(groups[k]));
  sort_fragments(out);
  return out;
}

}  // namespace isph
