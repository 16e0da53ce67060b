#include "split/loop_clearance.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace quadsplit::detail {

double loop_clearance(const Walk& walk, const WorkMesh& work, double diagonal) {
  const double h = work.clearance;
  const double reach = h / kLoopClearanceEdgeShare;  // longer edges cannot lower it
  const std::size_t n = walk.size();
  double shortest = INFINITY, magnitude = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Point& a = work.pts[walk[k]];
    const Point& b = work.pts[walk[k + 1 == n ? 0 : k + 1]];
    const double dx = std::fabs(b.x - a.x), dy = std::fabs(b.y - a.y);
    if (dx < reach && dy < reach) shortest = std::min(shortest, std::hypot(dx, dy));
    magnitude = std::max({magnitude, std::fabs(a.x), std::fabs(a.y)});
  }
  const double c = kLoopClearanceEdgeShare * shortest;
  if (!(c < h)) return h;
  const double floor = kMinLoopClearance * diagonal;
  if (c >= floor) return c;
  if (shortest >= kCheckerTolerance * diagonal) return floor;
  // The loop's own edge is under the checker's tolerance (the input's nodes
  // nearly touch, the input itself fails the checker there): the floor would
  // leave it in no quad again. Down to kLoopClearanceUlps units in the last
  // place of the loop's coordinates. (An edge between the tolerance and
  // 4 x the floor keeps the floor: lower, new nodes would hang.)
  return std::min(floor, std::max(c, kLoopClearanceUlps * DBL_EPSILON * magnitude));
}

}  // namespace quadsplit::detail
