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
  /// Grading (0 = off): the line must not be coarse next to a fine part of
  /// the loop. A passed node q (ends and their neighbours excepted) at
  /// distance d from the line, with shorter loop edge e, is refused if the
  /// line's node spacing h at q's foot is both above k x e and above
  /// e + grading x d (quads cannot grow from q's size to the line's over that
  /// distance). h is graded between the ends' shorter loop edges and scaled
  /// to the line's m + 1 edges; k is 3, or 5 for a line without nodes (in a
  /// small loop a chord over three edges is the usual cut). Without it a
  /// coarse line that passed a fine stretch of boundary left a strip with
  /// many nodes on one side and few on the other, which the recursion
  /// filled with fans of lines ending at the few (p2t_kzer_za: an interior
  /// node with 19 quads, 598 quads outside 30-150 degrees; gmsh_wing's
  /// flap: a node with 12). Only in loops of more than 12 nodes (in small
  /// loops the refusals left only fans: gmsh_many_holes), and for a line
  /// with more than 4 nodes only at nodes with d below 3 x e (refusing long
  /// lines for a fine coast further away doubled jig_us48's quads).
  double grading = 0.0;
};

/// The search's first passes: the default rule plus grading 2 (a strip of
/// quads may grow by about a factor 3 per layer). The search drops the
/// grading only when no line keeps it (docs/quality.md, "Session 7").
inline constexpr Admissibility kGradedAdmissibility{0.2, 10.0 * 3.14159265358979323846 / 180.0, 1.0 / 3.0, 0.3, 2.0};

/// What the search's last pass (before the triangle fallback) still asks:
/// no line closer to a node than a twentieth of the local size, none within
/// 3 degrees (or a sixth of the corner) of a boundary edge, no strip rule.
inline constexpr Admissibility kLastResortAdmissibility{0.05, 3.0 * 3.14159265358979323846 / 180.0, 1.0 / 6.0, 0.0, 0.0};

/// Accepts every line (what the search did before the rule).
inline constexpr Admissibility kNoAdmissibility{0.0, 0.0, 0.0, 0.0, 0.0};

/// p: the loop's points in walk order (counter-clockwise around the region),
/// theta: its interior angles in (0, 2pi]. a < b: the line's end
/// occurrences, m: the number of nodes the line gets. True if the line
/// keeps the clearances of `rule`. O(walk size).
bool split_line_admissible(std::span<const Point> p, std::span<const double> theta, int a, int b, int m,
                           const Admissibility& rule = {});

}  // namespace quadsplit::detail
