#include "io/poly_planar.hpp"

#include <algorithm>

#include "geometry/predicates.hpp"

namespace quadsplit::detail::poly {

PlanarGraph::PlanarGraph(const std::vector<Point>& points, const std::vector<std::pair<int, int>>& edges)
    : points_(points), edges_(edges) {
  const int half_edges = 2 * static_cast<int>(edges.size());
  next_.assign(half_edges, -1);
  prev_.assign(half_edges, -1);
  first_out_.assign(points.size(), -1);
  degree_.assign(points.size(), 0);
  // Group outgoing half-edges by origin (counting sort), then sort each group by angle.
  std::vector<int> start(points.size() + 1, 0);
  for (int h = 0; h < half_edges; ++h) ++start[origin(h) + 1];
  for (std::size_t v = 0; v < points.size(); ++v) start[v + 1] += start[v];
  std::vector<int> order(half_edges);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int h = 0; h < half_edges; ++h) order[fill[origin(h)]++] = h;
  for (int v = 0; v < vertex_count(); ++v) {
    const auto begin = order.begin() + start[v], end = order.begin() + start[v + 1];
    const Point& o = points[v];
    std::sort(begin, end, [&](int l, int r) { return angle_less(o, points[target(l)], points[target(r)]); });
    const int n = start[v + 1] - start[v];
    degree_[v] = n;
    if (n == 0) continue;
    first_out_[v] = *begin;
    for (int k = 0; k < n; ++k) {
      const int h = begin[k];
      next_[h] = begin[(k + 1) % n];
      prev_[h] = begin[(k + n - 1) % n];
    }
  }
}

void PlanarGraph::unlink(int h) {
  const int v = origin(h);
  if (--degree_[v] == 0) {
    first_out_[v] = -1;
    return;
  }
  next_[prev_[h]] = next_[h];
  prev_[next_[h]] = prev_[h];
  if (first_out_[v] == h) first_out_[v] = next_[h];
}

void PlanarGraph::remove_edge(int e) {
  unlink(2 * e);
  unlink(2 * e + 1);
}

FaceWalks trace_face_walks(const PlanarGraph& graph) {
  FaceWalks walks;
  walks.walk_of.assign(graph.half_edge_count(), -1);
  for (int v = 0; v < graph.vertex_count(); ++v) {
    if (graph.degree(v) == 0) continue;
    const int first = graph.first_out(v);
    int h = first;
    do {
      if (walks.walk_of[h] < 0) {
        for (int k = h; walks.walk_of[k] < 0; k = graph.face_next(k)) walks.walk_of[k] = walks.count;
        ++walks.count;
      }
      h = graph.ccw_next(h);
    } while (h != first);
  }
  return walks;
}

}  // namespace quadsplit::detail::poly
