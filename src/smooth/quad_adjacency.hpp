#pragma once
// Node -> incident quads and node -> edge neighbours, in compressed rows.

#include <cstdint>
#include <vector>

#include "core/work_mesh.hpp"

namespace quadsplit::detail {

struct QuadAdjacency {
  std::vector<std::int32_t> quad_start, quads;  ///< quads around node v: quads[quad_start[v] .. quad_start[v+1])
  std::vector<std::int32_t> nbr_start, nbrs;    ///< edge neighbours of v, sorted, unique

  explicit QuadAdjacency(const WorkMesh& work);
};

}  // namespace quadsplit::detail
