// Mesh-wide quality summary and histograms from one pass over the quads:
// scaled Jacobian statistics, angles, aspect ratio and the fraction of
// irregular interior vertices.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <future>
#include <limits>
#include <numbers>
#include <thread>
#include <utility>
#include <vector>

#include "quadsplit/quality.hpp"
#include "quality/irregular_vertices.hpp"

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

constexpr std::size_t kSjBins = 20;
constexpr std::size_t kAngleBins = 36;
// Quads per chunk: fixed, so partial sums (and hence the mean) do not
// depend on the thread count.
constexpr std::size_t kChunk = 1 << 15;

// What one chunk of quads contributes. Histogram bins as in distribution.cpp
// (value == max in the last bin, NaN and values below min in `below`).
struct Partial {
  double min_sj = std::numeric_limits<double>::infinity();
  double sj_sum = 0.0;
  double min_angle = 360.0;
  double max_angle = 0.0;
  std::size_t within_45_135 = 0;
  double max_aspect = 0.0;
  double aspect_sum = 0.0;
  std::array<std::size_t, kSjBins> sj_counts{};
  std::size_t sj_below = 0, sj_above = 0;
  std::array<std::size_t, kAngleBins> angle_counts{};
  std::size_t angle_below = 0, angle_above = 0;
};

template <std::size_t Bins>
void add_to(std::array<std::size_t, Bins>& counts, std::size_t& below, std::size_t& above, double min, double max,
            double value) {
  if (std::isnan(value) || value < min) {
    ++below;
  } else if (value > max) {
    ++above;
  } else {
    auto bin = static_cast<std::size_t>((value - min) / (max - min) * static_cast<double>(Bins));
    ++counts[std::min(bin, Bins - 1)];
  }
}

// The same expressions as quality.cpp (scaled_jacobian, angle_range_deg,
// aspect_ratio) and distribution.cpp (angle_histogram), so every value is
// bit for bit the one those functions give.
void measure(const QuadMesh& mesh, std::size_t begin, std::size_t end, double* sj_out, Partial& part) {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  for (std::size_t i = begin; i < end; ++i) {
    const auto& ids = mesh.quads[i];
    const std::array<Point, 4> q{mesh.nodes[ids[0]], mesh.nodes[ids[1]], mesh.nodes[ids[2]], mesh.nodes[ids[3]]};
    std::array<double, 4> ex{}, ey{}, len{};  // edge k: corner k to corner k+1
    for (std::size_t k = 0; k < 4; ++k) {
      ex[k] = q[(k + 1) % 4].x - q[k].x;
      ey[k] = q[(k + 1) % 4].y - q[k].y;
      len[k] = std::sqrt(ex[k] * ex[k] + ey[k] * ey[k]);
    }
    double sj = std::numeric_limits<double>::infinity();
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    double shortest = std::numeric_limits<double>::infinity(), longest = 0.0;
    for (std::size_t k = 0; k < 4; ++k) {
      const std::size_t p = (k + 3) % 4;  // the edge into corner k has the previous corner's length
      // Not -ex[p]: the sign of a zero difference decides atan2 at a degenerate corner.
      const double nx = ex[k], ny = ey[k], px = q[p].x - q[k].x, py = q[p].y - q[k].y;
      const double cross = nx * py - ny * px;
      const double scale = len[k] * len[p];
      sj = std::min(sj, scale > 0.0 ? cross / scale : 0.0);
      double angle = std::atan2(cross, nx * px + ny * py);
      if (angle < 0.0) angle += 2.0 * std::numbers::pi;
      const double deg = angle * kDeg;
      lo = std::min(lo, deg);
      hi = std::max(hi, deg);
      add_to(part.angle_counts, part.angle_below, part.angle_above, 0.0, 180.0, deg);
      shortest = std::min(shortest, len[k]);
      longest = std::max(longest, len[k]);
    }
    sj_out[i] = sj;
    part.min_sj = std::min(part.min_sj, sj);
    part.sj_sum += sj;
    add_to(part.sj_counts, part.sj_below, part.sj_above, -1.0, 1.0, sj);
    part.min_angle = std::min(part.min_angle, lo);
    part.max_angle = std::max(part.max_angle, hi);
    if (lo >= 45.0 && hi <= 135.0) ++part.within_45_135;
    const double ar = shortest > 0.0 ? longest / shortest : std::numeric_limits<double>::infinity();
    part.max_aspect = std::max(part.max_aspect, ar);
    part.aspect_sum += ar;
  }
}

int thread_count(int requested, std::size_t chunks) {
  const unsigned t = requested > 0 ? static_cast<unsigned>(requested) : std::max(1u, std::thread::hardware_concurrency());
  return static_cast<int>(std::min<std::size_t>(t, chunks));
}

}  // namespace

QualityOverview quality_overview(const QuadMesh& mesh, int threads) {
  QualityOverview out;
  out.scaled_jacobian = {-1.0, 1.0, std::vector<std::size_t>(kSjBins, 0), 0, 0};
  out.angle_deg = {0.0, 180.0, std::vector<std::size_t>(kAngleBins, 0), 0, 0};
  if (mesh.quads.empty()) return out;
  const std::size_t n = mesh.quads.size();
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  const int t = thread_count(threads, chunks);
  // The valence count runs beside the quad pass when there is a thread for it.
  std::future<double> irregular;
  if (t > 1) irregular = std::async(std::launch::async, [&] { return detail::irregular_vertex_fraction(mesh); });

  std::vector<double> sj(n);
  std::vector<Partial> parts(chunks);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t c; (c = next.fetch_add(1)) < chunks;)
      measure(mesh, c * kChunk, std::min(n, (c + 1) * kChunk), sj.data(), parts[c]);
  };
  std::vector<std::thread> pool;
  for (int k = 2; k < t; ++k) pool.emplace_back(work);  // with t > 1, one thread counts valences first
  work();
  for (std::thread& th : pool) th.join();

  QualitySummary& s = out.summary;
  s.min_scaled_jacobian = std::numeric_limits<double>::infinity();
  s.min_angle_deg = 360.0;
  s.max_angle_deg = 0.0;
  double sj_sum = 0.0, aspect_sum = 0.0;
  std::size_t within = 0;
  for (const Partial& p : parts) {  // in chunk order: the same sums for every thread count
    s.min_scaled_jacobian = std::min(s.min_scaled_jacobian, p.min_sj);
    sj_sum += p.sj_sum;
    s.min_angle_deg = std::min(s.min_angle_deg, p.min_angle);
    s.max_angle_deg = std::max(s.max_angle_deg, p.max_angle);
    within += p.within_45_135;
    s.max_aspect_ratio = std::max(s.max_aspect_ratio, p.max_aspect);
    aspect_sum += p.aspect_sum;
    for (std::size_t b = 0; b < kSjBins; ++b) out.scaled_jacobian.counts[b] += p.sj_counts[b];
    out.scaled_jacobian.below += p.sj_below;
    out.scaled_jacobian.above += p.sj_above;
    for (std::size_t b = 0; b < kAngleBins; ++b) out.angle_deg.counts[b] += p.angle_counts[b];
    out.angle_deg.below += p.angle_below;
    out.angle_deg.above += p.angle_above;
  }
  const auto count = static_cast<double>(n);
  s.mean_scaled_jacobian = sj_sum / count;
  s.fraction_angles_45_135 = static_cast<double>(within) / count;
  s.mean_aspect_ratio = aspect_sum / count;
  s.p5_scaled_jacobian = quantile(sj, 0.05);
  s.irregular_vertex_fraction = t > 1 ? irregular.get() : detail::irregular_vertex_fraction(mesh);
  return out;
}

QualitySummary summarize_quality(const QuadMesh& mesh) { return quality_overview(mesh, 1).summary; }

}  // namespace quadsplit
