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

/// A quad of low quality: its index, scaled Jacobian and centre (corner average).
struct WorstQuad {
  std::size_t quad = 0;
  double scaled_jacobian = 0.0;
  Point centre;
};

/// The `count` quads of lowest scaled Jacobian, worst first (ties by index).
std::vector<WorstQuad> worst_quads(const QuadMesh& mesh, std::size_t count);

/// Counts of values in equal bins over [min, max]; a value equal to max is in
/// the last bin, values outside (and NaN, counted as below) in below/above.
struct Histogram {
  double min = 0.0;
  double max = 0.0;
  std::vector<std::size_t> counts;
  std::size_t below = 0;
  std::size_t above = 0;
};

/// Per-quad scaled Jacobian in `bins` bins over [-1, 1].
Histogram scaled_jacobian_histogram(const QuadMesh& mesh, std::size_t bins = 20);

/// Every interior angle of every quad, degrees, in `bins` bins over [0, 180]
/// (reflex corners of non-convex quads are counted in `above`).
Histogram angle_histogram(const QuadMesh& mesh, std::size_t bins = 36);

/// The summary and both histograms (default bins) from one pass over the
/// quads (each corner's angle and scaled Jacobian computed once), the quads
/// cut into fixed chunks shared by `threads` threads (0 = every core). The
/// chunks do not depend on the thread count and their partial sums are added
/// in chunk order, so the result is the same for every thread count; it
/// equals summarize_quality and the two histogram functions (the mean up to
/// the order of the additions).
struct QualityOverview {
  QualitySummary summary;
  Histogram scaled_jacobian;
  Histogram angle_deg;
};
QualityOverview quality_overview(const QuadMesh& mesh, int threads = 1);

}  // namespace quadsplit
