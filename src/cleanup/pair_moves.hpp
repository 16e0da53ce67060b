#pragma once
// Pair moves of the topological clean-up: two edge rotations made as one
// move. A single rotation changes four nodes' quad counts (the rotated
// edge's ends lose one, the new diagonal's ends gain one); moving a 3-5 pair
// (the literature's 3-5 pair swap / migration), or changing two fans at
// once (a boundary node with a quad too many beside an interior valence-3
// node), needs a first rotation that costs structure and a second one in the
// next quads that pays it back. Neither alone would be accepted.

#include <cstddef>
#include <cstdint>
#include <functional>

#include "cleanup/quad_topology.hpp"

namespace quadsplit::detail {

/// A node's cost at quad count c (the clean-up's: irregularity for a free
/// node, distance from the count its angle wants for any other node).
using NodeCost = std::function<double(NodeId, std::int32_t)>;

struct PairMoveStats {
  std::size_t pairs = 0;  ///< pair moves made (two rotations each)
};

/// One pass over the interior edges in half-edge order. For an edge whose
/// rotation lowers the cost of one of its four nodes, every rotation of an
/// edge of the quads at those four nodes (after the first rotation) is
/// tried as the second. The pair is made only if, together, the two
/// rotations lower the summed cost of the nodes they change and do not raise
/// the number of irregular free nodes; among those the pair with the lowest
/// cost is taken (ties: the first in half-edge order). The same topological
/// rules hold as for a single rotation (never an edge between two input
/// nodes rotated or made, interior nodes keep >= 3 quads and others >= 1, no
/// duplicate edge). Guard: the free nodes of both hexagons get 4 Laplacian
/// steps, then, if needed, a pattern search; the pair is kept only if every
/// quad around them and the four rewritten quads is strictly convex and
/// clear and their worst scaled Jacobian is at least min(its value before,
/// floor); otherwise it is undone. Input nodes never move.
/// With `interior_only`, every node whose quad count changes must be free
/// (the boundary fans stay as they are).
/// `on_pair`, if set, is called after each pair made with the 12 nodes of
/// its two hexagons (all that it changed or moved).
using PairMadeCallback = std::function<void(const NodeId* nodes, int count)>;
PairMoveStats pair_moves_pass(QuadTopology& t, const NodeCost& cost, double floor, bool interior_only = false,
                              const PairMadeCallback& on_pair = {});

}  // namespace quadsplit::detail
