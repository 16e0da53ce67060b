#pragma once
// The mesh under construction, shared by the stages: flat arrays indexed by node id.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "quadsplit/domain.hpp"

namespace quadsplit::detail {

/// Asks the kernel to back the untouched 2 MB-aligned part of [data, data +
/// bytes) with transparent huge pages (Linux, madvise mode): arrays of 10^6
/// nodes or quads are tens of MB, and faulting them in 4 KB pages costs more
/// than filling them. A hint only: nothing changes if it is refused.
void hint_huge_pages(const void* data, std::size_t bytes);

/// The same for a vector's whole capacity.
template <class T>
void hint_huge_pages(const std::vector<T>& v) {
  hint_huge_pages(v.data(), v.capacity() * sizeof(T));
}

using NodeId = std::int32_t;
using Quad = std::array<NodeId, 4>;

/// A closed walk of node ids with the region on its left (counter-clockwise
/// for a simple loop). A node may occur more than once (hole bridges, leaders).
using Walk = std::vector<NodeId>;

/// Nodes and quads built so far, plus what the splitting cost needs per node.
struct WorkMesh {
  std::vector<Point> pts;
  std::vector<double> spacing;          ///< target edge length near the node
  std::vector<std::uint8_t> fixed;      ///< input (boundary/leader) node: never moved
  std::vector<std::int8_t> ideal_valence;  ///< edges a regular mesh would give it
  std::vector<std::int32_t> valence;    ///< mesh edges at the node so far
  std::vector<Quad> quads;
  /// Smallest distance a new quad keeps between a corner and its other edges
  /// (a small fraction of the domain's size): below it a quad counts as a
  /// sliver even when exactly convex.
  double clearance = 0.0;
  /// The domain's size sources (wanted edge lengths inside the domain).
  std::vector<SizeSource> size_sources;

  /// The input's edges (loop and leader edges) as edge_key values, sorted:
  /// they must stay mesh edges, so no clean-up move removes one. With
  /// input_edges_known false (a mesh built by hand, without a domain) every
  /// edge between two input nodes counts as one.
  std::vector<std::uint64_t> input_edges;
  bool input_edges_known = false;

  bool good_quad(NodeId a, NodeId b, NodeId c, NodeId d) const;

  static std::uint64_t edge_key(NodeId a, NodeId b) {
    const auto lo = static_cast<std::uint32_t>(a < b ? a : b), hi = static_cast<std::uint32_t>(a < b ? b : a);
    return (std::uint64_t{lo} << 32) | hi;
  }
  /// Records the input edges (keys in any order, repeats allowed).
  void set_input_edges(std::vector<std::uint64_t> keys);
  /// True if a-b is (or, not recorded, may be) an input edge: a move may not
  /// remove it. An edge with a free end never is; a chord between two input
  /// nodes that is not an input edge (a bridge, a split line) is not either.
  bool input_edge(NodeId a, NodeId b) const {
    return fixed[a] && fixed[b] && (!input_edges_known || recorded_input_edge(a, b));
  }
  bool recorded_input_edge(NodeId a, NodeId b) const;

  NodeId add_node(const Point& p, double h, bool is_fixed, int ideal) {
    pts.push_back(p);
    spacing.push_back(h);
    fixed.push_back(is_fixed ? 1 : 0);
    ideal_valence.push_back(static_cast<std::int8_t>(ideal));
    valence.push_back(0);
    return static_cast<NodeId>(pts.size() - 1);
  }
  std::size_t size() const { return pts.size(); }
  /// Drops the nodes from `node_count` and the quads from `quad_count` on:
  /// undoes an attempt that only appended.
  void roll_back(std::size_t node_count, std::size_t quad_count) {
    pts.resize(node_count);
    spacing.resize(node_count);
    fixed.resize(node_count);
    ideal_valence.resize(node_count);
    valence.resize(node_count);
    quads.resize(quad_count);
  }
};

}  // namespace quadsplit::detail
