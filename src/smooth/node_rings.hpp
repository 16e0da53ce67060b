#pragma once
// The quads around each node in counter-clockwise order, in compressed rows:
// what every smoother and the quality cache need, built once per stage.
// Also the order of the parallel sweeps (blocks of inner nodes, coloured seams).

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
  /// The schedule of the parallel sweeps. Node ids are cut into blocks of
  /// kBlockNodes; a movable node is *inner* if no other node of its quads
  /// that is not fixed lies in another block, else a *seam* node. Inner nodes of
  /// different blocks share no quad, so the blocks' inner nodes can move at
  /// the same time, each block in node order (Gauss-Seidel as before).
  /// Then the seam nodes move colour by colour: no two seam nodes of one
  /// colour share a quad (greedy in node order, each takes the smallest
  /// colour its lower-numbered seam neighbours left free). All of it
  /// depends on the mesh only, never on the thread count; a mesh of one
  /// block has no seam nodes and is swept in plain node order.
  static constexpr std::int32_t kBlockNodes = 32768;
  std::vector<std::int32_t> inner_start;   ///< size blocks + 1, into inner_nodes
  std::vector<NodeId> inner_nodes;         ///< the inner nodes, ascending (so grouped by block)
  std::vector<std::int32_t> colour;        ///< per node: the seam node's colour, else -1
  std::vector<std::int32_t> colour_start;  ///< size colours() + 1, into colour_nodes
  std::vector<NodeId> colour_nodes;        ///< the seam nodes of each colour, ascending

  /// O(corners) plus O(k^2) per node of k quads; allocates only here.
  /// threads > 1 (0: every core) builds large rings in that many ranges;
  /// the result is the same for every thread count.
  explicit NodeRings(const WorkMesh& work, int threads = 1);

  std::int32_t begin(NodeId v) const { return start[v]; }
  std::int32_t end(NodeId v) const { return start[v + 1]; }
  int colours() const { return static_cast<int>(colour_start.size()) - 1; }
  std::size_t blocks() const { return inner_start.size() - 1; }
};

}  // namespace quadsplit::detail
