#pragma once
// A refinement for loops whose channels are too thin for any triangulation
// (holes nearly touching each other and the boundary): a ring of quads along
// the loop, one new node inside the loop per loop node, and the inner loop of
// new nodes filled by a fan of quads, with the new nodes placed by
// free_node_placement.

#include "core/work_mesh.hpp"

namespace quadsplit::detail {

/// Quadrangulates a walk of 4..64 nodes (even count) with a ring of quads
/// l[i], l[i+1], c[i+1], c[i] (c[i] a new node inside the wedge at l[i]) and
/// quads over the inner loop c[0..n-1] (the best-shaped quadrangulation of
/// its first placement, or fans); the loop's own edges get no
/// node. Every quad is strictly convex exactly and with positive naive cross
/// products at its corners (place_free_nodes decides; the rounded shoelace
/// area is not required, quads this thin are mostly below its rounding
/// error), every new node is surrounded once. Appends
/// nodes and quads to `work`; false (nothing appended) if no placement works.
bool quadrangulate_by_ring(const Walk& walk, WorkMesh& work);

}  // namespace quadsplit::detail
