// Prints the float judge's replica of qmcheck's per-quad values for many
// quads, for tests/float_judge/check_float_judge.py to compare with numpy
// bit for bit:  float_judge_values COUNT SEED
// One line per quad: the 8 coordinates, the area and the 4 corner scaled
// Jacobians, all as C99 hex floats, then 1 or 0 for float_quad_ok.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "check/float_judge.hpp"

namespace {

// splitmix64: the same sequence on every platform.
std::uint64_t next(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}
double uniform(std::uint64_t& s) { return static_cast<double>(next(s) >> 11) * 0x1.0p-53; }

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: float_judge_values COUNT SEED\n");
    return 2;
  }
  const long count = std::atol(argv[1]);
  std::uint64_t s = std::strtoull(argv[2], nullptr, 10);
  const double offsets[] = {0.0, 1e6, -2e6, 1e8, 3.7e5};
  const double sizes[] = {1.0, 1e-2, 1e-4, 1e-6, 1e3};
  for (long n = 0; n < count; ++n) {
    const double off = offsets[next(s) % 5];
    const double h = sizes[next(s) % 5];
    const double cx = off + h * uniform(s), cy = off - h * uniform(s);
    std::array<quadsplit::Point, 4> p;
    for (int i = 0; i < 4; ++i) {
      // a jittered square, sometimes folded, sometimes nearly degenerate
      const double jitter = (next(s) % 3 == 0) ? 1.0 : 0.05;
      const double a = 1.5707963267948966 * i + jitter * (uniform(s) - 0.5);
      const double r = h * (0.5 + uniform(s)) * ((next(s) % 50 == 0) ? 1e-9 : 1.0);
      p[static_cast<std::size_t>(i)] = {cx + r * std::cos(a), cy + r * std::sin(a)};
    }
    for (const auto& q : p) std::printf("%a %a ", q.x, q.y);
    std::printf("%a", quadsplit::detail::float_quad_area(p));
    for (int i = 0; i < 4; ++i) std::printf(" %a", quadsplit::detail::float_corner_sj(p, i));
    std::printf(" %d\n", quadsplit::detail::float_quad_ok(p) ? 1 : 0);
  }
  return 0;
}
