#pragma once
// Topological clean-up of the split mesh: fewer irregular interior nodes
// without lowering the worst element quality.

#include <cstddef>

#include "core/work_mesh.hpp"

namespace quadsplit::detail {

struct CleanupStats {
  std::size_t collapses = 0;  ///< quads removed between two valence-3 nodes
  std::size_t swaps = 0;      ///< edges rotated inside their two quads
  std::size_t removals = 0;   ///< valence-3 interior nodes removed (their three quads become two)
  std::size_t pairs = 0;      ///< pair moves (two rotations made together; also counted in swaps)
  int passes = 0;
};

/// Variants of the move rules (the defaults are the documented ones; the
/// others are alternatives that improve_quality_best_of tries).
struct CleanupRules {
  /// If > 0: every quad above this valence at a free node costs 48 more, so
  /// no move piles quads onto one interior node.
  int high_valence_above = 0;
  /// Pair moves (src/cleanup/pair_moves.hpp) after the rotations of each
  /// pass. Off by default: they lower the irregular share everywhere, but the
  /// smoothers' final minimum moves either way (round_hole 0.858 -> 0.809,
  /// two_holes 0.822 -> 0.847), so only improve_quality_best_of uses them,
  /// where the final mesh is judged.
  bool pair_moves = false;
  /// The pair moves change only free nodes' quad counts.
  bool pair_moves_interior_only = false;
};

/// Up to `passes` passes over the mesh, each in quad order:
/// - diagonal collapse: a quad whose opposite corners a, c are interior nodes
///   of valence 3 is removed and c merged into a (a becomes regular; the
///   other two corners lose an edge, so they must have valence >= 4);
/// - edge rotation: the edge between two quads is replaced by one of the
///   other two diagonals of their hexagon.
/// A move is tried only if it lowers the number of irregular nodes among
/// those it changes, or keeps it and lowers the sum of (valence - 4)^2 (or, for a rotation that keeps it, raises the worst
/// quality by 0.05). After the move the free nodes it touched are relaxed
/// (4 Laplacian steps), and the move is kept only if every quad around them
/// is strictly convex and clear and their worst scaled Jacobian is at least
/// min(its value before, max(0.5, the mesh minimum at the start)); otherwise it is undone.
/// Only interior nodes that are not fixed change (never an input node or
/// input edge), so the mesh minimum scaled Jacobian never drops. Valence-2
/// interior nodes (doublets) cannot occur: two strictly convex quads cannot
/// fill 360 degrees. Dead quads are removed at the end; merged nodes stay
/// in work.pts unused. O(quads) per pass.
/// `mesh_min` is the mesh's minimum scaled Jacobian if known (computed when below -1).
/// `threads` (0 = every core) runs the setup passes of large meshes in
/// ranges; the moves are sequential, so the result is the same for every count.
CleanupStats topological_cleanup(WorkMesh& work, int passes = 3, double mesh_min = -2.0,
                                 const CleanupRules& rules = {}, int threads = 1);

}  // namespace quadsplit::detail
