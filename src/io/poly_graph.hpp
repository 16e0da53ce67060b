#pragma once
// Decomposition of a planar straight-line segment graph into closed loops and
// open leader chains (see decompose()).

#include <utility>
#include <vector>

#include "quadsplit/domain.hpp"

namespace quadsplit::detail::poly {

/// A chain of vertices joined by segments. For a loop, segments[k] joins
/// vertices[k] and vertices[(k + 1) % n]; for a leader, vertices has one
/// more entry than segments and segments[k] joins vertices[k] and vertices[k + 1].
struct Chain {
  std::vector<int> vertices;
  std::vector<int> segments;
};

struct Decomposition {
  std::vector<Chain> loops;    ///< ordered by their first segment in the input
  std::vector<Chain> leaders;  ///< ordered likewise
  /// >= 0 when the decomposition failed: a loop would pass this vertex twice
  /// (boundary loops touching at a point).
  int pinch_vertex = -1;
  int pinch_degree = 0;  ///< loop segments at the pinch vertex
};

/// Splits the graph (vertices `points`, edges `segments` as vertex index
/// pairs; no duplicate edges, no crossings, edges meet only at shared
/// vertices) into loops and leaders:
///  1. repeatedly remove edges with a free end (a vertex of degree 1, or a
///     vertex of an already found loop): they are leader edges;
///  2. remove the bridges of what remains (iterative Tarjan): leader edges;
///  3. in each connected rest (2-edge-connected), the cycle around its outer
///     face is a loop: remove it, its vertices become loop vertices; repeat.
/// Leader edges are then cut into maximal chains at vertices whose leader
/// degree is not 2 and at loop vertices; a chain that closes on itself is
/// cut in two so every leader is open.
/// Loops start at their lowest-numbered segment, in that segment's direction.
Decomposition decompose(const std::vector<Point>& points, const std::vector<std::pair<int, int>>& segments);

}  // namespace quadsplit::detail::poly
