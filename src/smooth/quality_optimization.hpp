#pragma once
// A guarded local optimisation that raises the worst element quality.

#include <cstddef>
#include <vector>

#include "core/work_mesh.hpp"
#include "smooth/node_rings.hpp"

namespace quadsplit::detail {

struct OptimizeStats {
  int sweeps = 0;
  std::size_t moves = 0;  ///< accepted moves
};

/// For every movable node with a quad whose scaled Jacobian is below
/// `target`, a pattern search (steps in 8 directions from a quarter of its
/// shortest edge, halving to 1/64) looks for the position that maximises
/// the worst scaled Jacobian of its quads; a move is kept only if it raises
/// that worst value, with every quad strictly convex and clear. So the mesh
/// minimum never decreases. At most `sweeps` sweeps, each over the nodes of
/// the quads below target; stops when a sweep moves nothing. O(nodes) to
/// find the candidates, then O(candidates).
/// `cache` as for smoothing_sweeps. The candidates of a sweep are searched
/// colour by colour (rings.colour), those of one colour in parallel with
/// `threads` (0 = every core): the result is the same for every count.
OptimizeStats optimize_worst_quality(WorkMesh& work, const NodeRings& rings, int sweeps, double target,
                                     std::vector<double>* cache = nullptr, int threads = 1);

/// The same with rings built here.
OptimizeStats optimize_worst_quality(WorkMesh& work, int sweeps, double target = 0.6);

}  // namespace quadsplit::detail
