// An n x n grid of unit cells as a WorkMesh, boundary nodes fixed: the
// smallest regular mesh for tests of the clean-up and smoothing stages.
#pragma once

#include "core/work_mesh.hpp"

namespace quadsplit::testing {

inline detail::WorkMesh work_mesh_grid(int n) {
  detail::WorkMesh w;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      w.add_node({static_cast<double>(i), static_cast<double>(j)}, 1.0, i == 0 || j == 0 || i == n || j == n, 4);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const detail::NodeId a = j * (n + 1) + i;
      w.quads.push_back({a, a + 1, a + n + 2, a + n + 1});
    }
  w.clearance = 1e-9;
  return w;
}

}  // namespace quadsplit::testing
