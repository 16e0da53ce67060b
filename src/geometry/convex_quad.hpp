#pragma once
// Strict convexity of a quadrilateral, exactly.

#include "geometry/predicates.hpp"

namespace quadsplit::detail {

/// True if a, b, c, d is a counter-clockwise quad with every corner strictly
/// convex (a positive turn at each corner).
inline bool strictly_convex(const Point& a, const Point& b, const Point& c, const Point& d) {
  return orient2d(d, a, b) > 0 && orient2d(a, b, c) > 0 && orient2d(b, c, d) > 0 && orient2d(c, d, a) > 0;
}

}  // namespace quadsplit::detail
