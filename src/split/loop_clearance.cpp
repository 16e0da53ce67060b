#include "split/loop_clearance.hpp"

#include <algorithm>
#include <cmath>

namespace quadsplit::detail {

double loop_clearance(const Walk& walk, const WorkMesh& work, double diagonal) {
  const double h = work.clearance;
  const double floor = kMinLoopClearance * diagonal;
  if (!(h > floor)) return h;
  const double reach = h / kLoopClearanceEdgeShare;  // longer edges cannot lower it
  const std::size_t n = walk.size();
  double shortest = INFINITY;
  for (std::size_t k = 0; k < n; ++k) {
    const Point& a = work.pts[walk[k]];
    const Point& b = work.pts[walk[k + 1 == n ? 0 : k + 1]];
    const double dx = std::fabs(b.x - a.x), dy = std::fabs(b.y - a.y);
    if (dx < reach && dy < reach) shortest = std::min(shortest, std::hypot(dx, dy));
  }
  return std::clamp(kLoopClearanceEdgeShare * shortest, floor, h);
}

}  // namespace quadsplit::detail
