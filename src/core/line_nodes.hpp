#pragma once
// How many nodes a new straight line gets and where they go: the wanted edge
// length varies linearly between the spacings at its two ends and is capped
// by the domain's size sources.

#include <vector>

#include "core/work_mesh.hpp"

namespace quadsplit::detail {

/// The real-valued number of edges the line from a to b wants.
double wanted_edges(const WorkMesh& work, NodeId a, NodeId b);

/// Fractions (0, 1) along the line from a to b of k - 1 interior nodes
/// spaced by the wanted edge length, and the wanted length at each.
void line_node_fractions(const WorkMesh& work, NodeId a, NodeId b, int k, std::vector<double>& fractions,
                         std::vector<double>& sizes);

}  // namespace quadsplit::detail
