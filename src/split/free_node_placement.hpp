#pragma once
// Moves a patch's new (free) nodes until its quads are strictly convex: the
// last resort for loops so thin (channels ~100 ulps high, slits ~20 ulps
// wide) that midpoints and centroids placed by formula round to folded quads.

#include <cstddef>

#include "core/work_mesh.hpp"

namespace quadsplit::detail {

/// The quads [first_quad, end) of `work` form a patch whose nodes from
/// `first_node` on are free (new, interior) and all others fixed. Moves the
/// free nodes, one at a time, to the point that maximises the smallest
/// distance to the lines its corner tests depend on (a small linear program:
/// the Chebyshev centre of the half-planes), rounded and then nudged by a few
/// ulps until the exact tests hold, in up to a bounded number of sweeps.
/// True if every quad of the patch is then strictly convex exactly *and* with
/// positive naive cross products at its corners (so floating-point checkers
/// agree), with a positive shoelace area in rounded arithmetic if
/// `require_shoelace` (impossible for quads whose area is below the rounding
/// error of the shoelace sum at their coordinates' magnitude), and every free
/// node's corners add up to one full turn (the patch is not folded).
/// Positions are left as they are on failure. On failure, `*corners_held`
/// (if given) says whether the placement ever reached all corner tests
/// holding; where it did not, the same patch without the shoelace
/// requirement fails the same way.
bool place_free_nodes(WorkMesh& work, std::size_t first_node, std::size_t first_quad, bool require_shoelace,
                      bool* corners_held = nullptr);

}  // namespace quadsplit::detail
