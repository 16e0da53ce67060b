#pragma once
// Whether a candidate splitting line would cut slivers: a line that passes a
// loop node at a tiny distance (relative to the sizes there) or leaves an
// end node at a tiny angle to the boundary makes quads of that thickness,
// and the recursion then cuts a cascade of slivers into the thin part that
// neither clean-up nor smoothing can repair.

#include <span>

#include "quadsplit/domain.hpp"

namespace quadsplit::detail {

/// Thresholds of split_line_admissible.
struct Admissibility {
  /// A node of the loop other than the ends and their neighbours must be at
  /// least this fraction of its local size away from the line (local size:
  /// the shorter of the node's two loop edges, times theta / pi where its
  /// interior angle theta is reflex, at most 3 x the line's node spacing
  /// length / (m + 1)). Capped at the spacing itself, as the rule was
  /// first, it let a line pass a hole node between edges three times the
  /// spacing at a fifth of the spacing: a strip as long as those edges and
  /// a fourteenth as thick, filled with slivers.
  double node_clearance = 0.2;
  /// Both angles between the line and the loop edges at each end must be at
  /// least min(end_angle, end_angle_share * interior angle) (radians).
  double end_angle = 10.0 * 3.14159265358979323846 / 180.0;
  double end_angle_share = 1.0 / 3.0;
  /// No two consecutive loop nodes (ends and their neighbours excepted) may
  /// both be closer to the line than this fraction of their local sizes: the
  /// line would run along the edge between them, cutting a strip thinner
  /// than a third of the edge (a row of slivers along a straight side).
  double strip_clearance = 0.3;
};

/// What the search's last pass (before the triangle fallback) still asks:
/// no line closer to a node than a twentieth of the local size, none within
/// 3 degrees (or a sixth of the corner) of a boundary edge, no strip rule.
inline constexpr Admissibility kLastResortAdmissibility{0.05, 3.0 * 3.14159265358979323846 / 180.0, 1.0 / 6.0, 0.0};

/// Accepts every line (what the search did before the rule).
inline constexpr Admissibility kNoAdmissibility{0.0, 0.0, 0.0, 0.0};

/// p: the loop's points in walk order (counter-clockwise around the region),
/// theta: its interior angles in (0, 2pi]. a < b: the line's end
/// occurrences, m: the number of nodes the line gets. True if the line
/// keeps the clearances of `rule`. O(walk size).
bool split_line_admissible(std::span<const Point> p, std::span<const double> theta, int a, int b, int m,
                           const Admissibility& rule = {});

}  // namespace quadsplit::detail
