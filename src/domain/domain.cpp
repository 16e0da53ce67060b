#include "quadsplit/domain.hpp"

namespace quadsplit {

std::size_t boundary_edge_count(const Domain& domain) {
  std::size_t n = 0;
  for (const Loop& loop : domain.loops) {
    n += loop.nodes.size();
    // A closing node equal to the first is no edge (the mesher drops it).
    if (loop.nodes.size() > 1 && loop.nodes.front() == loop.nodes.back()) --n;
  }
  return n;
}

}  // namespace quadsplit
