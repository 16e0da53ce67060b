#pragma once
// The last resort for small loops that no triangulation can turn into quads:
// quads straight from the loop's own nodes, no new node at all.

#include "core/work_mesh.hpp"

namespace quadsplit::detail {

/// True if occurrences i and j of `walk` can be joined by a diagonal: distinct
/// nodes, the segment starts into the region at both ends and meets no walk
/// edge except at its own two nodes (exact tests).
bool walk_diagonal_valid(const Walk& walk, const WorkMesh& work, int i, int j);

/// Quadrangulates a walk of up to 64 nodes with quads whose corners are all
/// walk nodes, if one exists, choosing the one whose worst corner (sine of
/// the angle) is best (dynamic programming over sub-chains, O(n^4)). Every
/// quad must be strictly convex exactly *and* in rounded arithmetic (positive
/// naive cross product at each corner and positive shoelace area), so that
/// floating-point checkers agree with check_mesh. Appends the quads to
/// `work`; false (nothing appended) if there is none.
bool quadrangulate_directly(const Walk& walk, WorkMesh& work);

}  // namespace quadsplit::detail
