#pragma once
// Laplacian smoothing that never inverts or folds an element.

#include <cstddef>

#include "core/work_mesh.hpp"

namespace quadsplit::detail {

struct SmoothStats {
  int sweeps = 0;
  std::size_t moves = 0;     ///< accepted moves (full or shortened)
  std::size_t refused = 0;   ///< moves dropped because a quad would stop being convex
};

/// Successive over-relaxation sweeps: each free node moves by `relaxation`
/// times the way to the mean of its edge neighbours, in node order. A move
/// is shortened (halved, twice) and finally dropped if any quad around the
/// node would not stay strictly convex or would come closer to a sliver
/// (corner near another edge) than work.clearance or than it already was. Fixed nodes never move. O(nodes) per
/// sweep, no allocation inside the sweeps.
SmoothStats smooth_laplacian(WorkMesh& work, int sweeps, double relaxation);

}  // namespace quadsplit::detail
