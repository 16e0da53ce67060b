#pragma once
/// \file check.hpp
/// The invariant check every mesh passes before mesh() returns it.

#include <string>
#include <vector>

#include "quadsplit/domain.hpp"
#include "quadsplit/mesh.hpp"

namespace quadsplit {

/// Result of check_mesh: empty problems means valid.
struct CheckReport {
  std::vector<std::string> problems;  ///< human-readable, at most a few per kind
  bool ok() const { return problems.empty(); }
};

/// Check a mesh on its own: every cell a quad of four distinct nodes, counter-clockwise,
/// every corner strictly convex (exact orientation test), conforming (each edge
/// in one or two quads with opposite directions, no node inside another edge).
CheckReport check_mesh(const QuadMesh& mesh);

/// check_mesh plus the domain: every input node is a mesh node, every input
/// loop edge is a mesh boundary edge, every leader edge a mesh edge, the mesh
/// boundary is exactly the input loops, and the quad areas sum to the domain
/// area (relative 1e-9).
CheckReport check_mesh(const QuadMesh& mesh, const Domain& domain);

}  // namespace quadsplit
