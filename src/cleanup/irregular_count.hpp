#pragma once
// The clean-up's first question: is there any irregular free node at all?

#include "core/work_mesh.hpp"

namespace quadsplit::detail {

/// True if a node that is not fixed is used by some quads but not by
/// exactly 4 (a mesh without one, such as a structured grid, has nothing to
/// clean up). O(quads); large meshes are counted in `threads` ranges
/// (0 = every core), with the same answer for every count.
bool any_irregular_free_node(const WorkMesh& work, int threads = 1);

}  // namespace quadsplit::detail
