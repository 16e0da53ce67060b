#include "smooth/quality_optimization.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/convex_quad.hpp"
#include "quadsplit/quality.hpp"
#include "smooth/quad_adjacency.hpp"

namespace quadsplit::detail {
namespace {

// Worst scaled Jacobian of the quads around v, or -1 if one of them is not
// strictly convex or closer to a sliver than the clearance.
double local_quality(const WorkMesh& work, const QuadAdjacency& adj, NodeId v) {
  double worst = 2.0;
  for (std::int32_t k = adj.quad_start[v]; k < adj.quad_start[v + 1]; ++k) {
    const Quad& q = work.quads[adj.quads[k]];
    const Point &a = work.pts[q[0]], &b = work.pts[q[1]], &c = work.pts[q[2]], &d = work.pts[q[3]];
    if (!strictly_convex(a, b, c, d) || quad_clearance(a, b, c, d) <= work.clearance) return -1.0;
    worst = std::min(worst, scaled_jacobian({a, b, c, d}));
  }
  return worst;
}

double shortest_edge(const WorkMesh& work, const QuadAdjacency& adj, NodeId v) {
  double m = INFINITY;
  const Point& p = work.pts[v];
  for (std::int32_t k = adj.nbr_start[v]; k < adj.nbr_start[v + 1]; ++k) {
    const Point& q = work.pts[adj.nbrs[k]];
    m = std::min(m, std::sqrt((q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y)));
  }
  return m;
}

}  // namespace

OptimizeStats optimize_worst_quality(WorkMesh& work, int sweeps, double target) {
  OptimizeStats stats;
  if (sweeps <= 0 || work.quads.empty()) return stats;
  const QuadAdjacency adj(work);
  constexpr double kDirs[8][2] = {{1, 0}, {0.7071067811865476, 0.7071067811865476}, {0, 1},
                                  {-0.7071067811865476, 0.7071067811865476}, {-1, 0},
                                  {-0.7071067811865476, -0.7071067811865476}, {0, -1},
                                  {0.7071067811865476, -0.7071067811865476}};
  for (int s = 0; s < sweeps; ++s) {
    std::size_t moved = 0;
    for (std::size_t i = 0; i < work.size(); ++i) {
      const auto v = static_cast<NodeId>(i);
      if (work.fixed[v] || adj.quad_start[v] == adj.quad_start[v + 1]) continue;
      double best = local_quality(work, adj, v);
      if (best < 0.0 || best >= target) continue;
      const Point start = work.pts[v];
      Point best_pos = start;
      const double h = shortest_edge(work, adj, v);
      for (double step = 0.25 * h; step > 0.01 * h; step *= 0.5) {
        bool improved = true;
        for (int walk = 0; improved && walk < 4; ++walk) {
          improved = false;
          const Point centre = best_pos;
          for (const auto& d : kDirs) {
            work.pts[v] = {centre.x + step * d[0], centre.y + step * d[1]};
            const double q = local_quality(work, adj, v);
            if (q > best + 1e-9) {
              best = q;
              best_pos = work.pts[v];
              improved = true;
            }
          }
        }
      }
      work.pts[v] = best_pos;
      if (!(best_pos == start)) ++moved;
    }
    stats.moves += moved;
    ++stats.sweeps;
    if (moved == 0) break;
  }
  return stats;
}

}  // namespace quadsplit::detail
