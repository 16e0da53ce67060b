// Comparison of two meshes for tests: the same quads and bit-identical node
// coordinates (e.g. the same input meshed with 1 and 2 threads).
#pragma once

#include <cstddef>

#include "quadsplit/quadsplit.hpp"

namespace quadsplit::testing {

inline bool same_mesh(const QuadMesh& a, const QuadMesh& b) {
  if (a.quads != b.quads || a.nodes.size() != b.nodes.size()) return false;
  for (std::size_t i = 0; i < a.nodes.size(); ++i)
    if (a.nodes[i].x != b.nodes[i].x || a.nodes[i].y != b.nodes[i].y) return false;
  return true;
}

}  // namespace quadsplit::testing
