#include "cleanup/quad_topology.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace quadsplit::detail {

QuadTopology::QuadTopology(WorkMesh& w) : work(w) {
  const std::size_t nq = w.quads.size(), nv = w.size();
  twin = HugePageArray<std::int32_t>(4 * nq);
  for (std::size_t h = 0; h < 4 * nq; ++h) twin[h] = -1;
  dead.assign(nq, 0);
  corner.assign(nv, -1);
  valence.assign(nv, 0);
  free.assign(nv, 0);
  // Half-edges leaving each node, in compressed rows; a half-edge a->b finds
  // its twin b->a among the few leaving b.
  std::vector<std::int32_t> start(nv + 1, 0);
  for (const Quad& q : w.quads)
    for (NodeId v : q) ++start[v + 1];
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  HugePageArray<std::int32_t> leaving(static_cast<std::size_t>(start[nv]));
  {
    std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t q = 0; q < nq; ++q)
      for (int k = 0; k < 4; ++k) leaving[fill[w.quads[q][k]]++] = static_cast<std::int32_t>(4 * q + k);
  }
  for (std::size_t h = 0; h < 4 * nq; ++h) {
    const NodeId a = from(static_cast<std::int32_t>(h)), b = to(static_cast<std::int32_t>(h));
    corner[a] = static_cast<std::int32_t>(h);
    for (std::int32_t i = start[b]; i < start[b + 1]; ++i)
      if (to(leaving[i]) == a) twin[h] = leaving[i];
  }
  // A node is interior if no edge at it lacks a twin; its valence is then its quad count.
  std::vector<std::uint8_t> on_boundary(nv, 0);
  for (std::size_t h = 0; h < 4 * nq; ++h)
    if (twin[h] < 0) on_boundary[from(static_cast<std::int32_t>(h))] = on_boundary[to(static_cast<std::int32_t>(h))] = 1;
  wanted.assign(nv, 4.0f);
  for (std::size_t v = 0; v < nv; ++v) {
    valence[v] = start[v + 1] - start[v];
    if (corner[v] < 0 || w.fixed[v] || on_boundary[v]) continue;
    free[v] = 1;
  }
  // The angle sum at every other node (boundary or fixed): a pass over the few corners there.
  std::vector<double> angle(nv, 0.0);
  for (std::size_t q = 0; q < nq; ++q)
    for (int k = 0; k < 4; ++k) {
      const NodeId v = w.quads[q][k];
      if (free[v]) continue;
      const Point &p = w.pts[v], &a = w.pts[w.quads[q][(k + 1) & 3]], &b = w.pts[w.quads[q][(k + 3) & 3]];
      const double ux = a.x - p.x, uy = a.y - p.y, vx = b.x - p.x, vy = b.y - p.y;
      angle[v] += std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
    }
  for (std::size_t v = 0; v < nv; ++v)
    if (!free[v] && corner[v] >= 0) wanted[v] = static_cast<float>(angle[v] / (0.5 * 3.14159265358979323846));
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
