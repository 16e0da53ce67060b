#pragma once
// Resolving a 6-node loop into quads (the paper's case table, generalised).

#include <array>
#include <optional>
#include <vector>

#include "quadsplit/domain.hpp"

namespace quadsplit::detail {

/// Quads over local indices: 0..5 are the loop's nodes in order, 6.. the new
/// interior points.
struct SixNodePatch {
  std::vector<Point> new_points;
  std::vector<std::array<int, 4>> quads;
  double min_quality = -1.0;  ///< smallest scaled Jacobian of its quads
};

/// The best valid resolution of a counter-clockwise 6-node loop, trying every
/// rotation of each pattern: one cut into two quads (2-1-2-1, 2-1-1-1-1,
/// 1-1-1-1-1-1), a centre node joined to every other node (2-2-2, 2-2-1-1),
/// two interior nodes along a long side (3-1-1-1, 3-2-1), and a cut from a
/// node to its opposite with two nodes on it into two such loops (4-1-1).
/// Empty if no pattern gives strictly convex quads whose corners keep at
/// least `clearance` from their other edges.
std::optional<SixNodePatch> resolve_six_node_loop(const std::array<Point, 6>& p, double clearance);

/// Whether resolve_six_node_loop(p, clearance) would give a patch of quality
/// above min_quality (which must be below 0.3); stops at the first such pattern.
bool six_node_loop_resolvable(const std::array<Point, 6>& p, double clearance, double min_quality);

}  // namespace quadsplit::detail
