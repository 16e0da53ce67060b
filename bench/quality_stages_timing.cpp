// CPU time of each quality stage (clean-up, smoothing, optimisation) on a
// .poly domain, split once without them:
//   build/bench/quadsplit_quality_timing INPUT.poly [repeats] [threads] [stage name part]
// Prints per stage the best CPU seconds and the best wall seconds over the
// repeats, its moves and the minimum scaled Jacobian before and after. With
// threads > 1 (0 = every core) the wall time is what shrinks; CPU time
// holds on a loaded machine.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <chrono>
#include <ctime>
#include <string>
#include <vector>

#include "cleanup/topological_cleanup.hpp"
#include "core/work_mesh.hpp"
#include "quadsplit/quadsplit.hpp"
#include "smooth/node_rings.hpp"
#include "smooth/quality_optimization.hpp"
#include "smooth/quality_stages.hpp"
#include "smooth/ring_quality.hpp"
#include "smooth/smoothing_sweeps.hpp"

namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The split mesh as a work mesh: input (boundary and leader) nodes fixed.
quadsplit::detail::WorkMesh to_work(const quadsplit::QuadMesh& m) {
  quadsplit::detail::WorkMesh w;
  std::vector<std::uint8_t> fixed(m.nodes.size(), 0);
  for (const auto& e : m.boundary_edges) fixed[e.a] = fixed[e.b] = 1;
  for (const auto& e : m.leader_edges) fixed[e.a] = fixed[e.b] = 1;
  double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    w.add_node(m.nodes[i], 0.0, fixed[i] != 0, 4);
    lo_x = std::min(lo_x, m.nodes[i].x), hi_x = std::max(hi_x, m.nodes[i].x);
    lo_y = std::min(lo_y, m.nodes[i].y), hi_y = std::max(hi_y, m.nodes[i].y);
  }
  w.clearance = 2e-8 * std::hypot(hi_x - lo_x, hi_y - lo_y);
  for (const auto& q : m.quads) w.quads.push_back({q[0], q[1], q[2], q[3]});
  return w;
}

const char* g_only = nullptr;  // run only the stages whose name contains this

template <class F>
void stage(const char* name, const quadsplit::detail::WorkMesh& input, int repeats, F&& run) {
  if (g_only && !std::strstr(name, g_only)) return;
  double best = INFINITY, best_wall = INFINITY;
  std::size_t moves = 0;
  double after = 0.0;
  for (int r = 0; r < repeats; ++r) {
    quadsplit::detail::WorkMesh w = input;
    const double t0 = cpu_seconds();
    const auto w0 = std::chrono::steady_clock::now();
    moves = run(w);
    best_wall = std::min(best_wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
    best = std::min(best, cpu_seconds() - t0);
    after = quadsplit::detail::min_scaled_jacobian(w);
  }
  std::printf("%-60s %9.4f s cpu %9.4f s wall %10zu moves  min SJ %.4f -> %.4f\n", name, best, best_wall, moves,
              quadsplit::detail::min_scaled_jacobian(input), after);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s INPUT.poly [repeats] [threads] [stage name part]\n", argv[0]);
    return 2;
  }
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  const int threads = argc > 3 ? std::max(0, std::atoi(argv[3])) : 1;
  if (argc > 4) g_only = argv[4];
  quadsplit::MeshOptions split_only;
  split_only.smooth_sweeps = 0;
  split_only.cleanup = false;
  const quadsplit::QuadMesh split = quadsplit::mesh(quadsplit::read_poly(argv[1]), split_only);
  const quadsplit::detail::WorkMesh work = to_work(split);
  std::printf("%s: %zu quads, %zu nodes, %d threads\n", argv[1], split.quads.size(), split.nodes.size(), threads);
  {
    const quadsplit::detail::NodeRings r(work, threads);
    std::printf("sweep order: %zu blocks of %d nodes, %zu inner nodes, %zu seam nodes in %d colours\n", r.blocks(),
                quadsplit::detail::NodeRings::kBlockNodes, r.inner_nodes.size(), r.colour_nodes.size(), r.colours());
  }
  using namespace quadsplit::detail;
  stage("min SJ pass (reference)", work, repeats,
        [threads](WorkMesh& w) { return static_cast<std::size_t>(min_scaled_jacobian(w, threads) > 0.5); });
  stage("quad_qualities", work, repeats,
        [threads](WorkMesh& w) { return static_cast<std::size_t>(quad_qualities(w, threads).size()); });
  stage("cleanup", work, repeats, [threads](WorkMesh& w) {
    const CleanupStats s = topological_cleanup(w, 3, -2.0, {}, threads);
    return s.collapses + s.swaps;
  });
  stage("rings (with colouring)", work, repeats,
        [threads](WorkMesh& w) { return static_cast<std::size_t>(NodeRings(w, threads).colours()); });
  for (SweepKind kind : {SweepKind::laplace, SweepKind::angle}) {
    stage(kind == SweepKind::laplace ? "rings+smooth:laplace" : "rings+smooth:angle", work, repeats,
          [kind, threads](WorkMesh& w) {
            const NodeRings rings(w, threads);
            SweepOptions o;
            o.kind = kind;
            o.threads = threads;
            o.sweeps = quadsplit::MeshOptions{}.smooth_sweeps;
            o.tolerance = kSmoothTolerance;
            return smoothing_sweeps(w, rings, o).moves;
          });
  }
  stage("rings+optimize", work, repeats, [threads](WorkMesh& w) {
    const NodeRings rings(w, threads);
    return optimize_worst_quality(w, rings, kOptimizeSweeps, kOptimizeTarget, nullptr, threads).moves;
  });
  stage("default smoothing (smooth:laplace + optimize, no cleanup)", work, repeats, [threads](WorkMesh& w) {
    quadsplit::MeshOptions o;
    o.cleanup = false;
    o.threads = threads;
    std::size_t moves = 0;
    for (const auto& s : improve_quality(w, o)) moves += s.moves;
    return moves;
  });
  stage("all default stages", work, repeats, [threads](WorkMesh& w) {
    quadsplit::MeshOptions o;
    o.threads = threads;
    std::size_t moves = 0;
    for (const auto& s : improve_quality(w, o)) moves += s.moves;
    return moves;
  });
  return 0;
}
