#include "smooth/laplacian_smoothing.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/convex_quad.hpp"
#include "smooth/quad_adjacency.hpp"

namespace quadsplit::detail {
namespace {

// Smallest clearance of the quads around v, or -1 if one is not strictly convex.
double quads_clearance(const WorkMesh& work, const QuadAdjacency& adj, NodeId v) {
  double m = INFINITY;
  for (std::int32_t k = adj.quad_start[v]; k < adj.quad_start[v + 1]; ++k) {
    const Quad& q = work.quads[adj.quads[k]];
    const Point &a = work.pts[q[0]], &b = work.pts[q[1]], &c = work.pts[q[2]], &d = work.pts[q[3]];
    if (!strictly_convex(a, b, c, d)) return -1.0;
    m = std::min(m, quad_clearance(a, b, c, d));
  }
  return m;
}

}  // namespace

SmoothStats smooth_laplacian(WorkMesh& work, int sweeps, double relaxation) {
  SmoothStats stats;
  if (sweeps <= 0 || work.quads.empty()) return stats;
  const QuadAdjacency adj(work);
  const std::size_t nv = work.size();
  for (int s = 0; s < sweeps; ++s) {
    for (std::size_t v = 0; v < nv; ++v) {
      if (work.fixed[v]) continue;
      const std::int32_t b = adj.nbr_start[v], e = adj.nbr_start[v + 1];
      if (b == e) continue;
      double sx = 0, sy = 0;
      for (std::int32_t k = b; k < e; ++k) {
        sx += work.pts[adj.nbrs[k]].x;
        sy += work.pts[adj.nbrs[k]].y;
      }
      const Point old = work.pts[v];
      // A move must keep the quads convex and no closer to slivers than
      // they were (or than the mesh's clearance); the old clearance is only
      // needed when the new one is below the mesh's.
      double floor = -1.0;
      double dx = relaxation * (sx / (e - b) - old.x);
      double dy = relaxation * (sy / (e - b) - old.y);
      bool moved = false;
      for (int attempt = 0; attempt < 3 && !moved; ++attempt, dx *= 0.5, dy *= 0.5) {
        work.pts[v] = {old.x + dx, old.y + dy};
        const double after = quads_clearance(work, adj, static_cast<NodeId>(v));
        if (after < 0.0) continue;
        if (after >= work.clearance) {
          moved = true;
        } else {
          if (floor < 0.0) {
            work.pts[v] = old;
            floor = std::min(work.clearance, quads_clearance(work, adj, static_cast<NodeId>(v)));
            work.pts[v] = {old.x + dx, old.y + dy};
          }
          moved = after >= floor;
        }
      }
      if (moved) {
        ++stats.moves;
      } else {
        work.pts[v] = old;
        ++stats.refused;
      }
    }
    ++stats.sweeps;
  }
  return stats;
}

}  // namespace quadsplit::detail
