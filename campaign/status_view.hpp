#pragma once
// `campaign status`: one line per job of the grid (id, parameters, state, progress as
// simulated time over end time, wall time, ETA) and the totals, from what is on disk. It
// reads only, and works while a `campaign run` (or a Slurm array) is busy with the results.
#include <cstdio>

#include "campaign/grid.hpp"
#include "campaign/store.hpp"

namespace isph::campaign {

void print_status(const Grid& g, const Expansion& ex, const Store& store, double stale_after_s, std::FILE* out);

}  // namespace isph::campaign
