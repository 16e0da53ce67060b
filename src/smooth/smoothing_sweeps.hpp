#pragma once
// Guarded in-place smoothing sweeps (SOR Laplacian or angle-based).

#include <cstddef>
#include <vector>

#include "core/work_mesh.hpp"
#include "smooth/node_rings.hpp"

namespace quadsplit::detail {

enum class SweepKind {
  laplace,  ///< move towards the mean of the edge neighbours (the paper's SOR Laplacian)
  angle,    ///< Zhou & Shimada's angle-based target: each edge neighbour proposes the point at
            ///< the same distance on the bisector of its angle between v's two quads; their mean
};

struct SweepOptions {
  SweepKind kind = SweepKind::laplace;
  int sweeps = 10;          ///< at most this many sweeps
  double relaxation = 1.0;  ///< SOR factor of each move, (0, 2)
  /// A node whose move is below tolerance x its mean edge length is left in
  /// place; a sweep that moves no node further than that ends the smoothing.
  /// Only nodes with a neighbour (or themselves) moved in the last sweep are
  /// visited after the first. 0 = always the full sweep count.
  double tolerance = 0.0;
  /// Quality guard: with it, a move is kept only if the worst scaled Jacobian
  /// of the node's quads stays at least min(its value before the move,
  /// max(floor, the mesh minimum at the start)); so the mesh minimum never
  /// drops. Without it, only validity (strictly convex, clear) is guarded.
  bool quality_guard = true;
  double floor = 0.5;
  /// Threads for large colours (0 = every core); the result is the same for every count.
  int threads = 1;
};

struct SmoothStats {
  int sweeps = 0;
  std::size_t moves = 0;    ///< accepted moves (full or shortened)
  std::size_t refused = 0;  ///< moves dropped by the guard
};

/// Colour by colour (rings.colour_nodes), each movable node moves
/// `relaxation` x the way to its target; the nodes of a colour share no
/// quad, so they move in parallel and the result does not depend on the
/// thread count. A move the guard refuses is halved twice, then dropped.
/// O(nodes) per sweep; no allocation inside the sweeps. `cache`, if given, holds (or,
/// when empty, receives) each quad's checked scaled Jacobian and is kept
/// current, so that the next stage need not recompute it.
SmoothStats smoothing_sweeps(WorkMesh& work, const NodeRings& rings, const SweepOptions& options,
                             std::vector<double>* cache = nullptr);

}  // namespace quadsplit::detail
