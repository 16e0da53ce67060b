#pragma once
// A cheap estimate of the number of quads a prepared domain will mesh into,
// for MeshOptions::max_quads (checked before any splitting).

#include "core/work_mesh.hpp"
#include "domain/prepare_domain.hpp"

namespace quadsplit::detail {

/// About area / h^2 with h the mean input boundary edge length, plus, for
/// every size source that asks for less than h, the extra quads of the disc
/// where it does (its wanted length s + (g - 1) d integrated over the disc,
/// at most area / s^2), and at least a quarter of the boundary edge count.
double estimate_quad_count(const PreparedDomain& prep, const WorkMesh& work);

}  // namespace quadsplit::detail
