#include "quadsplit/domain.hpp"

namespace quadsplit {

std::size_t boundary_edge_count(const Domain& domain) {
  std::size_t n = 0;
  for (const Loop& loop : domain.loops) n += loop.nodes.size();
  return n;
}

}  // namespace quadsplit
