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
  std::size_t evaluations = 0;  ///< quad qualities computed (what the budget counts)
};

/// For each quad Q with checked quality below 0.5 (at most `max_candidates`
/// of them, in quad order; two passes): the rewrites are, for each side of Q
/// shared with a quad N that is not an input edge, the two other diagonals
/// of the hexagon Q + N (an edge rotation, made regardless of valences; a
/// node that loses a quad keeps at least one, an interior one at least
/// three), and no rewrite at all. After a rewrite its hexagon's free nodes
/// (without one: the free corners of Q) are placed by up to three rounds of
/// compass search on the worst quality of their quads; the three rewrites
/// whose result is best are placed again with the free neighbours of those
/// nodes too (the wide placement). Before any placement a screen bounds
/// what it could reach (the quads of the region with no moving corner keep
/// their quality, a corner whose node and neighbours stay keeps its sine)
/// and skips the option if it could neither pay nor beat the best so far.
/// The best option (fewest quads below 0.5 among the quads at the touched
/// nodes, then fewest irregular interior nodes, then the highest worst) is
/// kept only if every such quad is valid, fewer are below 0.5, their worst
/// is not lower and at most `max_irregular` more interior nodes are
/// irregular; otherwise the mesh is restored exactly. The work is bounded by
/// min(max(quads / 8, 64), `max_attempts`) x 4000 quad evaluations (what as
/// many options cost before the screen): a small mesh with many bad quads
/// would otherwise pay seconds. No input node moves and no input edge is
/// removed, so the mesh minimum never drops.
BadQuadRepairStats repair_bad_quads(WorkMesh& work, int max_irregular = 3, std::size_t max_candidates = 256,
                                    std::size_t max_attempts = 1000);

}  // namespace quadsplit::detail
