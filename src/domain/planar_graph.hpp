#pragma once
// The domain as a planar straight-line graph: input loops and leaders as
// edges between deduplicated nodes, its face walks, and what each face is.

#include <cstdint>
#include <string>
#include <vector>

#include "core/work_mesh.hpp"
#include "quadsplit/domain.hpp"

namespace quadsplit::detail {

enum class EdgeKind : std::uint8_t { Loop, Leader, Bridge };

struct GraphEdge {
  NodeId a = 0, b = 0;
  int tag = 0;
  EdgeKind kind = EdgeKind::Loop;
  std::int32_t loop = -1;  ///< input loop index for Loop edges
};

/// Input loops and leaders as a graph over the nodes of a WorkMesh.
struct PlanarGraph {
  std::vector<GraphEdge> edges;
  std::vector<int> loop_ccw;    ///< +1 if the input loop's order is counter-clockwise
  std::vector<int> loop_depth;  ///< number of other loops containing it
  Point lo{}, hi{};             ///< bounding box of all nodes
};

/// Builds the graph, deduplicating nodes by exact coordinates, and validates
/// it: finite coordinates, no zero-length edge, loops of >= 3 nodes that do
/// not touch themselves or each other, no duplicate edge, no two edges that
/// cross or touch except at a shared end. Throws InputError.
PlanarGraph build_planar_graph(const Domain& domain, WorkMesh& work);

/// Half-edge h of edge e runs a->b for h = 2e and b->a for h = 2e+1.
inline NodeId he_origin(const PlanarGraph& g, std::int32_t h) {
  const GraphEdge& e = g.edges[h >> 1];
  return (h & 1) ? e.b : e.a;
}
inline NodeId he_dest(const PlanarGraph& g, std::int32_t h) {
  const GraphEdge& e = g.edges[h >> 1];
  return (h & 1) ? e.a : e.b;
}

/// The closed walks of half-edges that bound the faces (face on the left).
struct FaceWalks {
  std::vector<std::vector<std::int32_t>> walks;  ///< half-edge ids in order
  std::vector<std::int32_t> walk_of;             ///< walk of each half-edge
};

/// Traces every face walk of the graph (exact angular order at each node).
FaceWalks trace_face_walks(const PlanarGraph& g, const WorkMesh& work);

/// What each walk is: the outer walk of a bounded face, or an inner walk (a
/// component's outside) owned by the face that contains it; which faces are
/// part of the domain.
struct FaceClasses {
  std::vector<std::uint8_t> inner;     ///< per walk
  std::vector<std::int32_t> owner;     ///< per walk: the bounded walk of its face (itself if bounded, -1 unbounded)
  std::vector<std::uint8_t> in_domain; ///< per walk: its face is meshed
};

/// Classifies walks and checks leaders and hole points. Throws InputError.
FaceClasses classify_faces(const PlanarGraph& g, const WorkMesh& work, const FaceWalks& fw,
                           const std::vector<Point>& hole_points);

/// Joins every inner walk of a domain face to its outer walk by bridge edges
/// (with nodes on them), chosen short and visible; adds them to the graph.
/// threads > 1 (0: every core) searches the candidates on that many threads
/// (the same bridges for every count).
void bridge_inner_walks(PlanarGraph& g, WorkMesh& work, const FaceWalks& fw,
                        const FaceClasses& fc, int threads = 1);

/// True if p is inside the closed walk (even-odd crossing rule, exact); p
/// must not lie on the walk.
bool point_in_walk(const PlanarGraph& g, const WorkMesh& work,
                   const std::vector<std::int32_t>& walk, const Point& p);

/// Index within the walk of its lexicographically smallest node's first occurrence.
std::size_t lowest_occurrence(const PlanarGraph& g, const WorkMesh& work,
                              const std::vector<std::int32_t>& walk);

/// Signed area enclosed by a walk (positive when counter-clockwise).
double walk_area(const PlanarGraph& g, const WorkMesh& work, const std::vector<std::int32_t>& walk);

/// A short description of a point for messages: "(x, y)".
std::string describe(const Point& p);

}  // namespace quadsplit::detail
