#include "smooth/laplacian_smoothing.hpp"

#include "smooth/node_rings.hpp"

namespace quadsplit::detail {

SmoothStats smooth_laplacian(WorkMesh& work, int sweeps, double relaxation) {
  if (sweeps <= 0 || work.quads.empty()) return {};
  const NodeRings rings(work);
  SweepOptions o;
  o.kind = SweepKind::laplace;
  o.sweeps = sweeps;
  o.relaxation = relaxation;
  o.tolerance = 0.0;
  o.quality_guard = false;
  return smoothing_sweeps(work, rings, o);
}

}  // namespace quadsplit::detail
