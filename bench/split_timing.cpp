// CPU and wall time of the meshing stage (domain preparation, then split_all:
// the report's time_s.mesh) on a .poly or .json domain, for 1 and 2 threads:
//   build/bench/quadsplit_split_timing INPUT.poly [repeats] [threads...]
// Prints, per thread count, the best wall and CPU (user + system of the whole
// process) seconds over the repeats, the quads, and a hash of the nodes and
// quads, which must be the same for every thread count. CPU time is the
// steadier figure on a shared machine; the wall-time speed-up of 2 threads is
// only meaningful on an otherwise idle machine.

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "core/work_mesh.hpp"
#include "domain/prepare_domain.hpp"
#include "quadsplit/quadsplit.hpp"
#include "split/recursive_split.hpp"

namespace {

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

std::uint64_t mix(std::uint64_t h, std::uint64_t v) { return (h ^ v) * 0x100000001B3ull; }

std::uint64_t hash_mesh(const quadsplit::detail::WorkMesh& w) {
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (const quadsplit::Point& p : w.pts) {
    std::uint64_t x, y;
    std::memcpy(&x, &p.x, 8);
    std::memcpy(&y, &p.y, 8);
    h = mix(mix(h, x), y);
  }
  for (const auto& q : w.quads)
    for (std::int32_t v : q) h = mix(h, static_cast<std::uint64_t>(v));
  return h;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s INPUT.poly|INPUT.json [repeats] [threads...]\n", argv[0]);
    return 2;
  }
  const quadsplit::Domain d = quadsplit::read_domain(argv[1]);
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  std::vector<int> threads;
  for (int i = 3; i < argc; ++i) threads.push_back(std::atoi(argv[i]));
  if (threads.empty()) threads = {1, 2};
  double cpu1 = 0.0, wall1 = 0.0;
  for (int t : threads) {
    quadsplit::MeshOptions o;
    o.threads = t;
    double best_wall = INFINITY, best_cpu = INFINITY, best_prep = INFINITY;
    std::size_t quads = 0;
    std::uint64_t h = 0;
    for (int r = 0; r < repeats; ++r) {
      const double c0 = cpu_seconds();
      const auto w0 = std::chrono::steady_clock::now();
      quadsplit::detail::WorkMesh work;
      const quadsplit::detail::PreparedDomain prep = quadsplit::detail::prepare_domain(d, work);
      const double prep_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
      quadsplit::detail::split_all(prep.loops, work, o, prep.diagonal);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
      best_prep = std::min(best_prep, prep_wall);
      best_cpu = std::min(best_cpu, cpu_seconds() - c0);
      best_wall = std::min(best_wall, wall);
      quads = work.quads.size();
      h = hash_mesh(work);
    }
    if (t == threads.front()) cpu1 = best_cpu, wall1 = best_wall;
    std::printf("threads %d: prepare + split %.3f s wall (x%.2f; prepare %.3f s), %.3f s cpu (x%.2f), %zu quads, hash %016llx\n",
                t, best_wall, wall1 / best_wall, best_prep, best_cpu, cpu1 / best_cpu, quads,
                static_cast<unsigned long long>(h));
  }
  return 0;
}
