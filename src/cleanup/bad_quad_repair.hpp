#pragma once
// Repair of the quads left with an angle outside 30-150 degrees (scaled
// Jacobian below 0.5) after the quality stages: a quality-driven edge
// rotation at the bad quad, or a joint re-placement of its free nodes.

#include <cstddef>

#include "core/work_mesh.hpp"

namespace quadsplit::detail {

struct BadQuadRepairStats {
  std::size_t candidates = 0;  ///< quads below 0.5 looked at
  std::size_t moves = 0;       ///< repairs kept
};

/// For each quad Q with checked quality below 0.5 (at most `max_candidates`
/// of them, in quad order; two passes): the options are, for each side of Q
/// shared with a quad N that is not an input edge, the two other diagonals
/// of the hexagon Q + N (an edge rotation, made regardless of valences; a
/// node that loses a quad keeps at least one, an interior one at least
/// three), and no rewrite at all. After the rewrite the hexagon's free nodes
/// (without a rewrite: the free corners of Q and their free neighbours) are
/// placed by three rounds of compass search on the worst quality of their
/// quads. The best option (fewest quads below 0.5 among the quads at the
/// touched nodes, then fewest irregular interior nodes, then the highest
/// worst) is kept only if every such quad is valid, fewer are below 0.5,
/// their worst is not lower and at most `max_irregular` more interior nodes
/// are irregular; otherwise the mesh is restored exactly. The options tried
/// (each a rewrite and a placement) are at most min(max(quads / 8, 64), `max_attempts`)
/// in all, which bounds the cost (about 0.2 ms an option): a small mesh
/// with many quads at sharp corners would otherwise pay seconds. No input node moves
/// and no input edge is removed, so the mesh minimum never drops.
BadQuadRepairStats repair_bad_quads(WorkMesh& work, int max_irregular = 3, std::size_t max_candidates = 256,
                                    std::size_t max_attempts = 1000);

}  // namespace quadsplit::detail
