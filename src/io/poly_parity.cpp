#include "io/poly_parity.hpp"

#include <algorithm>
#include <numeric>
#include <tuple>

#include "core/union_find.hpp"
#include "geometry/predicates.hpp"
#include "io/poly_planar.hpp"

namespace quadsplit::detail::poly {
namespace {

/// Exact orientation of a simple loop: at its lowest-leftmost vertex the turn
/// is strictly convex, so orient2d there gives the sign.
bool is_counter_clockwise(const std::vector<Point>& points, const Chain& loop) {
  const std::size_t n = loop.vertices.size();
  const auto lex_less = [&](int l, int r) { return std::tie(points[l].x, points[l].y) < std::tie(points[r].x, points[r].y); };
  const std::size_t i = static_cast<std::size_t>(std::min_element(loop.vertices.begin(), loop.vertices.end(), lex_less) - loop.vertices.begin());
  return orient2d(points[loop.vertices[(i + n - 1) % n]], points[loop.vertices[i]], points[loop.vertices[(i + 1) % n]]) > 0;
}

/// Per face walk: 1 if it lies in the domain. A walk with a loop edge is in the
/// domain on the loop's inner side for an outer boundary (even depth) and on
/// its outer side for a hole; walks of leaders only are in the domain.
std::vector<char> walks_in_domain(const std::vector<Point>& points, const std::vector<std::pair<int, int>>& segments,
                                  const Decomposition& d, const std::vector<int>& depth, const FaceWalks& walks) {
  std::vector<char> in_domain(walks.count, 1);
  for (std::size_t l = 0; l < d.loops.size(); ++l) {
    const Chain& loop = d.loops[l];
    const bool left_is_domain = is_counter_clockwise(points, loop) == (depth[l] % 2 == 0);
    for (std::size_t k = 0; k < loop.segments.size(); ++k) {
      const int s = loop.segments[k];
      const int along = segments[s].first == loop.vertices[k] ? 2 * s : 2 * s + 1;  // runs with the loop
      in_domain[walks.walk_of[along]] = left_is_domain ? 1 : 0;
      in_domain[walks.walk_of[along ^ 1]] = left_is_domain ? 0 : 1;
    }
  }
  return in_domain;
}

using detail::UnionFind;

/// Loop of each segment, -1 for leader segments.
std::vector<int> loop_of_segments(std::size_t segment_count, const Decomposition& d) {
  std::vector<int> loop_of(segment_count, -1);
  for (std::size_t l = 0; l < d.loops.size(); ++l)
    for (int s : d.loops[l].segments) loop_of[s] = static_cast<int>(l);
  return loop_of;
}

/// Per region (indexed by its outer loop): 1 if all its loops are in one
/// connected piece of the segment graph, so no part of it floats inside a face.
std::vector<char> connected_regions(std::size_t point_count, const std::vector<std::pair<int, int>>& segments,
                                    const Decomposition& d, const std::vector<int>& region) {
  UnionFind pieces(static_cast<int>(point_count));
  for (const auto& [a, b] : segments) pieces.unite(a, b);
  std::vector<char> connected(d.loops.size(), 1);
  for (std::size_t l = 0; l < d.loops.size(); ++l) {
    const int outer = region[l];
    if (pieces.find(d.loops[l].vertices.front()) != pieces.find(d.loops[outer].vertices.front()))
      connected[outer] = 0;
  }
  return connected;
}

}  // namespace

std::vector<OddFace> odd_faces(const std::vector<Point>& points, const std::vector<std::pair<int, int>>& segments,
                               const Decomposition& d, const std::vector<int>& depth, const std::vector<int>& region,
                               const std::vector<int>& pieces) {
  const PlanarGraph graph(points, segments);
  const FaceWalks walks = trace_face_walks(graph);
  const std::vector<char> in_domain = walks_in_domain(points, segments, d, depth, walks);
  const std::vector<int> loop_of = loop_of_segments(segments.size(), d);
  const std::vector<char> connected = connected_regions(points.size(), segments, d, region);

  std::vector<OddFace> faces(walks.count);
  std::vector<int> region_of_walk(walks.count, -1);
  for (int h = 0; h < graph.half_edge_count(); ++h) {
    const int w = walks.walk_of[h];
    const int s = h >> 1;
    faces[w].edges += pieces[s];
    faces[w].segments.push_back(s);
    if (loop_of[s] >= 0) region_of_walk[w] = region[loop_of[s]];
  }
  std::vector<OddFace> odd;
  for (int w = 0; w < walks.count; ++w) {
    // Walks of leaders only are left to the mesher (it refuses them).
    if (!in_domain[w] || faces[w].edges % 2 == 0 || region_of_walk[w] < 0 || !connected[region_of_walk[w]])
      continue;
    std::vector<int>& around = faces[w].segments;
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    odd.push_back(std::move(faces[w]));
  }
  return odd;
}

void make_face_walks_even(const std::vector<Point>& points, const std::vector<std::pair<int, int>>& segments,
                          const std::vector<double>& lengths, const Decomposition& d,
                          const std::vector<int>& depth, std::vector<int>& pieces) {
  const PlanarGraph graph(points, segments);
  const FaceWalks walks = trace_face_walks(graph);
  const std::vector<char> in_domain = walks_in_domain(points, segments, d, depth, walks);
  const int free_node = walks.count;  // every walk outside the domain
  const auto node_of = [&](int h) { return in_domain[walks.walk_of[h]] ? walks.walk_of[h] : free_node; };

  std::vector<char> odd(walks.count + 1, 0);
  for (int h = 0; h < graph.half_edge_count(); ++h) odd[node_of(h)] ^= static_cast<char>(pieces[h >> 1] & 1);

  // Spanning forest of the dual graph, longest segments first.
  std::vector<int> order(segments.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int l, int r) { return lengths[l] > lengths[r]; });
  UnionFind components(walks.count + 1);
  std::vector<std::vector<std::pair<int, int>>> tree(walks.count + 1);  // (neighbour node, segment)
  for (int s : order) {
    const int a = node_of(2 * s), b = node_of(2 * s + 1);
    if (a == b || !components.unite(a, b)) continue;
    tree[a].emplace_back(b, s);
    tree[b].emplace_back(a, s);
  }

  // Fix odd walks from the leaves towards the free node (the roots' parity is
  // absorbed outside the domain).
  std::vector<int> parent_segment(walks.count + 1, -1), parent(walks.count + 1, -1), visit;
  std::vector<char> seen(walks.count + 1, 0);
  seen[free_node] = 1;
  visit.push_back(free_node);
  for (std::size_t k = 0; k < visit.size(); ++k)
    for (const auto& [next, s] : tree[visit[k]])
      if (!seen[next]) {
        seen[next] = 1;
        parent[next] = visit[k];
        parent_segment[next] = s;
        visit.push_back(next);
      }
  for (std::size_t k = visit.size(); k-- > 1;) {
    const int node = visit[k];
    if (!odd[node]) continue;
    ++pieces[parent_segment[node]];
    odd[node] = 0;
    odd[parent[node]] ^= 1;
  }
}

}  // namespace quadsplit::detail::poly
