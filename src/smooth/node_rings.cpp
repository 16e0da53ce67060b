#include "smooth/node_rings.hpp"

#include <algorithm>
#include <utility>

namespace quadsplit::detail {

NodeRings::NodeRings(const WorkMesh& work) {
  const std::size_t nv = work.size();
  start.assign(nv + 1, 0);
  for (const Quad& q : work.quads)
    for (NodeId v : q) ++start[v + 1];
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  const std::size_t corners = static_cast<std::size_t>(start[nv]);
  slots = HugePageArray<RingSlot>(corners);
  {
    std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t k = 0; k < work.quads.size(); ++k) {
      const Quad& q = work.quads[k];
      for (int i = 0; i < 4; ++i) {
        const std::int32_t s = fill[q[i]]++;
        slots[s] = {q[(i + 1) & 3], q[(i + 2) & 3], static_cast<std::int32_t>(k), q[(i + 3) & 3]};
      }
    }
  }
  movable.assign(nv, 0);
  for (std::size_t v = 0; v < nv; ++v) {
    const std::int32_t b = start[v], e = start[v + 1];
    max_ring = std::max(max_ring, e - b);
    if (work.fixed[v] || e - b < 3) continue;
    // Counter-clockwise, the next quad's leaving edge is this quad's entering edge.
    bool closed = true;
    for (std::int32_t i = b; i + 1 < e; ++i) {
      std::int32_t j = i + 1;
      while (j < e && slots[j].nbr != slots[i].prev) ++j;
      if (j == e) {
        closed = false;
        break;
      }
      std::swap(slots[i + 1], slots[j]);
    }
    if (closed && slots[e - 1].prev == slots[b].nbr) movable[v] = 1;
  }
}

}  // namespace quadsplit::detail
