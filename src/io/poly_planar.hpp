#pragma once
// A planar straight-line graph as half-edges with a rotation system (the
// outgoing half-edges of each vertex in counter-clockwise order, from exact
// angle comparisons), for walking faces.

#include <utility>
#include <vector>

#include "quadsplit/domain.hpp"

namespace quadsplit::detail::poly {

// Half-edges: edge e is 2e (a -> b) and 2e+1 (b -> a). Around every vertex
// the live outgoing half-edges form a circular list sorted counter-clockwise
// by direction, so faces can be walked and edges removed in O(1).
class PlanarGraph {
 public:
  /// `points` and `edges` must outlive the graph; edges must not overlap
  /// (no two leave a vertex in the same direction).
  PlanarGraph(const std::vector<Point>& points, const std::vector<std::pair<int, int>>& edges);

  int vertex_count() const { return static_cast<int>(points_.size()); }
  int half_edge_count() const { return 2 * static_cast<int>(edges_.size()); }
  int degree(int v) const { return degree_[v]; }
  int first_out(int v) const { return first_out_[v]; }
  /// Next live outgoing half-edge counter-clockwise around the origin.
  int ccw_next(int h) const { return next_[h]; }
  int origin(int h) const { return (h & 1) ? edges_[h >> 1].second : edges_[h >> 1].first; }
  int target(int h) const { return origin(h ^ 1); }
  const Point& point(int v) const { return points_[v]; }
  /// The half-edge after h along the face on h's left.
  int face_next(int h) const { return prev_[h ^ 1]; }
  void remove_edge(int e);

 private:
  void unlink(int h);

  const std::vector<Point>& points_;
  const std::vector<std::pair<int, int>>& edges_;
  std::vector<int> next_, prev_, first_out_, degree_;
};

/// Face walk of every half-edge: walk_of[h] numbers the face walk on h's
/// left (each closed walk of face_next), over the live edges of `graph`.
struct FaceWalks {
  std::vector<int> walk_of;  ///< per half-edge, -1 for removed edges
  int count = 0;
};
FaceWalks trace_face_walks(const PlanarGraph& graph);

}  // namespace quadsplit::detail::poly
