#pragma once
// Mapped (structured) fill of a loop that is a logical rectangle: four
// corners, nearly straight sides between them, opposite sides with the same
// number of edges. Its interior nodes are placed by transfinite
// interpolation (a discrete Coons patch of the sides' own nodes, with
// arc-length parameters), which is the grid recursive splitting would
// converge to, made in O(quads) instead of one split search per grid line.

#include <array>
#include <optional>

#include "core/work_mesh.hpp"

namespace quadsplit::detail {

/// Detection thresholds (interior angles of the counter-clockwise walk, in degrees).
/// A corner has an interior angle in [kCornerMinDeg, kCornerMaxDeg]; every
/// other node is "straight": within kStraightToleranceDeg of 180. Nodes in
/// between (a turn of 30..45 degrees) make the loop no rectangle.
inline constexpr double kCornerMinDeg = 45.0;
inline constexpr double kCornerMaxDeg = 135.0;
inline constexpr double kStraightToleranceDeg = 30.0;
/// Smallest walk the fill takes. Smaller rectangles are split into the same
/// grid topology at little cost, and their slightly different node positions
/// (straight lines placed by spacing instead of the interpolated grid) only
/// steer the clean-up and smoothing elsewhere: with 8 as the limit, 10 of the
/// 39 paper and external cases ended with a lower minimum scaled Jacobian or
/// more irregular nodes, with 32 two, with 64 none (docs/benchmarks.md).
inline constexpr int kMinMappedNodes = 64;
/// Every quad of an accepted patch has at least this scaled Jacobian. The
/// corners (45..135 degrees) alone allow at least sin 45 = 0.71.
inline constexpr double kMinPatchScaledJacobian = 0.5;

/// Where a walk's sides are: walk positions of the four corners in walk
/// order (c[0] < c[1] < c[2] < c[3], the walk read cyclically from c[0]),
/// and the edge counts i (sides c0-c1 and c2-c3) and j (c1-c2 and c3-c0).
struct RectangleSides {
  std::array<int, 4> corner{};
  int i = 0;
  int j = 0;
};

/// The sides if `walk` is a logical rectangle (see the thresholds above; no
/// node repeated; at least kMinMappedNodes nodes), else nothing. Rejects
/// most other loops after a few nodes.
std::optional<RectangleSides> detect_rectangle(const Walk& walk, const WorkMesh& work);

/// If `walk` is a logical rectangle whose transfinite grid is valid (every
/// quad strictly convex by exact orientation tests, clear of slivers as
/// WorkMesh::good_quad, scaled Jacobian >= kMinPatchScaledJacobian), and no
/// size source asks for finer edges inside it than its nodes have: appends
/// the grid's interior nodes (ideal valence 4) and its quads
/// (counter-clockwise) to `work`, adds 1 to the valence of each non-corner
/// walk node (the grid line leaving it, as a splitting line would) and
/// returns true. Otherwise changes nothing and returns false. A large grid
/// is filled on `threads` threads (0 = every core), the same for every count.
bool fill_mapped_patch(const Walk& walk, WorkMesh& work, int threads = 1);

}  // namespace quadsplit::detail
