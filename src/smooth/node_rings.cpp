#include "smooth/node_rings.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <utility>

#include "smooth/parallel_ranges.hpp"

namespace quadsplit::detail {
namespace {

constexpr std::size_t kQuadsPerThread = 50000;  // below this a thread costs more than it saves

// Puts v's slots in counter-clockwise order; true if they close a ring.
bool order_ring(HugePageArray<RingSlot>& slots, std::int32_t b, std::int32_t e) {
  // Counter-clockwise, the next quad's leaving edge is this quad's entering edge.
  for (std::int32_t i = b; i + 1 < e; ++i) {
    std::int32_t j = i + 1;
    while (j < e && slots[j].nbr != slots[i].prev) ++j;
    if (j == e) return false;
    std::swap(slots[i + 1], slots[j]);
  }
  return slots[e - 1].prev == slots[b].nbr;
}

}  // namespace

NodeRings::NodeRings(const WorkMesh& work, int threads) {
  const std::size_t nv = work.size(), nq = work.quads.size();
  const std::size_t chunks = chunk_count(nq, threads, kQuadsPerThread);
  start.assign(nv + 1, 0);
  // Chunk k owns the nodes [nv k / chunks, nv (k+1) / chunks): it reads
  // every quad but writes only its nodes' counts and slots, in quad order as
  // the serial fill does, so the rows do not depend on the thread count.
  const auto owned = [&](auto&& per_corner) {
    for_chunks(nv, chunks, [&](std::size_t vb, std::size_t ve, std::size_t) {
      const auto lo = static_cast<NodeId>(vb), hi = static_cast<NodeId>(ve);
      for (std::size_t k = 0; k < nq; ++k) {
        const Quad& q = work.quads[k];
        for (int i = 0; i < 4; ++i)
          if (q[i] >= lo && q[i] < hi) per_corner(q, k, i);
      }
    });
  };
  if (chunks <= 1) {
    for (const Quad& q : work.quads)
      for (NodeId v : q) ++start[v + 1];
  } else {
    owned([&](const Quad& q, std::size_t, int i) { ++start[q[i] + 1]; });
  }
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  const std::size_t corners = static_cast<std::size_t>(start[nv]);
  slots = HugePageArray<RingSlot>(corners);
  {
    std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
    const auto put = [&](const Quad& q, std::size_t k, int i) {
      slots[fill[q[i]]++] = {q[(i + 1) & 3], q[(i + 2) & 3], static_cast<std::int32_t>(k), q[(i + 3) & 3]};
    };
    if (chunks <= 1) {
      for (std::size_t k = 0; k < nq; ++k)
        for (int i = 0; i < 4; ++i) put(work.quads[k], k, i);
    } else {
      owned(put);
    }
  }
  movable.assign(nv, 0);
  std::vector<std::uint8_t> seam(nv, 0);
  std::vector<std::int32_t> ring_max(chunks, 0);
  for_chunks(nv, chunks, [&](std::size_t vb, std::size_t ve, std::size_t c) {
    std::int32_t m = 0;
    for (std::size_t v = vb; v < ve; ++v) {
      const std::int32_t b = start[v], e = start[v + 1];
      m = std::max(m, e - b);
      if (work.fixed[v] || e - b < 3 || !order_ring(slots, b, e)) continue;
      movable[v] = 1;
      // A seam node has a quad neighbour in another block that may move
      // (any node not fixed: a superset of the movable ones, known now).
      const auto block = static_cast<std::int32_t>(v) / kBlockNodes;
      for (std::int32_t i = b; i < e; ++i) {
        const NodeId a = slots[i].nbr, o = slots[i].opp;
        if ((!work.fixed[a] && a / kBlockNodes != block) || (!work.fixed[o] && o / kBlockNodes != block)) {
          seam[v] = 1;
          break;
        }
      }
    }
    ring_max[c] = m;
  });
  for (std::int32_t m : ring_max) max_ring = std::max(max_ring, m);
  colour.assign(nv, -1);
  const std::size_t nblocks = (nv + kBlockNodes - 1) / kBlockNodes;
  inner_start.assign(nblocks + 1, 0);
  inner_nodes.reserve(nv);
  std::vector<std::int32_t> count;
  for (std::size_t v = 0; v < nv; ++v) {
    if (!movable[v]) continue;
    if (!seam[v]) {
      ++inner_start[v / kBlockNodes + 1];
      inner_nodes.push_back(static_cast<NodeId>(v));
      continue;
    }
    // Greedy colouring of the seam nodes in node order.
    std::uint64_t used = 0;
    for (std::int32_t i = start[v]; i < start[v + 1]; ++i)
      for (const NodeId u : {slots[i].nbr, slots[i].opp})
        if (colour[u] >= 0 && colour[u] < 64) used |= std::uint64_t{1} << colour[u];
    std::int32_t c = 0;
    while (c < 64 && (used >> c & 1)) ++c;
    if (c == 64) {  // a node with over 31 quads: look further
      std::vector<std::int32_t> taken;
      for (std::int32_t i = start[v]; i < start[v + 1]; ++i)
        for (const NodeId u : {slots[i].nbr, slots[i].opp})
          if (colour[u] >= 64) taken.push_back(colour[u]);
      std::sort(taken.begin(), taken.end());
      for (std::int32_t u : taken)
        if (u == c) ++c;
        else if (u > c) break;
    }
    colour[v] = c;
    if (static_cast<std::size_t>(c) >= count.size()) count.resize(static_cast<std::size_t>(c) + 1, 0);
    ++count[c];
  }
  for (std::size_t b = 0; b < nblocks; ++b) inner_start[b + 1] += inner_start[b];
  colour_start.assign(count.size() + 1, 0);
  for (std::size_t c = 0; c < count.size(); ++c) colour_start[c + 1] = colour_start[c] + count[c];
  colour_nodes.resize(static_cast<std::size_t>(colour_start.back()));
  std::vector<std::int32_t> at(colour_start.begin(), colour_start.end() - 1);
  for (std::size_t v = 0; v < nv; ++v)
    if (colour[v] >= 0) colour_nodes[at[colour[v]]++] = static_cast<NodeId>(v);
}

}  // namespace quadsplit::detail
