#pragma once
// Quad insertion at a flat input vertex: an input vertex of 150-180 degrees
// (or any input vertex whose angle over its quad count exceeds 150) that
// lies in too few quads gives each of them a corner above 150 degrees, and
// no node move can change that (input nodes are fixed, the quad's angle
// there is the domain's). A new interior node gives the vertex one more quad.

#include <cstddef>

#include "core/work_mesh.hpp"

namespace quadsplit::detail {

struct FlatInsertStats {
  std::size_t candidates = 0;  ///< input-vertex corners above 150 degrees (sine below 0.5)
  std::size_t moves = 0;       ///< insertions kept (a chain of two counts as two)
  std::size_t nodes = 0;       ///< interior nodes added
};

/// For every corner k of a quad Q = (b, p, q, r) at a fixed node b whose
/// sine is below 0.5: the hexagon of Q and its neighbour across q-r
/// (r, q, s, t), or across p-q (the mirror), gets a new node n and becomes
/// three quads (b, p, q, n), (q, s, t, n), (t, r, b, n): b gains a quad,
/// t gains one, r loses one, n has three. If r is then a fixed node in one
/// quad with a corner above 150 degrees (it had two quads), the same
/// insertion is made once more at r, away from b (r back to its count, the
/// hexagon's far node gains one). n and the hexagons' free nodes are then
/// placed by a compass search on the worst quality of their quads (with the
/// edge floor, core/edge_floor.hpp). Of the four options (two sides, alone
/// or chained) the one with the fewest quads below 0.5 at the touched nodes,
/// then the fewest irregular interior nodes, then the highest worst is
/// taken; it is kept only if every quad at the touched nodes is valid, fewer
/// of them are below 0.5, their worst scaled Jacobian is not lower, and at
/// most `max_irregular` more interior nodes are irregular; otherwise the
/// mesh is restored exactly. No edge between two
/// input nodes is removed, no input node moves, so the mesh minimum never
/// drops. A mesh without candidates costs one pass over its quads.
FlatInsertStats insert_at_flat_vertices(WorkMesh& work, int max_irregular = 3);

}  // namespace quadsplit::detail
