#include "check/edge_table.hpp"

#include <algorithm>

namespace quadsplit::detail::checking {
namespace {

/// A quad side a -> b as a sortable record.
struct QuadSide {
  std::uint64_t key;  ///< (lo << 32) | hi of the undirected edge
  std::int32_t quad;
  bool forward;  ///< a < b
};

std::uint64_t edge_key(std::int32_t a, std::int32_t b) {
  const auto lo = static_cast<std::uint32_t>(std::min(a, b));
  const auto hi = static_cast<std::uint32_t>(std::max(a, b));
  return (std::uint64_t{lo} << 32) | hi;
}

// Calls f(side) for every side of every usable quad, in quad order.
template <class F>
void for_each_side(const QuadMesh& mesh, const std::vector<bool>& usable_quad, F&& f) {
  for (std::size_t q = 0; q < mesh.quads.size(); ++q) {
    if (!usable_quad[q]) continue;
    const auto& quad = mesh.quads[q];
    for (std::size_t k = 0; k < 4; ++k) {
      const std::int32_t a = quad[k];
      const std::int32_t b = quad[(k + 1) % 4];
      f(QuadSide{edge_key(a, b), static_cast<std::int32_t>(q), a < b});
    }
  }
}

}  // namespace

EdgeTable::EdgeTable(const QuadMesh& mesh, const std::vector<bool>& usable_quad) {
  // Sorted by (key, quad) in linear time: a counting sort by the lower node
  // (quads are visited in order, so each bucket is in quad order), then an
  // insertion sort by the higher node inside each bucket (a node has a few
  // edges, and the sort is stable).
  std::vector<std::uint32_t> start(mesh.nodes.size() + 1, 0);
  for_each_side(mesh, usable_quad, [&](const QuadSide& side) { ++start[(side.key >> 32) + 1]; });
  for (std::size_t v = 0; v < mesh.nodes.size(); ++v) start[v + 1] += start[v];
  std::vector<QuadSide> sides(start.back());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for_each_side(mesh, usable_quad, [&](const QuadSide& side) { sides[fill[side.key >> 32]++] = side; });
  }
  for (std::size_t v = 0; v < mesh.nodes.size(); ++v)
    for (std::uint32_t i = start[v] + 1; i < start[v + 1]; ++i) {
      const QuadSide moving = sides[i];
      std::uint32_t j = i;
      for (; j > start[v] && sides[j - 1].key > moving.key; --j) sides[j] = sides[j - 1];
      sides[j] = moving;
    }
  std::size_t distinct = 0;
  for (std::size_t i = 0; i < sides.size(); ++i) distinct += i == 0 || sides[i].key != sides[i - 1].key;
  edges_.reserve(distinct);
  for (std::size_t i = 0; i < sides.size();) {
    EdgeRecord record;
    record.lo = static_cast<std::int32_t>(sides[i].key >> 32);
    record.hi = static_cast<std::int32_t>(sides[i].key & 0xffffffffu);
    record.first_quad = sides[i].quad;
    std::size_t j = i;
    for (; j < sides.size() && sides[j].key == sides[i].key; ++j) {
      ++record.uses;
      if (sides[j].forward) ++record.forward;
    }
    edges_.push_back(record);
    i = j;
  }
}

std::optional<std::size_t> EdgeTable::find(std::int32_t a, std::int32_t b) const {
  const std::uint64_t key = edge_key(a, b);
  const auto it = std::lower_bound(edges_.begin(), edges_.end(), key, [](const EdgeRecord& e, std::uint64_t k) {
    return edge_key(e.lo, e.hi) < k;
  });
  if (it == edges_.end() || edge_key(it->lo, it->hi) != key) return std::nullopt;
  return static_cast<std::size_t>(it - edges_.begin());
}

}  // namespace quadsplit::detail::checking
