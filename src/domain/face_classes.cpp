// Which face walks bound what, and which faces belong to the domain.

#include <algorithm>
#include <cmath>

#include "core/union_find.hpp"
#include "domain/planar_graph.hpp"
#include "geometry/wedge.hpp"
#include "quadsplit/errors.hpp"

namespace quadsplit::detail {
namespace {

struct Box {
  double x0, y0, x1, y1;
  bool contains(const Point& p) const { return p.x > x0 && p.x < x1 && p.y > y0 && p.y < y1; }
};

// A walk is inner (the outside of a component) if, at its lowest-leftmost
// node, some occurrence's wedge contains the direction (-1, 0): nothing of
// the component lies further left, so that direction leaves into the face
// around the component.
bool is_inner_walk(const PlanarGraph& g, const WorkMesh& work, const std::vector<std::int32_t>& walk) {
  const std::size_t low = lowest_occurrence(g, work, walk);
  const NodeId v = he_origin(g, walk[low]);
  const Point& p = work.pts[v];
  const Point left{p.x - 1.0 - std::fabs(p.x), p.y};
  const std::size_t n = walk.size();
  for (std::size_t j = 0; j < n; ++j) {
    if (he_origin(g, walk[j]) != v) continue;
    const Point& a = work.pts[he_origin(g, walk[(j + n - 1) % n])];
    const Point& b = work.pts[he_dest(g, walk[j])];
    if (in_wedge(a, p, b, left)) return true;
  }
  return false;
}

}  // namespace

FaceClasses classify_faces(const PlanarGraph& g, const WorkMesh& work, const FaceWalks& fw,
                           const std::vector<Point>& hole_points) {
  const std::size_t nw = fw.walks.size();
  FaceClasses fc;
  fc.inner.resize(nw);
  fc.owner.assign(nw, -1);
  fc.in_domain.assign(nw, 0);

  UnionFind components(static_cast<int>(work.size()));
  for (const GraphEdge& e : g.edges) components.unite(e.a, e.b);

  std::vector<Box> box(nw);
  std::vector<double> area(nw);
  std::vector<std::int32_t> bounded;
  for (std::size_t w = 0; w < nw; ++w) {
    const auto& walk = fw.walks[w];
    Box b{INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (std::int32_t h : walk) {
      const Point& p = work.pts[he_origin(g, h)];
      b = {std::min(b.x0, p.x), std::min(b.y0, p.y), std::max(b.x1, p.x), std::max(b.y1, p.y)};
    }
    box[w] = b;
    area[w] = walk_area(g, work, walk);
    fc.inner[w] = is_inner_walk(g, work, walk) ? 1 : 0;
    if (!fc.inner[w]) {
      fc.owner[w] = static_cast<std::int32_t>(w);
      bounded.push_back(static_cast<std::int32_t>(w));
    }
  }
  // The smallest bounded walk containing p (of a component other than `comp`).
  auto smallest_containing = [&](const Point& p, int comp) {
    std::int32_t best = -1;
    for (std::int32_t w : bounded) {
      if (!box[w].contains(p)) continue;
      if (comp >= 0 && components.find(he_origin(g, fw.walks[w][0])) == comp) continue;
      if (best >= 0 && area[w] >= area[best]) continue;
      if (point_in_walk(g, work, fw.walks[w], p)) best = w;
    }
    return best;
  };
  for (std::size_t w = 0; w < nw; ++w) {
    if (!fc.inner[w]) continue;
    const NodeId v = he_origin(g, fw.walks[w][lowest_occurrence(g, work, fw.walks[w])]);
    fc.owner[w] = smallest_containing(work.pts[v], components.find(v));
  }
  // A bounded face is meshed if it lies inside a loop of even depth (an outer
  // boundary) or outside a loop of odd depth (a hole), judged at a loop edge.
  for (std::int32_t w : bounded) {
    bool decided = false;
    for (std::int32_t h : fw.walks[w]) {
      const GraphEdge& e = g.edges[h >> 1];
      if (e.kind != EdgeKind::Loop) continue;
      const bool along_ccw = ((h & 1) == 0) == (g.loop_ccw[e.loop] > 0);
      const bool outer_boundary = g.loop_depth[e.loop] % 2 == 0;
      fc.in_domain[w] = along_ccw == outer_boundary ? 1 : 0;
      decided = true;
      break;
    }
    if (!decided)
      throw InputError("leaders enclose a region by themselves near " +
                           describe(work.pts[he_origin(g, fw.walks[w][0])]) +
                           "; give a closed chain as a loop, not as leaders",
                       "");
  }
  for (std::size_t w = 0; w < nw; ++w)
    if (fc.inner[w]) fc.in_domain[w] = fc.owner[w] >= 0 ? fc.in_domain[fc.owner[w]] : 0;

  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    if (g.edges[e].kind != EdgeKind::Leader) continue;
    if (!fc.in_domain[fw.walk_of[2 * e]] || !fc.in_domain[fw.walk_of[2 * e + 1]])
      throw InputError("a leader edge at " + describe(work.pts[g.edges[e].a]) + "-" +
                           describe(work.pts[g.edges[e].b]) +
                           " lies outside the meshed region (in a hole or outside the outer boundary); "
                           "move or remove it",
                       "");
  }
  for (std::size_t k = 0; k < hole_points.size(); ++k) {
    const std::int32_t w = smallest_containing(hole_points[k], -1);
    if (w < 0)
      throw InputError("hole point " + describe(hole_points[k]) +
                           " lies outside every loop, not in a hole; remove it or fix the loops",
                       "hole " + std::to_string(k + 1));
    if (fc.in_domain[w])
      throw InputError("hole point " + describe(hole_points[k]) +
                           " lies inside the meshed region, not in a hole; remove it or fix the loops",
                       "hole " + std::to_string(k + 1));
  }
  return fc;
}

}  // namespace quadsplit::detail
