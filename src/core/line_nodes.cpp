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

namespace quadsplit::detail {

void graded_line_fractions(const WorkMesh& work, const Walk& walk, NodeId a, NodeId b, int k,
                           std::vector<double>& fractions, std::vector<double>& sizes) {
  const Point pa = work.pts[a], pb = work.pts[b];
  const double dx = pb.x - pa.x, dy = pb.y - pa.y;
  const double len2 = dx * dx + dy * dy;
  const double len = std::sqrt(len2);
  if (k < 2 || !(len > 0.0)) {
    line_node_fractions(work, a, b, k, fractions, sizes);
    return;
  }
  const int samples = std::max(kSamples, 4 * k);
  // The base wanted length at each sample (as line_node_fractions).
  const double ha = work.spacing[a], hb = work.spacing[b];
  static thread_local std::vector<double> h;  // reused: one line at a time per thread
  h.assign(static_cast<std::size_t>(samples) + 1, 0.0);
  double hmax = 0.0;
  for (int i = 0; i <= samples; ++i) {
    const double u = static_cast<double>(i) / samples;
    double lin = ha + (hb - ha) * u;
    if (!work.size_sources.empty()) {
      const double src = source_size(work.size_sources, {pa.x + dx * u, pa.y + dy * u});
      lin = std::min(lin > 0 ? lin : src, src);
    }
    h[i] = lin > 0 && std::isfinite(lin) ? lin : len;
    hmax = std::max(hmax, h[i]);
  }
  // Walk nodes whose cap can bind somewhere on the line: finer than the
  // line's coarsest wanted length, but not by more than kLineNodeRatio.
  // A walk of nearly even spacing keeps the linear rule.
  double smin = INFINITY, smax = 0.0;
  for (NodeId v : walk) {
    smin = std::min(smin, work.spacing[v]);
    smax = std::max(smax, work.spacing[v]);
  }
  if (!(smax >= kLineNodeWalkRatio * smin)) {
    line_node_fractions(work, a, b, k, fractions, sizes);
    return;
  }
  bool binds = false;
  for (NodeId v : walk) {
    if (v == a || v == b) continue;
    const double sv = work.spacing[v];
    if (!(sv > 0.0) || sv >= hmax || sv * kLineNodeRatio < hmax) continue;
    const Point& p = work.pts[v];
    const double t = std::clamp(((p.x - pa.x) * dx + (p.y - pa.y) * dy) / len2, 0.0, 1.0);
    const double d = std::hypot(p.x - pa.x - t * dx, p.y - pa.y - t * dy);
    if (sv + kLineNodeGrowth * d >= hmax) continue;
    // Only the samples within reach: |u - t| len <= (hmax - sv) / growth.
    const double reach = (hmax - sv) / kLineNodeGrowth / len;
    const int lo = std::max(0, static_cast<int>(std::floor((t - reach) * samples)));
    const int hi = std::min(samples, static_cast<int>(std::ceil((t + reach) * samples)));
    for (int i = lo; i <= hi; ++i) {
      const double u = static_cast<double>(i) / samples;
      const double cap = sv + kLineNodeGrowth * std::hypot(p.x - pa.x - u * dx, p.y - pa.y - u * dy);
      if (cap < h[i]) {
        h[i] = cap;
        binds = true;
      }
    }
  }
  if (!binds) {
    line_node_fractions(work, a, b, k, fractions, sizes);
    return;
  }
  // k - 1 nodes at equal steps of the integral of 1/h.
  static thread_local std::vector<double> cum;
  cum.assign(static_cast<std::size_t>(samples) + 1, 0.0);
  for (int i = 1; i <= samples; ++i) cum[i] = cum[i - 1] + 0.5 * (1.0 / h[i - 1] + 1.0 / h[i]) * len / samples;
  const double total = cum.back();
  fractions.clear();
  sizes.clear();
  int i = 0;
  for (int t = 1; t < k; ++t) {
    const double target = total * t / k;
    while (i < samples - 1 && cum[i + 1] < target) ++i;
    const double span = cum[i + 1] - cum[i];
    const double w = span > 0 ? (target - cum[i]) / span : 0.5;
    fractions.push_back((i + w) / samples);
    sizes.push_back(h[i] + (h[i + 1] - h[i]) * w);
  }
}

}  // namespace quadsplit::detail
