#include "core/line_nodes.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/line_spacing.hpp"

namespace quadsplit::detail {
namespace {

constexpr int kSamples = 64;

double source_size(const std::vector<SizeSource>& sources, const Point& p) {
  double h = INFINITY;
  for (const SizeSource& s : sources)
    h = std::min(h, s.size + (s.growth - 1.0) * std::hypot(p.x - s.at.x, p.y - s.at.y));
  return h;
}

// Wanted edge length at fraction u of the line, and the cumulative integral
// of 1/h (in edges) at kSamples + 1 sample points.
void integrate(const WorkMesh& work, NodeId a, NodeId b, std::vector<double>& cum) {
  const Point pa = work.pts[a], pb = work.pts[b];
  const double len = std::hypot(pb.x - pa.x, pb.y - pa.y);
  const double ha = work.spacing[a], hb = work.spacing[b];
  auto h_at = [&](double u) {
    const double lin = ha + (hb - ha) * u;
    const double src = source_size(work.size_sources, {pa.x + (pb.x - pa.x) * u, pa.y + (pb.y - pa.y) * u});
    const double h = std::min(lin > 0 ? lin : src, src);
    return h > 0 && std::isfinite(h) ? h : len;
  };
  cum.assign(kSamples + 1, 0.0);
  double prev = 1.0 / h_at(0.0);
  for (int i = 1; i <= kSamples; ++i) {
    const double cur = 1.0 / h_at(static_cast<double>(i) / kSamples);
    cum[i] = cum[i - 1] + 0.5 * (prev + cur) * len / kSamples;
    prev = cur;
  }
}

}  // namespace

double line_node_limit(double want, int k1, int k2) {
  if (want + 2.0 <= std::max(k1, k2)) return want;
  return std::min(want, std::max(0.0, std::min(k1, k2) - 4.0));
}

double wanted_edges(const WorkMesh& work, NodeId a, NodeId b) {
  const Point& pa = work.pts[a];
  const Point& pb = work.pts[b];
  const double len = std::hypot(pb.x - pa.x, pb.y - pa.y);
  if (work.size_sources.empty()) return edges_on_line(len, work.spacing[a], work.spacing[b]);
  std::vector<double> cum;
  integrate(work, a, b, cum);
  return cum.back();
}

void line_node_fractions(const WorkMesh& work, NodeId a, NodeId b, int k, std::vector<double>& fractions,
                         std::vector<double>& sizes) {
  fractions.clear();
  sizes.clear();
  const Point& pa = work.pts[a];
  const Point& pb = work.pts[b];
  const double len = std::hypot(pb.x - pa.x, pb.y - pa.y);
  const double ha = work.spacing[a], hb = work.spacing[b];
  if (work.size_sources.empty()) {
    for (int t = 1; t < k; ++t) {
      const double u = len > 0 ? node_offset(t, k, len, ha, hb) / len : 0.5;
      fractions.push_back(u);
      sizes.push_back(ha + (hb - ha) * u);
    }
    return;
  }
  std::vector<double> cum;
  integrate(work, a, b, cum);
  const double total = cum.back();
  int i = 0;
  for (int t = 1; t < k; ++t) {
    const double target = total * t / k;
    while (i < kSamples - 1 && cum[i + 1] < target) ++i;
    const double span = cum[i + 1] - cum[i];
    const double u = (i + (span > 0 ? (target - cum[i]) / span : 0.5)) / kSamples;
    fractions.push_back(u);
    const double dc = span * kSamples / std::max(len, 1e-300);  // 1/h near u
    sizes.push_back(dc > 0 ? 1.0 / dc : ha + (hb - ha) * u);
  }
}

}  // namespace quadsplit::detail
