#pragma once
// Even boundary counts for subdivided boundaries: the mesher needs every face
// of the domain (a closed walk of loop and leader edges, leader edges seen
// from both sides) to have an even number of edges.

#include <utility>
#include <vector>

#include "io/poly_graph.hpp"
#include "quadsplit/domain.hpp"

namespace quadsplit::detail::poly {

/// Adds one piece to some segments so that every face walk inside the domain
/// has an even edge count. Face walks are the nodes of the dual graph, those
/// outside the domain merged into one free node; the segments bumped lie on a
/// spanning forest of it built longest segment first (so a plain region gets
/// its longest segment bumped), fixed from the leaves up.
/// `depth[l]` is the nesting depth of loop l of `d`.
void make_face_walks_even(const std::vector<Point>& points, const std::vector<std::pair<int, int>>& segments,
                          const std::vector<double>& lengths, const Decomposition& d,
                          const std::vector<int>& depth, std::vector<int>& pieces);

}  // namespace quadsplit::detail::poly
