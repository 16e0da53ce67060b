#include "check/edge_table.hpp"

#include <algorithm>

#include "core/work_mesh.hpp"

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
  // edges, and the sort is stable). A bucket entry is 8 bytes (the higher
  // node; the quad and direction), so that 4 sides per quad stay cheap to
  // write and to page in.
  struct Side {
    std::uint32_t hi;
    std::uint32_t quad_dir;  // quad << 1 | forward
  };
  std::vector<std::uint32_t> start(mesh.nodes.size() + 1, 0);
  for_each_side(mesh, usable_quad, [&](const QuadSide& side) { ++start[(side.key >> 32) + 1]; });
  for (std::size_t v = 0; v < mesh.nodes.size(); ++v) start[v + 1] += start[v];
  std::vector<Side> sides;
  sides.reserve(start.back());
  hint_huge_pages(sides);
  sides.resize(start.back());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for_each_side(mesh, usable_quad, [&](const QuadSide& side) {
      sides[fill[side.key >> 32]++] = Side{static_cast<std::uint32_t>(side.key & 0xffffffffu),
                                           (static_cast<std::uint32_t>(side.quad) << 1) | (side.forward ? 1u : 0u)};
    });
  }
  std::size_t distinct = 0;
  for (std::size_t v = 0; v < mesh.nodes.size(); ++v) {
    for (std::uint32_t i = start[v] + 1; i < start[v + 1]; ++i) {
      const Side moving = sides[i];
      std::uint32_t j = i;
      for (; j > start[v] && sides[j - 1].hi > moving.hi; --j) sides[j] = sides[j - 1];
      sides[j] = moving;
    }
    for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) distinct += i == start[v] || sides[i].hi != sides[i - 1].hi;
  }
  edges_.reserve(distinct);
  hint_huge_pages(edges_);
  for (std::size_t v = 0; v < mesh.nodes.size(); ++v) {
    for (std::uint32_t i = start[v]; i < start[v + 1];) {
      EdgeRecord record;
      record.lo = static_cast<std::int32_t>(v);
      record.hi = static_cast<std::int32_t>(sides[i].hi);
      record.first_quad = static_cast<std::int32_t>(sides[i].quad_dir >> 1);
      std::uint32_t j = i;
      for (; j < start[v + 1] && sides[j].hi == sides[i].hi; ++j) {
        ++record.uses;
        record.forward += static_cast<std::int32_t>(sides[j].quad_dir & 1u);
      }
      edges_.push_back(record);
      i = j;
    }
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
