#pragma once
// Share of interior nodes whose valence is not 4 (the summary's irregularity).

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "quadsplit/mesh.hpp"

namespace quadsplit::detail {

/// Interior nodes (in a quad, on no edge used by exactly one quad) and those
/// of them whose valence (distinct incident edges) is not 4. O(corners).
struct IrregularCount {
  std::size_t interior = 0;
  std::size_t irregular = 0;
};
IrregularCount count_irregular_vertices(std::size_t node_count, std::span<const std::array<std::int32_t, 4>> quads);

/// Fraction of interior nodes whose valence (distinct incident edges) is not
/// 4 (count_irregular_vertices as a fraction; 0 without interior nodes).
double irregular_vertex_fraction(const QuadMesh& mesh);

}  // namespace quadsplit::detail
