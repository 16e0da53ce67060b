#include "cleanup/quad_topology.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "smooth/parallel_ranges.hpp"

namespace quadsplit::detail {

QuadTopology::QuadTopology(WorkMesh& w, int threads) : work(w) {
  const std::size_t nq = w.quads.size(), nv = w.size();
  // Chunks of nodes (and of half-edges) in parallel; each chunk writes only
  // its own entries, in the order the serial build would, so the arrays do
  // not depend on the thread count.
  constexpr std::size_t kQuadsPerThread = 50000;  // below this a thread costs more than it saves
  const std::size_t chunks = chunk_count(nq, threads, kQuadsPerThread);
  twin = HugePageArray<std::int32_t>(4 * nq);
  dead.assign(nq, 0);
  corner.resize(nv);
  valence.resize(nv);
  free.resize(nv);
  wanted.resize(nv);
  // Half-edges leaving each node, in compressed rows (ascending: quad
  // order); a half-edge a->b finds its twin b->a among the few leaving b.
  // Chunk k owns the nodes [nv k / chunks, nv (k+1) / chunks): it reads
  // every quad but counts and fills only its own rows.
  std::vector<std::int32_t> start(nv + 1, 0);
  const auto owned = [&](auto&& per_corner) {
    for_chunks(nv, chunks, [&](std::size_t vb, std::size_t ve, std::size_t) {
      const auto lo = static_cast<NodeId>(vb), hi = static_cast<NodeId>(ve);
      for (std::size_t q = 0; q < nq; ++q) {
        const Quad& quad = w.quads[q];
        for (int k = 0; k < 4; ++k)
          if (quad[k] >= lo && quad[k] < hi) per_corner(quad[k], q, k);
      }
    });
  };
  owned([&](NodeId v, std::size_t, int) { ++start[static_cast<std::size_t>(v) + 1]; });
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  HugePageArray<std::int32_t> leaving(static_cast<std::size_t>(start[nv]));
  // The node each leaving half-edge goes to, next to it: the twin search
  // below reads b's row only, not a quad per candidate (a cache miss each).
  HugePageArray<NodeId> leaving_to(static_cast<std::size_t>(start[nv]));
  {
    std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
    owned([&](NodeId v, std::size_t q, int k) {
      const std::int32_t i = fill[v]++;
      leaving[i] = static_cast<std::int32_t>(4 * q + k);
      leaving_to[i] = w.quads[q][(k + 1) & 3];
    });
  }
  for_chunks(4 * nq, chunks, [&](std::size_t hb, std::size_t he, std::size_t) {
    for (std::size_t h = hb; h < he; ++h) {
      const NodeId a = from(static_cast<std::int32_t>(h)), b = to(static_cast<std::int32_t>(h));
      std::int32_t t = -1;
      for (std::int32_t i = start[b]; i < start[b + 1]; ++i)
        if (leaving_to[i] == a) t = leaving[i];
      twin[h] = t;
    }
  });
  // Per node: a half-edge leaving it (the last), its quad count, whether it
  // is interior (no edge at it lacks a twin: neither one leaving it nor the
  // one entering it in each of its quads) and free, and for every other
  // node the angle sum, added in quad order.
  for_chunks(nv, chunks, [&](std::size_t vb, std::size_t ve, std::size_t) {
    for (std::size_t v = vb; v < ve; ++v) {
      const std::int32_t b = start[v], e = start[v + 1];
      corner[v] = e > b ? leaving[e - 1] : -1;
      valence[v] = e - b;
      bool on_boundary = false;
      for (std::int32_t i = b; i < e && !on_boundary; ++i)
        on_boundary = twin[leaving[i]] < 0 || twin[prev(leaving[i])] < 0;
      free[v] = corner[v] >= 0 && !w.fixed[v] && !on_boundary ? 1 : 0;
      wanted[v] = 4.0f;
      if (free[v] || corner[v] < 0) continue;
      double angle = 0.0;
      for (std::int32_t i = b; i < e; ++i) {
        const std::int32_t h = leaving[i];
        const Quad& quad = w.quads[h >> 2];
        const int k = h & 3;
        const Point &p = w.pts[v], &pa = w.pts[quad[(k + 1) & 3]], &pb = w.pts[quad[(k + 3) & 3]];
        const double ux = pa.x - p.x, uy = pa.y - p.y, vx = pb.x - p.x, vy = pb.y - p.y;
        angle += std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
      }
      wanted[v] = static_cast<float>(angle / (0.5 * 3.14159265358979323846));
    }
  });
}

void QuadTopology::fan(NodeId v, std::vector<std::int32_t>& out) const {
  out.clear();
  const std::int32_t h0 = corner[v];
  if (h0 < 0) return;
  std::int32_t h = h0;
  do {  // counter-clockwise until the star closes or the boundary is reached
    out.push_back(h);
    h = twin[prev(h)];
  } while (h >= 0 && h != h0 && out.size() <= 4096);
  if (h == h0) return;
  std::size_t ccw = out.size();
  h = twin[h0];
  while (h >= 0 && out.size() <= 4096) {  // then clockwise from the start
    h = next(h);
    out.push_back(h);
    h = twin[h];
  }
  std::reverse(out.begin() + static_cast<std::ptrdiff_t>(ccw), out.end());
  std::rotate(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(ccw), out.end());
}

bool QuadTopology::star(NodeId v, std::vector<std::int32_t>& out) const {
  out.clear();
  const std::int32_t h0 = corner[v];
  if (h0 < 0) return false;
  std::int32_t h = h0;
  do {
    out.push_back(h);
    h = twin[prev(h)];  // the edge entering v, seen from the next quad counter-clockwise
    if (h < 0 || out.size() > 4096) return false;
  } while (h != h0);
  return true;
}

void QuadTopology::set_corner(std::int32_t q, int k, NodeId v) {
  log_.push_back({What::corner, q, k, static_cast<double>(work.quads[q][k]), 0});
  work.quads[q][k] = v;
}
void QuadTopology::set_twin(std::int32_t h, std::int32_t t) {
  log_.push_back({What::twin, h, 0, static_cast<double>(twin[h]), 0});
  twin[h] = t;
}
void QuadTopology::set_dead(std::int32_t q) {
  log_.push_back({What::dead, q, 0, static_cast<double>(dead[q]), 0});
  dead[q] = 1;
}
void QuadTopology::set_point(NodeId v, const Point& p) {
  log_.push_back({What::point, v, 0, work.pts[v].x, work.pts[v].y});
  work.pts[v] = p;
}
void QuadTopology::set_valence(NodeId v, std::int32_t val) {
  log_.push_back({What::valence, v, 0, static_cast<double>(valence[v]), 0});
  valence[v] = val;
}
void QuadTopology::set_node_corner(NodeId v, std::int32_t h) {
  log_.push_back({What::node_corner, v, 0, static_cast<double>(corner[v]), 0});
  corner[v] = h;
}

std::array<std::int32_t, 6> QuadTopology::pair_outer_twins(std::int32_t h) const {
  const std::int32_t tw = twin[static_cast<std::size_t>(h)];
  std::array<std::int32_t, 6> ext{};
  for (int i = 0; i < 3; ++i) {
    ext[i] = twin[static_cast<std::size_t>((h & ~3) | ((h + 1 + i) & 3))];
    ext[3 + i] = twin[static_cast<std::size_t>((tw & ~3) | ((tw + 1 + i) & 3))];
  }
  return ext;
}

void QuadTopology::write_hexagon(std::int32_t qa, std::int32_t qb, const std::array<NodeId, 6>& H,
                                 const std::array<std::int32_t, 6>& ext, int s) {
  for (int i = 0; i < 4; ++i) {
    set_corner(qa, i, H[(s + i) % 6]);
    set_corner(qb, i, H[(s + 3 + i) % 6]);
  }
  for (int i = 0; i < 3; ++i) {
    const std::int32_t ea = ext[(s + i) % 6], eb = ext[(s + 3 + i) % 6];
    set_twin(4 * qa + i, ea);
    if (ea >= 0) set_twin(ea, 4 * qa + i);
    set_twin(4 * qb + i, eb);
    if (eb >= 0) set_twin(eb, 4 * qb + i);
  }
  set_twin(4 * qa + 3, 4 * qb + 3);
  set_twin(4 * qb + 3, 4 * qa + 3);
  for (int i = 0; i < 4; ++i) {
    set_node_corner(H[(s + i) % 6], 4 * qa + i);
    if (i > 0) set_node_corner(H[(s + 3 + i) % 6], 4 * qb + i);
  }
}

void QuadTopology::undo_to(std::size_t m) {
  while (log_.size() > m) {
    const Entry e = log_.back();
    log_.pop_back();
    if (e.what == What::point) {  // x, y are coordinates, not an index: never convert them
      work.pts[e.index] = {e.x, e.y};
      continue;
    }
    const auto old = static_cast<std::int32_t>(e.x);
    switch (e.what) {
      case What::corner: work.quads[e.index][e.k] = old; break;
      case What::twin: twin[e.index] = old; break;
      case What::dead: dead[e.index] = static_cast<std::uint8_t>(old); break;
      case What::point: break;  // handled above
      case What::valence: valence[e.index] = old; break;
      case What::node_corner: corner[e.index] = old; break;
    }
  }
}

}  // namespace quadsplit::detail
