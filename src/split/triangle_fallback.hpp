#pragma once
// The fallback that always yields quads: triangulate the loop, then turn the
// triangles into quads without adding nodes to the loop itself.

#include <cstddef>

#include "core/work_mesh.hpp"

namespace quadsplit::detail {

/// Quadrangulates any (weakly) simple walk with an even number of nodes.
/// Ear clipping (exact tests) gives triangles; a parity assignment over the
/// triangles' dual tree gives each diagonal one edge or two (a midpoint) so
/// that every triangle has an even number of edges: 6 (three quads around
/// the centroid) or 4 (a corner-preserving collar: four quads around an
/// inner quad). Where no triangulation works (thin channels between nearly
/// touching holes: every triangulation has a needle rounding cannot split),
/// it tries the 6-node patterns without the sliver clearance, quads from the
/// walk's own nodes (direct_quadrangulation.hpp), then cuts the walk by a
/// bare diagonal (no new node) into two walks done the same way (up to three
/// levels of cuts, a bounded number of tries; loops of up to 40 nodes); and
/// last a triangulation whose new nodes are placed by free_node_placement
/// (where the exact corner tests hold) instead of by formula; and for a
/// spike too thin to split, the one quad its tip allows (fourth corner in
/// the spike's cone beyond its base), then the rest of the walk.
/// These run only where everything before them failed, so meshes that the
/// first passes can do never change. Appends nodes and quads to `work`;
/// false (nothing appended) if it failed.
bool quadrangulate_by_triangles(const Walk& walk, WorkMesh& work);

/// Work done by the fallback on this thread so far: every loop the cut
/// search tried quads for and every free-node placement it ran (a count for
/// tests that bound the fallback's effort without timing it).
std::size_t& fallback_effort();

}  // namespace quadsplit::detail
