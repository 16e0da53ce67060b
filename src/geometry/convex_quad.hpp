#pragma once
// Strict convexity of a quadrilateral, exactly.

#include <algorithm>
#include <cmath>

#include "geometry/predicates.hpp"

namespace quadsplit::detail {

/// True if a, b, c, d is a counter-clockwise quad with every corner strictly
/// convex (a positive turn at each corner).
inline bool strictly_convex(const Point& a, const Point& b, const Point& c, const Point& d) {
  return orient2d(d, a, b) > 0 && orient2d(a, b, c) > 0 && orient2d(b, c, d) > 0 && orient2d(c, d, a) > 0;
}

/// Squared distance from q to the closed segment [a, b] (rounded).
inline double distance_to_segment_sq(const Point& q, const Point& a, const Point& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((q.x - a.x) * dx + (q.y - a.y) * dy) / len2 : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  const double ex = q.x - (a.x + t * dx), ey = q.y - (a.y + t * dy);
  return ex * ex + ey * ey;
}

/// Distance from q to the closed segment [a, b] (rounded).
inline double distance_to_segment(const Point& q, const Point& a, const Point& b) {
  return std::sqrt(distance_to_segment_sq(q, a, b));
}

/// Smallest distance from a corner of quad a, b, c, d to an edge of the quad
/// that does not end at it: how close the quad is to a sliver or to having a
/// node on another edge (what tolerant checkers call a hanging node).
inline double quad_clearance(const Point& a, const Point& b, const Point& c, const Point& d) {
  const Point* p[4] = {&a, &b, &c, &d};
  double m = INFINITY;
  for (int i = 0; i < 4; ++i) {
    const Point& q = *p[i];
    m = std::min(m, distance_to_segment_sq(q, *p[(i + 1) % 4], *p[(i + 2) % 4]));
    m = std::min(m, distance_to_segment_sq(q, *p[(i + 2) % 4], *p[(i + 3) % 4]));
  }
  return std::sqrt(m);
}

}  // namespace quadsplit::detail
