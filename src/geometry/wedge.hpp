#pragma once
// The wedge (interior angle) of a boundary walk at one occurrence of a node.

#include "geometry/predicates.hpp"

namespace quadsplit::detail {

/// For a walk ... -> a -> p -> b -> ... with the region on its left, true if
/// the direction p->q points strictly into the region's wedge at p: strictly
/// between ray p->b and ray p->a, turning counter-clockwise from p->b. A cusp
/// (a == b, e.g. the free tip of a leader) has a full 360-degree wedge.
/// Exact.
inline bool in_wedge(const Point& a, const Point& p, const Point& b, const Point& q) {
  const int turn = orient2d(a, p, b);
  const int sb = orient2d(p, b, q);  // > 0: q left of ray p->b
  const int sa = orient2d(p, a, q);  // < 0: q right of ray p->a
  if (turn > 0) return sb > 0 && sa < 0;
  if (turn < 0) return sb > 0 || sa < 0;
  const double dot = (a.x - p.x) * (b.x - p.x) + (a.y - p.y) * (b.y - p.y);
  if (a == b) {
    const double along = (q.x - p.x) * (a.x - p.x) + (q.y - p.y) * (a.y - p.y);
    return sa != 0 || along < 0.0;
  }
  if (dot < 0.0) return sb > 0;  // straight 180-degree corner
  return false;                  // zero-angle spike: no interior direction
}

}  // namespace quadsplit::detail
