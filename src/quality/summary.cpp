// Mesh-wide quality summary: scaled Jacobian statistics, angles, aspect ratio
// and the fraction of irregular interior vertices.
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "quadsplit/quality.hpp"

namespace quadsplit {
namespace {

/// The p-quantile (0 <= p <= 1) of non-empty values, interpolating linearly
/// between the two closest ranks. Reorders `values`.
double quantile(std::vector<double>& values, double p) {
  const double position = p * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(position);
  const auto nth = values.begin() + static_cast<std::ptrdiff_t>(below);
  std::nth_element(values.begin(), nth, values.end());
  if (below + 1 == values.size()) return *nth;
  const double next = *std::min_element(nth + 1, values.end());
  return *nth + (position - static_cast<double>(below)) * (next - *nth);
}

/// Fraction of interior nodes whose valence (distinct incident edges) is not 4.
/// A node is interior when it belongs to a quad and lies on no edge used by
/// exactly one quad.
double irregular_vertex_fraction(const QuadMesh& mesh) {
  std::vector<std::pair<std::int32_t, std::int32_t>> edges;
  edges.reserve(4 * mesh.quads.size());
  for (const auto& q : mesh.quads) {
    for (std::size_t k = 0; k < 4; ++k) edges.emplace_back(std::minmax(q[k], q[(k + 1) % 4]));
  }
  std::sort(edges.begin(), edges.end());

  std::vector<int> valence(mesh.nodes.size(), 0);
  std::vector<bool> on_boundary(mesh.nodes.size(), false);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    const auto [a, b] = edges[i];
    ++valence[a];
    ++valence[b];
    if (j - i == 1) on_boundary[a] = on_boundary[b] = true;
    i = j;
  }

  std::size_t interior = 0;
  std::size_t irregular = 0;
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
    if (valence[n] == 0 || on_boundary[n]) continue;
    ++interior;
    if (valence[n] != 4) ++irregular;
  }
  return interior == 0 ? 0.0 : static_cast<double>(irregular) / static_cast<double>(interior);
}

}  // namespace

QualitySummary summarize_quality(const QuadMesh& mesh) {
  QualitySummary s;
  if (mesh.quads.empty()) return s;

  std::vector<double> sj = scaled_jacobians(mesh);
  s.min_scaled_jacobian = *std::min_element(sj.begin(), sj.end());
  double sj_sum = 0.0;
  for (double v : sj) sj_sum += v;

  s.min_angle_deg = 360.0;
  s.max_angle_deg = 0.0;
  std::size_t within_45_135 = 0;
  double aspect_sum = 0.0;
  for (std::size_t i = 0; i < mesh.quads.size(); ++i) {
    const auto q = quad_points(mesh, i);
    const auto [lo, hi] = angle_range_deg(q);
    s.min_angle_deg = std::min(s.min_angle_deg, lo);
    s.max_angle_deg = std::max(s.max_angle_deg, hi);
    if (lo >= 45.0 && hi <= 135.0) ++within_45_135;
    const double ar = aspect_ratio(q);
    s.max_aspect_ratio = std::max(s.max_aspect_ratio, ar);
    aspect_sum += ar;
  }

  const auto count = static_cast<double>(mesh.quads.size());
  s.mean_scaled_jacobian = sj_sum / count;
  s.p5_scaled_jacobian = quantile(sj, 0.05);
  s.fraction_angles_45_135 = static_cast<double>(within_45_135) / count;
  s.mean_aspect_ratio = aspect_sum / count;
  s.irregular_vertex_fraction = irregular_vertex_fraction(mesh);
  return s;
}

}  // namespace quadsplit
