#pragma once
/// \file sample_meshes.hpp
/// Hand-built meshes shared by the writer tests and the reader checks.

#include <cmath>

#include "quadsplit/mesh.hpp"

namespace quadsplit::samples {

/// Two unit squares side by side: nodes (0,0),(1,0),(2,0),(0,1),(1,1),(2,1).
/// Bottom and top edges carry tag 3 ("wall"), left and right tag 7 ("ends");
/// the shared edge is a leader of tag 5 (no name).
inline QuadMesh two_quad_mesh() {
  QuadMesh m;
  m.nodes = {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {2, 1}};
  m.quads = {{0, 1, 4, 3}, {1, 2, 5, 4}};
  m.boundary_edges = {{0, 1, 3}, {1, 2, 3}, {2, 5, 7}, {5, 4, 3}, {4, 3, 3}, {3, 0, 7}};
  m.leader_edges = {{1, 4, 5}};
  m.tag_names = {{3, "wall"}, {7, "ends"}};
  return m;
}

/// A structured nx-by-ny grid, smoothly warped so quad shapes vary (all stay
/// convex). Boundary tags per side: 1 bottom, 2 right, 3 top (named), 4 left
/// (unnamed); the grid column at i = nx/2 is a leader of tag 10 ("cut").
inline QuadMesh warped_grid_mesh(int nx, int ny) {
  QuadMesh m;
  const auto id = [nx](int i, int j) { return static_cast<std::int32_t>(j * (nx + 1) + i); };
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const double x = i + 0.25 * std::sin(0.9 * j) + 0.01 * i * j;
      const double y = j + 0.25 * std::sin(0.7 * i);
      m.nodes.push_back({x, y});
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  }
  for (int i = 0; i < nx; ++i) m.boundary_edges.push_back({id(i, 0), id(i + 1, 0), 1});
  for (int j = 0; j < ny; ++j) m.boundary_edges.push_back({id(nx, j), id(nx, j + 1), 2});
  for (int i = nx; i > 0; --i) m.boundary_edges.push_back({id(i, ny), id(i - 1, ny), 3});
  for (int j = ny; j > 0; --j) m.boundary_edges.push_back({id(0, j), id(0, j - 1), 4});
  for (int j = 0; j < ny; ++j) m.leader_edges.push_back({id(nx / 2, j), id(nx / 2, j + 1), 10});
  m.tag_names = {{1, "bottom"}, {2, "right"}, {3, "top"}, {10, "cut"}};
  return m;
}

}  // namespace quadsplit::samples
