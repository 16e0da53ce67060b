#pragma once
// The last resort for a loop that is one thin channel between two chains of
// walk nodes (walls a few ulps to a few hundred ulps apart, with different
// node counts): a ladder of quads across it with one zigzag row of free
// nodes between the walls.

#include "core/work_mesh.hpp"

namespace quadsplit::detail {

/// Cuts the walk at two of its edges (the channel's ends) into chains A
/// (a_0..a_nA, in walk order) and B (b_0..b_nB, against it) and builds a row
/// of free nodes M from one end to the other, each on a segment from a node
/// of B to a node of A. Every face is one of: a trapezoid (an edge of A or of
/// B and an edge of M), or a fan (one wall node and two edges of M whose
/// middle node, the apex, bulges away from that wall); at each end the row
/// starts at a_0 or b_0 (ends at a_nA or b_nB). The faces tile the walk by
/// construction (a ladder between the two chains), so it suffices that each
/// is strictly convex in exact arithmetic: a search over the ladder's steps
/// (both walls advance, or one wall advances by two edges while the other
/// has a fan) and a few positions of each free node, failures memoised.
/// Quads that also pass the float64 tests of a numpy checker (float_judge.hpp)
/// are preferred: a first search requires them, a second does not.
/// Walks of 8 to 48 nodes. Appends nodes and quads; false (nothing appended)
/// if no ladder was found.
bool channel_ladder(const Walk& walk, WorkMesh& work);

}  // namespace quadsplit::detail
