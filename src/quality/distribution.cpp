// Where quality is poor: the worst quads by scaled Jacobian, and histograms
// of the scaled Jacobian and of the corner angles.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "quadsplit/quality.hpp"

namespace quadsplit {
namespace {

void add(Histogram& h, double value) {
  if (std::isnan(value) || value < h.min) {
    ++h.below;
  } else if (value > h.max) {
    ++h.above;
  } else {
    const auto bins = h.counts.size();
    auto bin = static_cast<std::size_t>((value - h.min) / (h.max - h.min) * static_cast<double>(bins));
    ++h.counts[std::min(bin, bins - 1)];
  }
}

Histogram empty_histogram(double min, double max, std::size_t bins) {
  Histogram h;
  h.min = min;
  h.max = max;
  h.counts.assign(std::max<std::size_t>(bins, 1), 0);
  return h;
}

}  // namespace

std::vector<WorstQuad> worst_quads(const QuadMesh& mesh, std::size_t count) {
  const std::vector<double> sj = scaled_jacobians(mesh);
  std::vector<std::size_t> order(sj.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto worse = [&](std::size_t a, std::size_t b) {
    // NaN (no direction) counts as worst.
    const bool na = std::isnan(sj[a]);
    const bool nb = std::isnan(sj[b]);
    if (na != nb) return na;
    if (!na && sj[a] != sj[b]) return sj[a] < sj[b];
    return a < b;
  };
  const std::size_t k = std::min(count, order.size());
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k), order.end(), worse);
  std::vector<WorstQuad> result;
  result.reserve(k);
  for (std::size_t i = 0; i < k; ++i) {
    const auto q = quad_points(mesh, order[i]);
    const Point centre{(q[0].x + q[1].x + q[2].x + q[3].x) / 4.0, (q[0].y + q[1].y + q[2].y + q[3].y) / 4.0};
    result.push_back({order[i], sj[order[i]], centre});
  }
  return result;
}

Histogram scaled_jacobian_histogram(const QuadMesh& mesh, std::size_t bins) {
  Histogram h = empty_histogram(-1.0, 1.0, bins);
  for (double v : scaled_jacobians(mesh)) add(h, v);
  return h;
}

Histogram angle_histogram(const QuadMesh& mesh, std::size_t bins) {
  Histogram h = empty_histogram(0.0, 180.0, bins);
  for (std::size_t i = 0; i < mesh.quads.size(); ++i) {
    const auto q = quad_points(mesh, i);
    for (std::size_t k = 0; k < 4; ++k) {
      const Point& p = q[k];
      const Point& next = q[(k + 1) % 4];
      const Point& prev = q[(k + 3) % 4];
      const double ax = next.x - p.x, ay = next.y - p.y, bx = prev.x - p.x, by = prev.y - p.y;
      // As angle_range_deg: the counter-clockwise sweep from the next to the previous edge.
      double angle = std::atan2(ax * by - ay * bx, ax * bx + ay * by);
      if (angle < 0.0) angle += 2.0 * std::numbers::pi;
      add(h, angle * 180.0 / std::numbers::pi);
    }
  }
  return h;
}

}  // namespace quadsplit
