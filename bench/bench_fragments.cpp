// The fragment finder (friends-of-friends on the octree, the table's sums and sort) on a
// damaged body: a 3-D perturbed cubic lattice in a unit cube (h = 1.2 dx, linking 1.5, so
// about 4/3 pi 1.8^3 = 24 friends inside) in which every particle of one lattice plane in
// seven (x, y) or eight (z), and 15 % of the others at random, are fully damaged: they
// link to nothing and are groups of one. The jitter still links across some cut planes, so
// the largest fragment holds about half the particles and the rest are many small groups
// (N = 1e5: 45,602 groups, the largest 51,735 particles). One OpenMP thread; the 1e6 case
// runs one iteration.
//   build/bin/bench_fragments                    # N = 1e5 and 1e6, 1 thread
//   build/bin/bench_fragments --benchmark_filter=N:100000/   # 1e5 only
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <random>
#include <vector>

#include "analysis/fragments.hpp"
#include "analysis/friends_of_friends.hpp"

using namespace isph;

namespace {

FragmentInput debris(long n_approx) {
  const int m = static_cast<int>(std::lround(std::cbrt(static_cast<double>(n_approx))));
  const double dx = 1.0 / m;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  FragmentInput in;
  in.bodies = {"target", "projectile"};
  in.materials = {"rock"};
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        in.x.push_back({(i + 0.5 + 0.4 * (u(rng) - 0.5)) * dx, (j + 0.5 + 0.4 * (u(rng) - 0.5)) * dx,
                        (k + 0.5 + 0.4 * (u(rng) - 0.5)) * dx});
        in.v.push_back({u(rng), u(rng), u(rng)});
        in.m.push_back(1.0);
        in.h.push_back(1.2 * dx);
        const bool cut = (i % (m / 7 + 1) == 0) || (j % (m / 7 + 1) == 0) || (k % (m / 6 + 1) == 0);
        in.damage.push_back(cut || u(rng) < 0.15 ? 1.0 : 0.0);
        in.body.push_back(i < m / 2 ? 0 : 1);
        in.material.push_back(0);
      }
  return in;
}

void BM_FindFragments(benchmark::State& st) {
  const FragmentInput in = debris(st.range(0));
  omp_set_num_threads(static_cast<int>(st.range(1)));
  FragmentSettings s;
  FragmentTable t;
  for (auto _ : st) {
    t = find_fragments(in, s);
    benchmark::DoNotOptimize(t.fragments.data());
  }
  st.counters["N"] = static_cast<double>(in.x.size());
  st.counters["groups"] = static_cast<double>(t.groups);
  st.counters["largest"] = t.fragments.empty() ? 0.0 : static_cast<double>(t.fragments[0].particles);
}

void BM_FriendsOfFriends(benchmark::State& st) {
  const FragmentInput in = debris(st.range(0));
  omp_set_num_threads(static_cast<int>(st.range(1)));
  std::vector<Vec<3>> x(in.x.size());
  std::vector<std::uint8_t> linkable(in.x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = Vec<3>(in.x[i][0], in.x[i][1], in.x[i][2]);
    linkable[i] = in.damage[i] < 1.0;
  }
  for (auto _ : st) {
    auto label = friends_of_friends<3>(x, in.h, linkable, 1.5);
    benchmark::DoNotOptimize(label.data());
  }
  st.counters["N"] = static_cast<double>(in.x.size());
}

}  // namespace

BENCHMARK(BM_FindFragments)->Args({100000, 1})->ArgNames({"N", "threads"})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FindFragments)
    ->Args({1000000, 1})
    ->ArgNames({"N", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(BM_FriendsOfFriends)->Args({100000, 1})->ArgNames({"N", "threads"})->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
