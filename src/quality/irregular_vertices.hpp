#pragma once
// Share of interior nodes whose valence is not 4 (the summary's irregularity).

#include "quadsplit/mesh.hpp"

namespace quadsplit::detail {

/// Fraction of interior nodes whose valence (distinct incident edges) is not
/// 4; interior: in a quad and on no edge used by exactly one quad. O(corners).
double irregular_vertex_fraction(const QuadMesh& mesh);

}  // namespace quadsplit::detail
