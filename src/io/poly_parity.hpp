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

/// A face of the domain with an odd edge count.
struct OddFace {
  std::vector<int> segments;  ///< around the face, each once (sorted)
  long long edges = 0;        ///< leader edges counted on both sides
};

/// Fixed boundary check beyond the regions' totals: leaders that cut a region
/// into parts need every part even too. A face walk is a whole face unless a
/// hole of its region is a separate piece of the graph (then it may sit in
/// the face, and only the region total is checked). `region[l]` is the outer
/// loop of loop l's region. Returns the odd faces found.
std::vector<OddFace> odd_faces(const std::vector<Point>& points, const std::vector<std::pair<int, int>>& segments,
                               const Decomposition& d, const std::vector<int>& depth, const std::vector<int>& region,
                               const std::vector<int>& pieces);

}  // namespace quadsplit::detail::poly
