// CPU time of each quality stage (clean-up, smoothing, optimisation) on a
// .poly domain, split once without them:
//   build/bench/quadsplit_quality_timing INPUT.poly [repeats]
// Prints per stage the best CPU seconds over the repeats, its moves and the
// minimum scaled Jacobian before and after. CPU time, not wall time, so the
// figures hold on a loaded machine.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "cleanup/topological_cleanup.hpp"
#include "core/work_mesh.hpp"
#include "quadsplit/quadsplit.hpp"
#include "smooth/node_rings.hpp"
#include "smooth/quality_optimization.hpp"
#include "smooth/quality_stages.hpp"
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

template <class F>
void stage(const char* name, const quadsplit::detail::WorkMesh& input, int repeats, F&& run) {
  double best = INFINITY;
  std::size_t moves = 0;
  double after = 0.0;
  for (int r = 0; r < repeats; ++r) {
    quadsplit::detail::WorkMesh w = input;
    const double t0 = cpu_seconds();
    moves = run(w);
    best = std::min(best, cpu_seconds() - t0);
    after = quadsplit::detail::min_scaled_jacobian(w);
  }
  std::printf("%-60s %9.4f s cpu %10zu moves  min SJ %.4f -> %.4f\n", name, best, moves,
              quadsplit::detail::min_scaled_jacobian(input), after);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s INPUT.poly [repeats]\n", argv[0]);
    return 2;
  }
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  quadsplit::MeshOptions split_only;
  split_only.smooth_sweeps = 0;
  split_only.cleanup = false;
  const quadsplit::QuadMesh split = quadsplit::mesh(quadsplit::read_poly(argv[1]), split_only);
  const quadsplit::detail::WorkMesh work = to_work(split);
  std::printf("%s: %zu quads, %zu nodes\n", argv[1], split.quads.size(), split.nodes.size());
  using namespace quadsplit::detail;
  stage("min SJ pass (reference)", work, repeats,
        [](WorkMesh& w) { return static_cast<std::size_t>(min_scaled_jacobian(w) > 0.5); });
  stage("cleanup", work, repeats, [](WorkMesh& w) {
    const CleanupStats s = topological_cleanup(w);
    return s.collapses + s.swaps;
  });
  stage("rings", work, repeats, [](WorkMesh& w) { return static_cast<std::size_t>(NodeRings(w).max_ring); });
  for (SweepKind kind : {SweepKind::laplace, SweepKind::angle}) {
    stage(kind == SweepKind::laplace ? "rings+smooth:laplace" : "rings+smooth:angle", work, repeats,
          [kind](WorkMesh& w) {
            const NodeRings rings(w);
            SweepOptions o;
            o.kind = kind;
            o.sweeps = quadsplit::MeshOptions{}.smooth_sweeps;
            o.tolerance = kSmoothTolerance;
            return smoothing_sweeps(w, rings, o).moves;
          });
  }
  stage("rings+optimize", work, repeats, [](WorkMesh& w) {
    const NodeRings rings(w);
    return optimize_worst_quality(w, rings, kOptimizeSweeps, kOptimizeTarget).moves;
  });
  stage("default smoothing (smooth:laplace + optimize, no cleanup)", work, repeats, [](WorkMesh& w) {
    quadsplit::MeshOptions o;
    o.cleanup = false;
    std::size_t moves = 0;
    for (const auto& s : improve_quality(w, o)) moves += s.moves;
    return moves;
  });
  stage("all default stages", work, repeats, [](WorkMesh& w) {
    std::size_t moves = 0;
    for (const auto& s : improve_quality(w, quadsplit::MeshOptions{})) moves += s.moves;
    return moves;
  });
  return 0;
}
