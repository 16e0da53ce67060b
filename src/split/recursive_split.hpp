#pragma once
// The recursive splitting driver: every loop is split until only quads remain.

#include <vector>

#include "core/work_mesh.hpp"
#include "quadsplit/mesh.hpp"

namespace quadsplit::detail {

/// What the splitting did, for reports and tests.
struct SplitStats {
  std::size_t splits = 0;         ///< splitting lines placed
  std::size_t six_node = 0;       ///< 6-node loops resolved by the case table
  std::size_t fallbacks = 0;      ///< loops quadrangulated by the triangle fallback
};

/// Splits every loop (counter-clockwise walks with an even node count) into
/// quads, appending nodes and quads to `work`. Throws MeshingError if a loop
/// defeats even the fallback.
SplitStats split_all(std::vector<Walk> loops, WorkMesh& work, const MeshOptions& options, double diagonal);

}  // namespace quadsplit::detail
