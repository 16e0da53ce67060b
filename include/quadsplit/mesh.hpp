#pragma once
/// \file mesh.hpp
/// The mesher's entry point: quadsplit::mesh(domain, options) -> QuadMesh.

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "quadsplit/domain.hpp"

namespace quadsplit {

/// Weights of the splitting-line cost F = angle*phi + structure*sigma +
/// node_error*eta + length*l + area*alpha (Bastian & Li 2003 defaults).
struct CostWeights {
  double angle = 0.52;       ///< c1, perpendicularity / angle bisection (phi)
  double structure = 0.17;   ///< c2, ideal element count at the end nodes (sigma)
  double node_error = 0.0;   ///< c3, node-count error of the new line (eta)
  double length = 0.17;      ///< c4, split length over the domain's bounding-box diagonal
  double area = 0.14;        ///< c5, area balance of the two halves (alpha)
};

/// Options of quadsplit::mesh.
struct MeshOptions {
  CostWeights weights;
  int smooth_sweeps = 10;     ///< Laplacian sweeps; 0 skips smoothing
  double relaxation = 1.0;    ///< SOR factor of each smoothing move (0, 2)
  /// Worker threads, 0 = every core. The result never depends on it; the
  /// splitting is sequential today, so this is accepted and validated only.
  int threads = 0;
  /// Refuse a domain whose estimated quad count (about area / mean boundary
  /// edge length^2, plus what the size sources add) exceeds this, with an
  /// InputError before any splitting; 0 = no limit. The CLI's --max-quads.
  std::size_t max_quads = 50'000'000;
};

/// A mesh edge with the tag of the input edge it came from.
struct TaggedEdge {
  std::int32_t a = 0;
  std::int32_t b = 0;
  int tag = 0;
};

/// Seconds spent in each stage of mesh().
struct StageTimes {
  double mesh = 0.0;    ///< boundary preparation, hole bridging, splitting
  double smooth = 0.0;  ///< smoothing and clean-up
};

/// The result: flat arrays.
struct QuadMesh {
  std::vector<Point> nodes;                       ///< node coordinates
  std::vector<std::array<std::int32_t, 4>> quads; ///< node indices, counter-clockwise
  std::vector<TaggedEdge> boundary_edges;         ///< one per input loop edge, a->b with the domain on the left
  std::vector<TaggedEdge> leader_edges;           ///< one per input leader edge
  std::map<int, std::string> tag_names;           ///< copied from the domain
  StageTimes times;
};

/// Mesh a domain into convex quadrilaterals that keep every input node and edge.
/// Throws InputError for a domain that cannot be meshed as given and
/// MeshingError if the result would fail check_mesh (never returns such a mesh).
QuadMesh mesh(const Domain& domain, const MeshOptions& options = {});

}  // namespace quadsplit
