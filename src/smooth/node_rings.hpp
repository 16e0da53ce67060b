#pragma once
// The quads around each node in counter-clockwise order, in compressed rows:
// what every smoother and the quality cache need, built once per stage.

#include <cstdint>
#include <vector>

#include "core/work_mesh.hpp"
#include "smooth/huge_page_array.hpp"

namespace quadsplit::detail {

/// Around node v, slots start[v] .. start[v+1] list its quads. For a movable
/// node they are in counter-clockwise order and slot i is the quad
/// (v, nbr[i], opp[i], nbr[i+1]) (the last slot wraps to the first), so
/// nbr lists v's edge neighbours in order and opp its diagonal neighbours.
/// A node is movable if it is not fixed and its quads close a full ring
/// (an interior node); every other node keeps its place.
struct RingSlot {
  NodeId nbr;          ///< edge neighbour leaving v in the slot's quad
  NodeId opp;          ///< the slot quad's corner opposite v
  std::int32_t quad;   ///< the slot's quad index
  NodeId prev;         ///< edge neighbour entering v in the slot's quad (= the next slot's nbr)
};

struct NodeRings {
  std::vector<std::int32_t> start;  ///< size nodes + 1
  HugePageArray<RingSlot> slots;    ///< one per quad corner, grouped by node (16 bytes each, one cache line per ring of 4)
  std::vector<std::uint8_t> movable;
  std::int32_t max_ring = 0;        ///< most quads around one node

  /// O(corners) plus O(k^2) per node of k quads; allocates only here.
  explicit NodeRings(const WorkMesh& work);

  std::int32_t begin(NodeId v) const { return start[v]; }
  std::int32_t end(NodeId v) const { return start[v + 1]; }
};

}  // namespace quadsplit::detail
