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
  if (chunks <= 1) {
    for (const Quad& q : work.quads)
      for (NodeId v : q) ++start[v + 1];
    for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
    slots = HugePageArray<RingSlot>(static_cast<std::size_t>(start[nv]));
    std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t k = 0; k < nq; ++k) {
      const Quad& q = work.quads[k];
      for (int i = 0; i < 4; ++i)
        slots[fill[q[i]]++] = {q[(i + 1) & 3], q[(i + 2) & 3], static_cast<std::int32_t>(k), q[(i + 3) & 3]};
    }
  } else {
    // A counting sort in parallel: chunk t counts the corners of its range
    // of quads per node; node v's slots are then those of chunk 0's quads
    // (in quad order), then chunk 1's, ...: the rows the serial fill writes.
    std::vector<std::vector<std::int32_t>> at(chunks);
    for_chunks(nq, chunks, [&](std::size_t qb, std::size_t qe, std::size_t t) {
      std::vector<std::int32_t>& c = at[t];
      c.assign(nv, 0);
      for (std::size_t k = qb; k < qe; ++k)
        for (NodeId v : work.quads[k]) ++c[v];
    });
    // start[v + 1] = corners at v; at[t][v] = chunk t's corners at v before
    // it (a node range per chunk), then the prefix of start over the nodes.
    for_chunks(nv, chunks, [&](std::size_t vb, std::size_t ve, std::size_t) {
      for (std::size_t v = vb; v < ve; ++v) {
        std::int32_t sum = 0;
        for (std::vector<std::int32_t>& c : at) {
          const std::int32_t n = c[v];
          c[v] = sum;
          sum += n;
        }
        start[v + 1] = sum;
      }
    });
    for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
    slots = HugePageArray<RingSlot>(static_cast<std::size_t>(start[nv]));
    for_chunks(nq, chunks, [&](std::size_t qb, std::size_t qe, std::size_t t) {
      std::vector<std::int32_t>& c = at[t];
      for (std::size_t k = qb; k < qe; ++k) {
        const Quad& q = work.quads[k];
        for (int i = 0; i < 4; ++i)
          slots[start[q[i]] + c[q[i]]++] = {q[(i + 1) & 3], q[(i + 2) & 3], static_cast<std::int32_t>(k), q[(i + 3) & 3]};
      }
    });
  }
  movable.assign(nv, 0);
  // Each chunk lists its inner and its seam nodes, ascending; the lists in
  // chunk order are the ascending lists of all nodes.
  std::vector<std::vector<NodeId>> inner_of(chunks), seam_of(chunks);
  std::vector<std::int32_t> ring_max(chunks, 0);
  for_chunks(nv, chunks, [&](std::size_t vb, std::size_t ve, std::size_t c) {
    std::int32_t m = 0;
    std::vector<NodeId>& inner = inner_of[c];
    std::vector<NodeId>& seam = seam_of[c];
    inner.reserve(ve - vb);
    for (std::size_t v = vb; v < ve; ++v) {
      const std::int32_t b = start[v], e = start[v + 1];
      m = std::max(m, e - b);
      if (work.fixed[v] || e - b < 3 || !order_ring(slots, b, e)) continue;
      movable[v] = 1;
      // A seam node has a quad neighbour in another block that may move
      // (any node not fixed: a superset of the movable ones, known now).
      const auto block = static_cast<std::int32_t>(v) / kBlockNodes;
      bool on_seam = false;
      for (std::int32_t i = b; i < e && !on_seam; ++i) {
        const NodeId a = slots[i].nbr, o = slots[i].opp;
        on_seam = (!work.fixed[a] && a / kBlockNodes != block) || (!work.fixed[o] && o / kBlockNodes != block);
      }
      (on_seam ? seam : inner).push_back(static_cast<NodeId>(v));
    }
    ring_max[c] = m;
  });
  for (std::int32_t m : ring_max) max_ring = std::max(max_ring, m);
  std::size_t inner_count = 0;
  for (const std::vector<NodeId>& l : inner_of) inner_count += l.size();
  inner_nodes.resize(inner_count);
  {
    auto out = inner_nodes.begin();
    for (std::vector<NodeId>& l : inner_of) {
      out = std::copy(l.begin(), l.end(), out);
      std::vector<NodeId>().swap(l);
    }
  }
  const std::size_t nblocks = (nv + kBlockNodes - 1) / kBlockNodes;
  inner_start.assign(nblocks + 1, 0);
  for (std::size_t b = 1; b <= nblocks; ++b)
    inner_start[b] = static_cast<std::int32_t>(
        std::lower_bound(inner_nodes.begin(), inner_nodes.end(), static_cast<std::int64_t>(b) * kBlockNodes) -
        inner_nodes.begin());
  colour.assign(nv, -1);
  std::vector<std::int32_t> count;
  // Greedy colouring of the seam nodes in node order.
  for (const std::vector<NodeId>& l : seam_of) {
    for (const NodeId v : l) {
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
  }
  colour_start.assign(count.size() + 1, 0);
  for (std::size_t c = 0; c < count.size(); ++c) colour_start[c + 1] = colour_start[c] + count[c];
  colour_nodes.resize(static_cast<std::size_t>(colour_start.back()));
  std::vector<std::int32_t> at(colour_start.begin(), colour_start.end() - 1);
  for (const std::vector<NodeId>& l : seam_of)
    for (const NodeId v : l) colour_nodes[at[colour[v]]++] = v;
}

}  // namespace quadsplit::detail
