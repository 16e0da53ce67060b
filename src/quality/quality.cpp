// Per-quad quality measures: scaled Jacobian, corner angles, edge aspect ratio.
#include "quadsplit/quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace quadsplit {
namespace {

struct Vec {
  double x;
  double y;
};

Vec operator-(const Point& a, const Point& b) { return {a.x - b.x, a.y - b.y}; }
double cross(const Vec& a, const Vec& b) { return a.x * b.y - a.y * b.x; }
double dot(const Vec& a, const Vec& b) { return a.x * b.x + a.y * b.y; }
double length(const Vec& v) { return std::sqrt(v.x * v.x + v.y * v.y); }  // no overflow guard needed: hypot is slow

/// Edge to the next corner (e1) and to the previous corner (e2) of corner k.
struct Corner {
  Vec to_next;
  Vec to_prev;
};

Corner corner(const std::array<Point, 4>& q, std::size_t k) {
  return {q[(k + 1) % 4] - q[k], q[(k + 3) % 4] - q[k]};
}

}  // namespace

double scaled_jacobian(const std::array<Point, 4>& q) {
  double result = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < 4; ++k) {
    const Corner c = corner(q, k);
    const double scale = length(c.to_next) * length(c.to_prev);
    // A corner with a zero-length edge has no direction: count it as degenerate (0).
    const double value = scale > 0.0 ? cross(c.to_next, c.to_prev) / scale : 0.0;
    result = std::min(result, value);
  }
  return result;
}

std::array<double, 2> angle_range_deg(const std::array<Point, 4>& q) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (std::size_t k = 0; k < 4; ++k) {
    const Corner c = corner(q, k);
    // Counter-clockwise sweep from the next edge to the previous edge covers
    // the interior of a counter-clockwise quad, so reflex corners exceed 180.
    double angle = std::atan2(cross(c.to_next, c.to_prev), dot(c.to_next, c.to_prev));
    if (angle < 0.0) angle += 2.0 * std::numbers::pi;
    angle *= 180.0 / std::numbers::pi;
    lo = std::min(lo, angle);
    hi = std::max(hi, angle);
  }
  return {lo, hi};
}

double aspect_ratio(const std::array<Point, 4>& q) {
  double shortest = std::numeric_limits<double>::infinity();
  double longest = 0.0;
  for (std::size_t k = 0; k < 4; ++k) {
    const double l = length(q[(k + 1) % 4] - q[k]);
    shortest = std::min(shortest, l);
    longest = std::max(longest, l);
  }
  return shortest > 0.0 ? longest / shortest : std::numeric_limits<double>::infinity();
}

std::array<Point, 4> quad_points(const QuadMesh& mesh, std::size_t quad) {
  const auto& ids = mesh.quads[quad];
  return {mesh.nodes[ids[0]], mesh.nodes[ids[1]], mesh.nodes[ids[2]], mesh.nodes[ids[3]]};
}

std::vector<double> scaled_jacobians(const QuadMesh& mesh) {
  std::vector<double> result(mesh.quads.size());
  for (std::size_t i = 0; i < mesh.quads.size(); ++i) result[i] = scaled_jacobian(quad_points(mesh, i));
  return result;
}

}  // namespace quadsplit
