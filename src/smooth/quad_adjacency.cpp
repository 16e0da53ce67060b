#include "smooth/quad_adjacency.hpp"

#include <algorithm>

namespace quadsplit::detail {

QuadAdjacency::QuadAdjacency(const WorkMesh& work) {
    const std::size_t nv = work.size();
    quad_start.assign(nv + 1, 0);
    for (const Quad& q : work.quads)
      for (NodeId v : q) ++quad_start[v + 1];
    for (std::size_t v = 0; v < nv; ++v) quad_start[v + 1] += quad_start[v];
    quads.resize(quad_start[nv]);
    std::vector<std::int32_t> fill(quad_start.begin(), quad_start.end() - 1);
    for (std::size_t k = 0; k < work.quads.size(); ++k)
      for (NodeId v : work.quads[k]) quads[fill[v]++] = static_cast<std::int32_t>(k);
    // Neighbours: the two quad neighbours of v in each incident quad, deduplicated.
    nbr_start.assign(nv + 1, 0);
    std::vector<std::int32_t> tmp;
    for (std::size_t v = 0; v < nv; ++v) {
      tmp.clear();
      for (std::int32_t k = quad_start[v]; k < quad_start[v + 1]; ++k) {
        const Quad& q = work.quads[quads[k]];
        const int i = static_cast<int>(std::find(q.begin(), q.end(), static_cast<NodeId>(v)) - q.begin());
        tmp.push_back(q[(i + 1) % 4]);
        tmp.push_back(q[(i + 3) % 4]);
      }
      std::sort(tmp.begin(), tmp.end());
      tmp.erase(std::unique(tmp.begin(), tmp.end()), tmp.end());
      nbrs.insert(nbrs.end(), tmp.begin(), tmp.end());
      nbr_start[v + 1] = static_cast<std::int32_t>(nbrs.size());
    }
  }

}  // namespace quadsplit::detail
