#include "cleanup/irregular_count.hpp"

#include <cstdint>
#include <vector>

#include "smooth/parallel_ranges.hpp"

namespace quadsplit::detail {

bool any_irregular_free_node(const WorkMesh& work, int threads) {
  const std::size_t nq = work.quads.size(), nv = work.size();
  const std::size_t chunks = chunk_count(nq, threads, 100000);
  // Chunk k counts the quads at its own nodes [nv k / chunks, nv (k+1) / chunks) over all quads.
  std::vector<std::int32_t> count(nv, 0);
  std::vector<std::uint8_t> any(chunks, 0);
  for_chunks(nv, chunks, [&](std::size_t vb, std::size_t ve, std::size_t c) {
    const auto lo = static_cast<NodeId>(vb), hi = static_cast<NodeId>(ve);
    for (const Quad& q : work.quads)
      for (NodeId v : q)
        if (v >= lo && v < hi) ++count[v];
    for (std::size_t v = vb; v < ve; ++v)
      if (!work.fixed[v] && count[v] != 0 && count[v] != 4) {
        any[c] = 1;
        return;
      }
  });
  for (std::uint8_t a : any)
    if (a) return true;
  return false;
}

}  // namespace quadsplit::detail
