#pragma once
// A guarded local optimisation that raises the worst element quality.

#include <cstddef>

#include "core/work_mesh.hpp"

namespace quadsplit::detail {

struct OptimizeStats {
  int sweeps = 0;
  std::size_t moves = 0;  ///< accepted moves
};

/// For every free node whose worst incident quad has a scaled Jacobian below
/// `target`, a pattern search (steps in 8 directions, halving) looks for a
/// position that raises the worst scaled Jacobian of its quads; a move is
/// kept only if it does, with the quads staying strictly convex and clear.
/// So the mesh's minimum scaled Jacobian never decreases. At most `sweeps`
/// sweeps; stops early when a sweep moves nothing.
OptimizeStats optimize_worst_quality(WorkMesh& work, int sweeps, double target = 0.6);

}  // namespace quadsplit::detail
