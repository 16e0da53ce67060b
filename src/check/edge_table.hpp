#pragma once
// The undirected edges of a quad mesh with how, and how often, quads use them.

#include <cstdint>
#include <optional>
#include <vector>

#include "quadsplit/mesh.hpp"

namespace quadsplit::detail::checking {

/// One undirected edge {lo, hi}, lo < hi, and its uses by quads.
struct EdgeRecord {
  std::int32_t lo = 0;
  std::int32_t hi = 0;
  std::int32_t uses = 0;        ///< number of quad sides on this edge
  std::int32_t forward = 0;     ///< uses that run lo -> hi
  std::int32_t first_quad = 0;  ///< the lowest-numbered quad using it
  /// The direction of the only use when uses == 1 (a -> b).
  std::int32_t single_from() const { return forward == 1 ? lo : hi; }
  std::int32_t single_to() const { return forward == 1 ? hi : lo; }
};

/// The edges of the quads marked usable, sorted by (lo, hi) for lookup.
/// Built by sorting the 4n quad sides: O(n log n) time, O(n) memory.
class EdgeTable {
 public:
  EdgeTable(const QuadMesh& mesh, const std::vector<bool>& usable_quad);

  const std::vector<EdgeRecord>& edges() const { return edges_; }

  /// The record of edge {a, b} (either order), or nullopt if no quad uses it.
  std::optional<std::size_t> find(std::int32_t a, std::int32_t b) const;

 private:
  std::vector<EdgeRecord> edges_;
};

}  // namespace quadsplit::detail::checking
