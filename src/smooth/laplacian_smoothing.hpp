#pragma once
// The paper's Laplacian smoothing, guarded only against invalid elements.

#include "core/work_mesh.hpp"
#include "smooth/smoothing_sweeps.hpp"

namespace quadsplit::detail {

/// `sweeps` full SOR sweeps: each free node moves by `relaxation` times the
/// way to the mean of its edge neighbours, in node order. A move is
/// shortened (halved, twice) and finally dropped if any quad around the node
/// would not stay strictly convex or clear of slivers (work.clearance).
/// Fixed nodes never move. No quality guard and no tolerance: it converges
/// to the discrete harmonic positions where validity allows.
SmoothStats smooth_laplacian(WorkMesh& work, int sweeps, double relaxation);

}  // namespace quadsplit::detail
