// Streaming speed of every mesh writer on a warped structured grid of 10^6
// quads (and 10^4 for the picture formats' small case):
//   build/bench/quadsplit_bench --benchmark_filter=BM_Write
// (BM_WriteMsh41Threads/1000/T: the MSH 4.1 text formatted in T threads.)
// Output goes to a stream that only counts bytes, so the figures are the
// writers' own cost (formatting and buffering), not the disk's.
#include <benchmark/benchmark.h>

#include <cmath>
#include <ostream>
#include <streambuf>

#include "quadsplit/quadsplit.hpp"

namespace {

/// Discards everything, counting the bytes.
class CountingBuffer : public std::streambuf {
 public:
  std::size_t bytes = 0;

 protected:
  std::streamsize xsputn(const char*, std::streamsize n) override {
    bytes += static_cast<std::size_t>(n);
    return n;
  }
  int_type overflow(int_type c) override {
    if (c != traits_type::eof()) ++bytes;
    return traits_type::not_eof(c);
  }
};

/// nx-by-ny grid, smoothly warped, tagged sides and a leader down the middle.
quadsplit::QuadMesh grid(int nx, int ny) {
  quadsplit::QuadMesh m;
  const auto id = [nx](int i, int j) { return static_cast<std::int32_t>(j * (nx + 1) + i); };
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      m.nodes.push_back({i + 0.25 * std::sin(0.9 * j) + 0.01 * i * j / nx, j + 0.25 * std::sin(0.7 * i)});
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  }
  for (int i = 0; i < nx; ++i) m.boundary_edges.push_back({id(i, 0), id(i + 1, 0), 1});
  for (int j = 0; j < ny; ++j) m.boundary_edges.push_back({id(nx, j), id(nx, j + 1), 2});
  for (int i = nx; i > 0; --i) m.boundary_edges.push_back({id(i, ny), id(i - 1, ny), 3});
  for (int j = ny; j > 0; --j) m.boundary_edges.push_back({id(0, j), id(0, j - 1), 4});
  for (int j = 0; j < ny; ++j) m.leader_edges.push_back({id(nx / 2, j), id(nx / 2, j + 1), 10});
  m.tag_names = {{1, "bottom"}, {2, "right"}, {3, "top"}, {10, "cut"}};
  return m;
}

const quadsplit::QuadMesh& mesh_of(int side) {
  static const quadsplit::QuadMesh small = grid(100, 100);
  static const quadsplit::QuadMesh large = grid(1000, 1000);
  return side == 100 ? small : large;
}

template <typename Write>
void run(benchmark::State& state, Write write) {
  const quadsplit::QuadMesh& m = mesh_of(static_cast<int>(state.range(0)));
  CountingBuffer buffer;
  std::ostream out(&buffer);
  for (auto _ : state) write(m, out);
  state.counters["quads"] = static_cast<double>(m.quads.size());
  state.counters["MB_per_file"] = static_cast<double>(buffer.bytes) / 1e6 / static_cast<double>(state.iterations());
  state.counters["quads_per_s"] =
      benchmark::Counter(static_cast<double>(m.quads.size()), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_WriteMsh41(benchmark::State& s) { run(s, [](const auto& m, auto& o) { quadsplit::write_msh41(m, o); }); }
// Second argument: formatting threads (the same bytes for every count).
void BM_WriteMsh41Threads(benchmark::State& s) {
  const int threads = static_cast<int>(s.range(1));
  run(s, [threads](const auto& m, auto& o) { quadsplit::write_msh41(m, o, threads); });
}
void BM_WriteMsh22Threads(benchmark::State& s) {
  const int threads = static_cast<int>(s.range(1));
  run(s, [threads](const auto& m, auto& o) { quadsplit::write_msh22(m, o, threads); });
}
void BM_WriteMsh41Binary(benchmark::State& s) {
  run(s, [](const auto& m, auto& o) { quadsplit::write_msh41_binary(m, o); });
}
void BM_WriteMsh22(benchmark::State& s) { run(s, [](const auto& m, auto& o) { quadsplit::write_msh22(m, o); }); }
void BM_WriteVtu(benchmark::State& s) { run(s, [](const auto& m, auto& o) { quadsplit::write_vtu(m, o); }); }
void BM_WriteVtkLegacy(benchmark::State& s) {
  run(s, [](const auto& m, auto& o) { quadsplit::write_vtk_legacy(m, o); });
}
void BM_WriteAbaqus(benchmark::State& s) { run(s, [](const auto& m, auto& o) { quadsplit::write_abaqus(m, o); }); }
void BM_WriteSvg(benchmark::State& s) { run(s, [](const auto& m, auto& o) { quadsplit::write_svg(m, o); }); }
void BM_WritePng(benchmark::State& s) { run(s, [](const auto& m, auto& o) { quadsplit::write_png(m, o); }); }

BENCHMARK(BM_WriteMsh41)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteMsh41Threads)->Args({1000, 1})->Args({1000, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WriteMsh22Threads)->Args({1000, 1})->Args({1000, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WriteMsh41Binary)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteMsh22)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteVtu)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteVtkLegacy)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteAbaqus)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteSvg)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WritePng)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace
