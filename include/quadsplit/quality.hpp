#pragma once
/// \file quality.hpp
/// Element quality measures and a mesh-wide summary.

#include <array>
#include <vector>

#include "quadsplit/mesh.hpp"

namespace quadsplit {

/// Scaled Jacobian of a quad: min over its corners of cross(e1,e2)/(|e1||e2|),
/// e1, e2 the edges leaving the corner (1 for a rectangle, <= 0 when not convex).
double scaled_jacobian(const std::array<Point, 4>& q);

/// Minimum and maximum interior angle of a quad, degrees.
std::array<double, 2> angle_range_deg(const std::array<Point, 4>& q);

/// Longest over shortest edge of a quad.
double aspect_ratio(const std::array<Point, 4>& q);

/// Mesh-wide quality figures (the report's "quality" object).
struct QualitySummary {
  double min_scaled_jacobian = 0.0;
  double mean_scaled_jacobian = 0.0;
  double p5_scaled_jacobian = 0.0;      ///< 5th percentile
  double min_angle_deg = 0.0;
  double max_angle_deg = 0.0;
  double fraction_angles_45_135 = 0.0;  ///< quads with all angles in [45,135]
  double max_aspect_ratio = 0.0;
  double mean_aspect_ratio = 0.0;
  double irregular_vertex_fraction = 0.0;  ///< interior nodes with valence != 4
};

/// Quad corners as points.
std::array<Point, 4> quad_points(const QuadMesh& mesh, std::size_t quad);

/// Per-quad scaled Jacobian.
std::vector<double> scaled_jacobians(const QuadMesh& mesh);

/// Summary over the whole mesh. Interior nodes (for irregularity) are the
/// nodes not on the mesh boundary (edges used by one quad).
QualitySummary summarize_quality(const QuadMesh& mesh);

}  // namespace quadsplit
