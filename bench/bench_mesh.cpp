// Benchmarks of the pipeline stages (domain preparation, splitting,
// smoothing, the invariant check, writing MSH) and of mesh() as a whole, on
// a square and on a plate with two holes of about 10^4, 10^5 and 10^6 quads:
//   make bench   (or build/bench/quadsplit_bench --benchmark_filter=BM_Split)
// The second argument of BM_Split, BM_FindSplit, BM_NodeRings, BM_LaplaceSweeps
// and BM_Mesh is the thread count. Google Benchmark prints the machine (CPUs,
// caches) it ran on.

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "domain/prepare_domain.hpp"
#include "quadsplit/quadsplit.hpp"
#include "smooth/laplacian_smoothing.hpp"
#include "smooth/node_rings.hpp"
#include "smooth/quality_stages.hpp"
#include "smooth/smoothing_sweeps.hpp"
#include "smooth/quality_optimization.hpp"
#include "split/recursive_split.hpp"
#include "split/split_search.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

// Unit square with n boundary edges per side (about n^2 quads).
quadsplit::Domain square(int n) {
  quadsplit::Domain d;
  quadsplit::Loop loop;
  for (int side = 0; side < 4; ++side)
    for (int i = 0; i < n; ++i) {
      const double t = static_cast<double>(i) / n;
      const quadsplit::Point p[4] = {{t, 0}, {1, t}, {1 - t, 1}, {0, 1 - t}};
      loop.nodes.push_back(p[side]);
    }
  d.loops.push_back(loop);
  return d;
}

// The square with round holes of radius 0.15 at (0.3, 0.5) and (0.7, 0.5),
// spacing matched to the outer boundary.
quadsplit::Domain two_holes(int n) {
  quadsplit::Domain d = square(n);
  const int m = 2 * static_cast<int>(std::lround(kPi * 0.15 * n));  // even
  for (const double cx : {0.3, 0.7}) {
    quadsplit::Loop hole;
    for (int i = 0; i < m; ++i) {
      const double a = -2 * kPi * i / m;
      hole.nodes.push_back({cx + 0.15 * std::cos(a), 0.5 + 0.15 * std::sin(a)});
    }
    d.loops.push_back(hole);
    d.hole_points.push_back({cx, 0.5});
  }
  return d;
}

quadsplit::Domain domain_for(const benchmark::State& state, int kind) {
  const int n = static_cast<int>(state.range(0));
  return kind == 0 ? square(n) : two_holes(n);
}

// Per side: about 10^4, 10^5 and 10^6 quads on the square.
void sizes(benchmark::internal::Benchmark* b) {
  for (int n : {100, 316, 1000}) b->Arg(n);
  b->Unit(benchmark::kMillisecond);
}

void sizes_threads(benchmark::internal::Benchmark* b) {
  for (int n : {100, 316, 1000})
    for (int t : {1, 2}) b->Args({n, t});
  b->Unit(benchmark::kMillisecond);
}

void count_quads(benchmark::State& state, std::size_t quads) {
  state.counters["quads"] = static_cast<double>(quads);
  state.counters["quads_per_s"] =
      benchmark::Counter(static_cast<double>(quads), benchmark::Counter::kIsIterationInvariantRate);
}

template <int Kind>
void BM_Prep(benchmark::State& state) {
  const quadsplit::Domain d = domain_for(state, Kind);
  for (auto _ : state) {
    quadsplit::detail::WorkMesh work;
    benchmark::DoNotOptimize(quadsplit::detail::prepare_domain(d, work));
  }
}

template <int Kind>
void BM_Split(benchmark::State& state) {
  const quadsplit::Domain d = domain_for(state, Kind);
  quadsplit::MeshOptions o;
  o.threads = static_cast<int>(state.range(1));
  std::size_t quads = 0;
  for (auto _ : state) {
    state.PauseTiming();
    quadsplit::detail::WorkMesh work;
    const quadsplit::detail::PreparedDomain prep = quadsplit::detail::prepare_domain(d, work);
    state.ResumeTiming();
    quadsplit::detail::split_all(prep.loops, work, o, prep.diagonal);
    quads = work.quads.size();
  }
  count_quads(state, quads);
}

// One exhaustive split search of the whole prepared loop (the top-level
// searches of a large domain run before there are subtrees to mesh in
// parallel): the candidates are scored on range(1) threads.
template <int Kind>
void BM_FindSplit(benchmark::State& state) {
  const quadsplit::Domain d = domain_for(state, Kind);
  quadsplit::detail::WorkMesh work;
  const quadsplit::detail::PreparedDomain prep = quadsplit::detail::prepare_domain(d, work);
  const int threads = static_cast<int>(state.range(1));
  for (auto _ : state)
    benchmark::DoNotOptimize(quadsplit::detail::find_split(prep.loops.front(), work, quadsplit::CostWeights{},
                                                           prep.diagonal,
                                                           quadsplit::detail::SplitSearchMode::Exhaustive, threads));
  state.counters["nodes"] = static_cast<double>(prep.loops.front().size());
}

template <int Kind>
void BM_Smooth(benchmark::State& state) {
  const quadsplit::Domain d = domain_for(state, Kind);
  quadsplit::detail::WorkMesh split;
  const quadsplit::detail::PreparedDomain prep = quadsplit::detail::prepare_domain(d, split);
  quadsplit::detail::split_all(prep.loops, split, quadsplit::MeshOptions{}, prep.diagonal);
  const quadsplit::MeshOptions o;
  for (auto _ : state) {
    state.PauseTiming();
    quadsplit::detail::WorkMesh work = split;
    state.ResumeTiming();
    quadsplit::detail::smooth_laplacian(work, o.smooth_sweeps, o.relaxation);
    quadsplit::detail::optimize_worst_quality(work, 3);
  }
  count_quads(state, split.quads.size());
}

quadsplit::detail::WorkMesh split_mesh(const benchmark::State& state, int kind) {
  const quadsplit::Domain d = domain_for(state, kind);
  quadsplit::detail::WorkMesh split;
  const quadsplit::detail::PreparedDomain prep = quadsplit::detail::prepare_domain(d, split);
  quadsplit::detail::split_all(prep.loops, split, quadsplit::MeshOptions{}, prep.diagonal);
  return split;
}

// The ring table every smoothing stage builds first; second argument: threads.
template <int Kind>
void BM_NodeRings(benchmark::State& state) {
  const quadsplit::detail::WorkMesh split = split_mesh(state, Kind);
  const int threads = static_cast<int>(state.range(1));
  for (auto _ : state) {
    const quadsplit::detail::NodeRings rings(split, threads);
    benchmark::DoNotOptimize(rings.colour_nodes.data());
  }
  count_quads(state, split.quads.size());
}

// The pipeline's guarded Laplace sweeps (stage smooth:laplace without the
// clean-up before it), rings included; second argument: threads.
template <int Kind>
void BM_LaplaceSweeps(benchmark::State& state) {
  const quadsplit::detail::WorkMesh split = split_mesh(state, Kind);
  quadsplit::detail::SweepOptions o;
  o.tolerance = quadsplit::detail::kSmoothTolerance;
  o.threads = static_cast<int>(state.range(1));
  for (auto _ : state) {
    state.PauseTiming();
    quadsplit::detail::WorkMesh work = split;
    state.ResumeTiming();
    const quadsplit::detail::NodeRings rings(work, o.threads);
    benchmark::DoNotOptimize(quadsplit::detail::smoothing_sweeps(work, rings, o).moves);
  }
  count_quads(state, split.quads.size());
}

void sizes_threads_wall(benchmark::internal::Benchmark* b) {
  sizes_threads(b);
  b->UseRealTime();
}

template <int Kind>
void BM_Check(benchmark::State& state) {
  const quadsplit::Domain d = domain_for(state, Kind);
  const quadsplit::QuadMesh m = quadsplit::mesh(d);
  for (auto _ : state) benchmark::DoNotOptimize(quadsplit::check_mesh(m, d));
  count_quads(state, m.quads.size());
}

// The CLI's quality summary of the finished mesh (valence, angles, SJ).
template <int Kind>
void BM_Summary(benchmark::State& state) {
  const quadsplit::QuadMesh m = quadsplit::mesh(domain_for(state, Kind));
  for (auto _ : state) benchmark::DoNotOptimize(quadsplit::summarize_quality(m));
  count_quads(state, m.quads.size());
}

template <int Kind>
void BM_WriteMshFile(benchmark::State& state) {
  const quadsplit::QuadMesh m = quadsplit::mesh(domain_for(state, Kind));
  const std::string path = (std::filesystem::temp_directory_path() / "quadsplit_bench_out.msh").string();
  for (auto _ : state) quadsplit::write_mesh(m, path, quadsplit::MeshFormat::Msh41);
  std::filesystem::remove(path);
  count_quads(state, m.quads.size());
}

template <int Kind>
void BM_Mesh(benchmark::State& state) {
  const quadsplit::Domain d = domain_for(state, Kind);
  quadsplit::MeshOptions o;
  o.threads = static_cast<int>(state.range(1));
  quadsplit::QuadMesh m;
  for (auto _ : state) m = quadsplit::mesh(d, o);
  count_quads(state, m.quads.size());
  state.counters["mesh_s"] = m.times.mesh;
  state.counters["smooth_s"] = m.times.smooth;
}

BENCHMARK(BM_Prep<0>)->Name("BM_Prep/square")->Apply(sizes);
BENCHMARK(BM_Prep<1>)->Name("BM_Prep/two_holes")->Apply(sizes);
BENCHMARK(BM_Split<0>)->Name("BM_Split/square")->Apply(sizes_threads);
BENCHMARK(BM_Split<1>)->Name("BM_Split/two_holes")->Apply(sizes_threads);
BENCHMARK(BM_FindSplit<0>)->Name("BM_FindSplit/square")->Apply(sizes_threads);
BENCHMARK(BM_FindSplit<1>)->Name("BM_FindSplit/two_holes")->Apply(sizes_threads);
BENCHMARK(BM_Smooth<0>)->Name("BM_Smooth/square")->Apply(sizes);
BENCHMARK(BM_Smooth<1>)->Name("BM_Smooth/two_holes")->Apply(sizes);
BENCHMARK(BM_NodeRings<0>)->Name("BM_NodeRings/square")->Apply(sizes_threads_wall);
BENCHMARK(BM_NodeRings<1>)->Name("BM_NodeRings/two_holes")->Apply(sizes_threads_wall);
BENCHMARK(BM_LaplaceSweeps<0>)->Name("BM_LaplaceSweeps/square")->Apply(sizes_threads_wall);
BENCHMARK(BM_LaplaceSweeps<1>)->Name("BM_LaplaceSweeps/two_holes")->Apply(sizes_threads_wall);
BENCHMARK(BM_Check<0>)->Name("BM_Check/square")->Apply(sizes);
BENCHMARK(BM_Check<1>)->Name("BM_Check/two_holes")->Apply(sizes);
BENCHMARK(BM_Summary<0>)->Name("BM_Summary/square")->Apply(sizes);
BENCHMARK(BM_WriteMshFile<0>)->Name("BM_WriteMshFile/square")->Apply(sizes);
BENCHMARK(BM_Mesh<0>)->Name("BM_Mesh/square")->Apply(sizes_threads);
BENCHMARK(BM_Mesh<1>)->Name("BM_Mesh/two_holes")->Apply(sizes_threads);

}  // namespace

BENCHMARK_MAIN();
