#pragma once
// The fallback that always yields quads: triangulate the loop, then turn the
// triangles into quads without adding nodes to the loop itself.

#include "core/work_mesh.hpp"

namespace quadsplit::detail {

/// Quadrangulates any (weakly) simple walk with an even number of nodes.
/// Ear clipping (exact tests) gives triangles; a parity assignment over the
/// triangles' dual tree gives each diagonal one edge or two (a midpoint) so
/// that every triangle has an even number of edges: 6 (three quads around
/// the centroid) or 4 (a corner-preserving collar: four quads around an
/// inner quad). Appends nodes and quads to `work`; false if it failed.
bool quadrangulate_by_triangles(const Walk& walk, WorkMesh& work);

}  // namespace quadsplit::detail
