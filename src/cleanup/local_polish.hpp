#pragma once
// The clean-up's pattern search: free nodes of a move's region, each moved
// to where the worst quality of its quads is highest (shared by the single
// moves, src/cleanup/topological_cleanup.cpp, and the pair moves,
// src/cleanup/pair_moves.cpp).

#include <cstdint>
#include <vector>

#include "cleanup/quad_topology.hpp"

namespace quadsplit::detail {

/// Buffers reused from call to call.
struct PolishScratch {
  std::vector<std::int32_t> star, quads;
};

/// Two rounds over `nodes`: for each, a compass search (8 directions, steps
/// from a quarter of its shortest edge down to 1/50) that keeps a trial point
/// only if it raises the minimum checked quality of the node's quads; no
/// edge at the node may become shorter than the edge floor
/// (core/edge_floor.hpp). Moves go through t.set_point (undoable).
void polish_nodes(QuadTopology& t, const NodeId* nodes, std::size_t count, PolishScratch& scratch);

}  // namespace quadsplit::detail
