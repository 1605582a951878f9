// Tree build and neighbour search on a 3-D perturbed cubic lattice, eta = 1.2 (h = 1.2 dx,
// support 2h: about 4/3 pi 2.4^3 = 58 neighbours inside the body).
// Arguments: N (approximate), OpenMP threads, input order (0 lattice order, 1 Morton-sorted),
// and for the search, periodic box (0 open, 1 periodic on all axes).
// BM_FindNeighboursSnapshot (threads): the search on the x and h of a snapshot named by the
// environment variable ISPH_BENCH_SNAPSHOT (skipped without it), in Morton order as the
// solver keeps them; e.g. a late snapshot of a water job, whose debris has h up to 20 times
// the bodies': the case where a node's largest h decides what its neighbours test.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <vector>

#include "io/hdf5.hpp"
#include "tree/morton.hpp"
#include "tree/neighbours.hpp"
#include "tree/octree.hpp"

using namespace isph;

namespace {

struct Lattice {
  std::vector<Vec<3>> x;
  std::vector<double> h;
};

Lattice make_lattice(long n_approx, bool morton_sorted) {
  const int m = static_cast<int>(std::lround(std::cbrt(static_cast<double>(n_approx))));
  const double dx = 1.0 / m;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-0.2 * dx, 0.2 * dx);
  Lattice L;
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        L.x.emplace_back((i + 0.5) * dx + u(rng), (j + 0.5) * dx + u(rng), (k + 0.5) * dx + u(rng));
        L.h.push_back(1.2 * dx);
      }
  if (morton_sorted) {
    const auto perm = morton_order<3>(L.x);
    Lattice S;
    for (auto p : perm) {
      S.x.push_back(L.x[p]);
      S.h.push_back(L.h[p]);
    }
    return S;
  }
  return L;
}

void BM_TreeBuild(benchmark::State& st) {
  const Lattice L = make_lattice(st.range(0), st.range(2) != 0);
  omp_set_num_threads(static_cast<int>(st.range(1)));
  Octree<3> tree;
  for (auto _ : st) {
    tree.build(L.x, L.h, 16);
    benchmark::DoNotOptimize(tree.nodes().data());
  }
  st.counters["N"] = static_cast<double>(L.x.size());
  st.counters["nodes"] = static_cast<double>(tree.nodes().size());
}

void BM_FindNeighbours(benchmark::State& st) {
  const Lattice L = make_lattice(st.range(0), st.range(2) != 0);
  omp_set_num_threads(static_cast<int>(st.range(1)));
  const auto per = st.range(3) ? Periodicity<3>::box(Vec<3>::Zero(), Vec<3>::Ones(), {true, true, true})
                               : Periodicity<3>::open();
  Octree<3> tree;
  tree.build(L.x, L.h, 16);
  NeighbourList nl;
  for (auto _ : st) {
    find_neighbours<3>(tree, L.x, L.h, 2.0, per, nl);
    benchmark::DoNotOptimize(nl.index);
  }
  st.counters["N"] = static_cast<double>(L.x.size());
  st.counters["mean_nb"] = static_cast<double>(nl.own.used) / static_cast<double>(L.x.size());
  st.counters["MB"] = static_cast<double>(nl.bytes()) / 1e6;
}

void BM_FindNeighboursSnapshot(benchmark::State& st) {
  const char* path = std::getenv("ISPH_BENCH_SNAPSHOT");
  if (!path) {
    st.SkipWithError("ISPH_BENCH_SNAPSHOT names no snapshot");
    return;
  }
  Lattice L;
  {
    const auto f = h5::File::open_read(path);
    const auto xs = f.read_dataset<double>("x");
    L.h = f.read_dataset<double>("h");
    for (std::size_t i = 0; i < L.h.size(); ++i) L.x.emplace_back(xs[3 * i], xs[3 * i + 1], xs[3 * i + 2]);
    const auto perm = morton_order<3>(L.x);
    Lattice S;
    for (auto p : perm) {
      S.x.push_back(L.x[p]);
      S.h.push_back(L.h[p]);
    }
    L = std::move(S);
  }
  omp_set_num_threads(static_cast<int>(st.range(0)));
  Octree<3> tree;
  tree.build(L.x, L.h, 16);
  NeighbourList nl;
  const auto per = Periodicity<3>::open();
  for (auto _ : st) {
    find_neighbours<3>(tree, L.x, L.h, 2.0, per, nl);
    benchmark::DoNotOptimize(nl.index);
  }
  st.counters["N"] = static_cast<double>(L.x.size());
  st.counters["mean_nb"] = static_cast<double>(nl.own.used) / static_cast<double>(L.x.size());
}

}  // namespace

BENCHMARK(BM_FindNeighboursSnapshot)->Arg(1)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TreeBuild)
    ->ArgsProduct({{10000, 100000}, {1, 2}, {0, 1}})
    ->ArgNames({"N", "threads", "sorted"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_FindNeighbours)
    ->ArgsProduct({{10000, 100000}, {1, 2}, {0, 1}, {0}})
    ->Args({100000, 2, 1, 1})
    ->ArgNames({"N", "threads", "sorted", "periodic"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
