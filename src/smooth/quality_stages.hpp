#pragma once
// The quality stages after splitting: clean-up, smoothing, optimisation,
// each reported with its moves and the minimum scaled Jacobian around it.

#include <vector>

#include "core/work_mesh.hpp"
#include "quadsplit/mesh.hpp"

namespace quadsplit::detail {

/// Sweep count and tolerance of the default smoothing (documented in docs/quality.md).
inline constexpr double kSmoothTolerance = 1e-3;  ///< of a node's mean edge length
inline constexpr int kOptimizeSweeps = 8;         ///< repair sweeps after laplace / angle
inline constexpr double kOptimizeTarget = 0.9;    ///< quads below this are repaired

/// Runs, as the options say: "cleanup" (topological_cleanup), then with
/// smooth_sweeps > 0 either "smooth:laplace" or "smooth:angle" followed by
/// "optimize" (repair of the quads below kOptimizeTarget), or "optimize"
/// alone over every node for smoother = optimize. No stage lowers the
/// mesh's minimum scaled Jacobian.
std::vector<StageReport> improve_quality(WorkMesh& work, const MeshOptions& options);

/// Minimum scaled Jacobian over the work mesh's quads (2 when there are none).
/// threads > 1 (0: every core) splits large meshes into that many ranges;
/// the minimum is exact, so the result does not depend on the thread count.
double min_scaled_jacobian(const WorkMesh& work, int threads = 1);

}  // namespace quadsplit::detail
