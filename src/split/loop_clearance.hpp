#pragma once
// The clearance a loop is meshed with. WorkMesh::clearance (2e-8 of the
// domain's diagonal) is how close a quad's corner may come to its other
// edges, in the split search's halves, the 6-node table and the leaves. A
// walk edge shorter than that (a slit 1e-8 of the box wide between two
// holes, stress touching_holes 5507) is then in no quad any of them
// accepts: every quad holding it has a corner within the clearance of an
// edge. Such a loop was split elsewhere again and again, each corner cut
// adding nodes, until the fallback: fans of needle quads (3,430 quads for
// 84 input nodes).

#include "core/work_mesh.hpp"

namespace quadsplit::detail {

/// work.clearance, but at most kLoopClearanceEdgeShare of the loop's
/// shortest edge, and not below kMinLoopClearance x `diagonal` (twice the
/// independent checker's hanging-node tolerance, kCheckerTolerance of the
/// diagonal) unless the loop's own shortest edge is under that tolerance
/// (nodes of the input 1.5e-14 apart at scale 1e-5, touching_holes 4748:
/// the input already fails the checker there); then a quarter of that edge,
/// down to kLoopClearanceUlps ulps of the loop's largest coordinate. A loop without
/// an edge shorter than 4 x work.clearance keeps work.clearance exactly.
/// O(walk size).
double loop_clearance(const Walk& walk, const WorkMesh& work, double diagonal);

inline constexpr double kMinLoopClearance = 2e-9;
inline constexpr double kLoopClearanceEdgeShare = 0.25;
inline constexpr double kLoopClearanceUlps = 64.0;
inline constexpr double kCheckerTolerance = 1e-9;

/// While alive, work.clearance is loop_clearance(walk, work, diagonal);
/// restored on destruction (also when meshing the loop throws).
class ScopedLoopClearance {
 public:
  ScopedLoopClearance(const Walk& walk, WorkMesh& work, double diagonal)
      : work_(work), saved_(work.clearance) {
    work.clearance = loop_clearance(walk, work, diagonal);
  }
  ~ScopedLoopClearance() { work_.clearance = saved_; }
  ScopedLoopClearance(const ScopedLoopClearance&) = delete;
  ScopedLoopClearance& operator=(const ScopedLoopClearance&) = delete;

 private:
  WorkMesh& work_;
  double saved_;
};

}  // namespace quadsplit::detail
