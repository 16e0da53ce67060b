#pragma once
// Exact geometric predicates on double coordinates.
//
// orient2d uses a floating-point filter (error bound after Shewchuk, "Adaptive
// precision floating-point arithmetic and fast robust geometric predicates",
// 1997) and, when the filter cannot decide, an exact evaluation: the
// determinant is expanded into six products, each split exactly into two
// doubles with fma, and the twelve terms are summed without rounding error.

#include "quadsplit/domain.hpp"

namespace quadsplit::detail {

/// Sign of the signed area of triangle (a, b, c): +1 counter-clockwise (c left
/// of a->b), -1 clockwise, 0 exactly collinear. Exact for all finite inputs
/// whose products do not overflow.
int orient2d(const Point& a, const Point& b, const Point& c);

/// Twice the signed area of (a, b, c), rounded (not exact; for measures only).
inline double cross3(const Point& a, const Point& b, const Point& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

/// True if closed segments [a,b] and [c,d] share at least one point (exact).
bool segments_intersect(const Point& a, const Point& b, const Point& c, const Point& d);

/// True if p lies on the closed segment [a,b] (exact).
bool on_segment(const Point& p, const Point& a, const Point& b);

/// Exact comparison of the angles of directions u and v (vectors from the
/// origin, nonzero) measured counter-clockwise from the positive x axis in
/// [0, 2pi): returns true if angle(u) < angle(v).
bool angle_less(const Point& origin, const Point& u, const Point& v);

}  // namespace quadsplit::detail
