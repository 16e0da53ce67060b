// Linear-time count of irregular interior nodes.
#include "quality/irregular_vertices.hpp"

#include <cstdint>
#include <vector>

namespace quadsplit::detail {

/// Interior nodes and those whose valence (distinct incident edges) is not 4.
/// A node is interior when it belongs to a quad and lies on no edge used by
/// exactly one quad.
///
/// Linear time: the quad corners are bucketed by node (counting sort), then
/// each node's neighbours along quad sides are counted (a stamp per node
/// marks the ones already seen for the current node). A side a-b of a quad puts b once in a's list and a once
/// in b's, so the number of times b appears in a's list is the number of
/// quads using edge a-b; a side a-a (a degenerate quad) puts a twice in a's
/// list. Same result as sorting all edges.
IrregularCount count_irregular_vertices(std::size_t node_count, std::span<const std::array<std::int32_t, 4>> quads) {
  std::vector<std::uint32_t> start(node_count + 1, 0);
  for (const auto& q : quads)
    for (std::int32_t n : q) ++start[static_cast<std::size_t>(n) + 1];
  for (std::size_t n = 0; n < node_count; ++n) start[n + 1] += start[n];
  // corner_of[start[n] ..]: (quad << 2 | corner) for every corner at node n.
  std::vector<std::uint32_t> corner_of(start[node_count]);
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < quads.size(); ++i)
      for (std::uint32_t k = 0; k < 4; ++k)
        corner_of[fill[static_cast<std::size_t>(quads[i][k])]++] = static_cast<std::uint32_t>(i << 2) | k;
  }

  // uses[m]: how often m is in node n's list, valid while seen_by[m] == n.
  std::vector<std::int32_t> seen_by(node_count, -1);
  std::vector<std::uint32_t> uses(node_count, 0);
  IrregularCount count;
  for (std::size_t n = 0; n < node_count; ++n) {
    if (start[n] == start[n + 1]) continue;  // in no quad
    const auto self = static_cast<std::int32_t>(n);
    const auto for_each_neighbour = [&](auto&& f) {
      for (std::uint32_t c = start[n]; c < start[n + 1]; ++c) {
        const auto& q = quads[corner_of[c] >> 2];
        const std::uint32_t k = corner_of[c] & 3u;
        f(static_cast<std::size_t>(q[(k + 1) % 4]));
        f(static_cast<std::size_t>(q[(k + 3) % 4]));
      }
    };
    int valence = 0;
    for_each_neighbour([&](std::size_t m) {
      if (seen_by[m] != self) {
        seen_by[m] = self;
        uses[m] = 0;
        // An edge a-a adds 2 to a's valence (as both of its ends), and appears twice per use.
        valence += m == n ? 2 : 1;
      }
      ++uses[m];
    });
    bool boundary = false;
    for_each_neighbour([&](std::size_t m) { boundary = boundary || uses[m] == (m == n ? 2u : 1u); });
    if (boundary) continue;
    ++count.interior;
    if (valence != 4) ++count.irregular;
  }
  return count;
}

double irregular_vertex_fraction(const QuadMesh& mesh) {
  const IrregularCount c = count_irregular_vertices(mesh.nodes.size(), mesh.quads);
  return c.interior == 0 ? 0.0 : static_cast<double>(c.irregular) / static_cast<double>(c.interior);
}

}  // namespace quadsplit::detail
