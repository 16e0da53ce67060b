#pragma once
// How many nodes a new straight line gets and where they go: the wanted edge
// length varies linearly between the spacings at its two ends and is capped
// by the domain's size sources.

#include <vector>

#include "core/work_mesh.hpp"

namespace quadsplit::detail {

/// The real-valued number of edges the line from a to b wants.
double wanted_edges(const WorkMesh& work, NodeId a, NodeId b);

/// The interior node count a splitting line may ask for, given the count
/// `want` its end spacings ask for, when it cuts a walk into chains of k1 and
/// k2 nodes (ends included). A line that wants more edges than either chain
/// has (it is spaced finer than all the boundary it separates: a strip with
/// 3 edges across and 12 along, cut from end to end, asks for hundreds or
/// thousands) gets at most min(k1, k2) - 4, at least 0 (the parity rule may
/// add one): neither half then has as many nodes as the walk. Without this,
/// each half is bigger than the walk it came from and the recursion explodes.
/// Any other line keeps `want`, so the usual meshes are unchanged.
double line_node_limit(double want, int k1, int k2);

/// Fractions (0, 1) along the line from a to b of k - 1 interior nodes
/// spaced by the wanted edge length, and the wanted length at each.
void line_node_fractions(const WorkMesh& work, NodeId a, NodeId b, int k, std::vector<double>& fractions,
                         std::vector<double>& sizes);

/// The size field of a splitting line's nodes (graded_line_fractions): the
/// wanted length at distance d from a walk node v is at most
/// spacing(v) + kLineNodeGrowth * d, for the nodes v whose spacing is at
/// least 1 / kLineNodeRatio of the line's coarsest wanted length, and only in
/// walks whose largest spacing is at least kLineNodeWalkRatio times their
/// smallest (graded boundaries: coastlines; evenly spaced walks keep the
/// linear rule). Chosen on the coastline cases (docs/quality.md, "Session 8
/// (qual8b)"): a steeper cap (growth 1-16) gains less, a flatter one (0.25)
/// or one from every finer node (no ratio limit) loses, and without the walk
/// ratio gmsh_t4 and gmsh_stator lose a little minimum SJ / regularity.
inline constexpr double kLineNodeGrowth = 0.5;
inline constexpr double kLineNodeRatio = 2.0;
inline constexpr double kLineNodeWalkRatio = 4.0;

/// As line_node_fractions (same node count k - 1), but the wanted length
/// along the line is also capped by the loop it splits (the size field
/// above), so a line passing close to a moderately finer part of the boundary
/// is spaced finer there, and its nodes carry that finer spacing into the
/// later splits. Much finer nodes (beyond kLineNodeRatio) are left to the
/// split admissibility rule (src/split/split_admissibility.*). When the cap nowhere binds the result is
/// exactly line_node_fractions'. O(walk size + samples) per line.
void graded_line_fractions(const WorkMesh& work, const Walk& walk, NodeId a, NodeId b, int k,
                           std::vector<double>& fractions, std::vector<double>& sizes);

}  // namespace quadsplit::detail
