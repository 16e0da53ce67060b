#pragma once
// Boundary fans: an input vertex whose interior angle is near 180 degrees
// but which lies in a single quad gives that quad a corner above 150
// degrees. An edge rotation next to it hands the vertex a second quad.

#include <cstddef>

#include "core/work_mesh.hpp"

namespace quadsplit::detail {

struct BoundaryFanStats {
  std::size_t candidates = 0;  ///< boundary vertices in one quad with a corner above the limit
  std::size_t moves = 0;       ///< rotations kept
  std::size_t irregular_blocked = 0;  ///< rotations not tried: more irregular interior nodes
};

/// For every non-free node b that lies in exactly one quad (b, p, q, r) with
/// a corner there above 150 degrees (sine below 0.5): tries the rotations of
/// the quad's two inner edges q-r and p-q that make b a corner of both new
/// quads (hexagon b, p, q, s, t, r -> (b, p, q, s), (s, t, r, b), and the
/// mirror one). After the rewrite the free nodes of the hexagon are polished
/// (cleanup/local_polish.hpp). A rotation is kept only if every quad at those
/// nodes and the two new quads are valid, their worst scaled Jacobian does
/// not drop, no more of them are below 0.5, and either the worst rises or
/// fewer are below 0.5; and the
/// number of irregular interior nodes among the four whose quad count changes
/// does not grow. No boundary or input node moves, so the mesh minimum never
/// drops. A mesh without candidates costs one pass over its quads.
BoundaryFanStats boundary_fans(WorkMesh& work);

}  // namespace quadsplit::detail
