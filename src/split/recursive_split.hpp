#pragma once
// The recursive splitting driver: every loop is split until only quads remain.

#include <utility>
#include <vector>

#include "core/work_mesh.hpp"
#include "quadsplit/mesh.hpp"
#include "split/split_search.hpp"

namespace quadsplit::detail {

/// What the splitting did, for reports and tests.
struct SplitStats {
  std::size_t splits = 0;         ///< splitting lines placed
  std::size_t six_node = 0;       ///< 6-node loops resolved by the case table
  std::size_t fallbacks = 0;      ///< loops quadrangulated by the triangle fallback
  std::size_t mapped = 0;         ///< logical rectangles filled by their structured grid (mapped_patch.hpp)
};

/// Places the nodes of a chosen splitting line in `work` and returns the two
/// halves of `walk` (each counter-clockwise, the line's nodes at the end).
std::pair<Walk, Walk> split_walk(const Walk& walk, const SplitChoice& split, WorkMesh& work);

/// Splits every loop (counter-clockwise walks with an even node count) into
/// quads, appending nodes and quads to `work`. Throws MeshingError if a loop
/// defeats even the fallback. Loops larger than an eighth of the input's
/// walk nodes (and 256) are split in order; the smaller loops this leaves
/// are independent tasks, run on options.threads threads, each seeing only
/// the nodes made before the tasks and its own, and appended in task order:
/// the result is the same for every thread count.
SplitStats split_all(std::vector<Walk> loops, WorkMesh& work, const MeshOptions& options, double diagonal);

}  // namespace quadsplit::detail
