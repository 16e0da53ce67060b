// Benchmarks of the pipeline stages on squares and a plate with a hole of
// growing size:  make bench   (or build/bench/quadsplit_bench --benchmark_filter=...)
// Google Benchmark prints the machine (CPUs, caches) it ran on.

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "quadsplit/quadsplit.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

// Unit square with n boundary edges per side.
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

// The square with a centred round hole of radius 0.25, spacing matched.
quadsplit::Domain plate_with_hole(int n) {
  quadsplit::Domain d = square(n);
  const int m = 2 * static_cast<int>(std::lround(kPi * 0.25 * n));  // even
  quadsplit::Loop hole;
  for (int i = 0; i < m; ++i) {
    const double a = 2 * kPi * i / m;
    hole.nodes.push_back({0.5 + 0.25 * std::cos(a), 0.5 + 0.25 * std::sin(a)});
  }
  d.loops.push_back(hole);
  return d;
}

void report(benchmark::State& state, const quadsplit::QuadMesh& m) {
  state.counters["quads"] = static_cast<double>(m.quads.size());
  state.counters["mesh_s"] = m.times.mesh;
  state.counters["smooth_s"] = m.times.smooth;
  state.counters["quads_per_s"] =
      benchmark::Counter(static_cast<double>(m.quads.size()), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_MeshSquare(benchmark::State& state) {
  const quadsplit::Domain d = square(static_cast<int>(state.range(0)));
  quadsplit::QuadMesh m;
  for (auto _ : state) m = quadsplit::mesh(d);
  report(state, m);
}
BENCHMARK(BM_MeshSquare)->Arg(25)->Arg(100)->Arg(250)->Unit(benchmark::kMillisecond);

void BM_MeshPlateWithHole(benchmark::State& state) {
  const quadsplit::Domain d = plate_with_hole(static_cast<int>(state.range(0)));
  quadsplit::QuadMesh m;
  for (auto _ : state) m = quadsplit::mesh(d);
  report(state, m);
}
BENCHMARK(BM_MeshPlateWithHole)->Arg(25)->Arg(100)->Arg(250)->Unit(benchmark::kMillisecond);

void BM_MeshSquareNoSmoothing(benchmark::State& state) {
  const quadsplit::Domain d = square(static_cast<int>(state.range(0)));
  quadsplit::MeshOptions o;
  o.smooth_sweeps = 0;
  quadsplit::QuadMesh m;
  for (auto _ : state) m = quadsplit::mesh(d, o);
  report(state, m);
}
BENCHMARK(BM_MeshSquareNoSmoothing)->Arg(100)->Arg(250)->Unit(benchmark::kMillisecond);

void BM_WriteMsh(benchmark::State& state) {
  const quadsplit::QuadMesh m = quadsplit::mesh(square(static_cast<int>(state.range(0))));
  const std::string path = (std::filesystem::temp_directory_path() / "quadsplit_bench_out.msh").string();
  for (auto _ : state) quadsplit::write_mesh(m, path, quadsplit::MeshFormat::Msh41);
  std::filesystem::remove(path);
  state.counters["quads"] = static_cast<double>(m.quads.size());
}
BENCHMARK(BM_WriteMsh)->Arg(250)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
