#include "split/channel_ring.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "geometry/convex_quad.hpp"
#include "geometry/predicates.hpp"
#include "geometry/wedge.hpp"
#include "split/free_node_placement.hpp"

namespace quadsplit::detail {
namespace {

constexpr int kMaxNodes = 64;
constexpr int kFanApices = 6;  // fans tried per placement, from apices spread round the loop

// A point inside the wedge of the walk at occurrence i, on the bisector, at a
// distance from both edge lines of `share` times the distance from the node
// to the nearest walk edge not at it (and at most a third of the way along
// the shorter of its two edges).
Point inner_point(const Walk& walk, const WorkMesh& work, int i, double share, bool by_edges) {
  const int n = static_cast<int>(walk.size());
  auto at = [&](int k) -> const Point& { return work.pts[walk[((k % n) + n) % n]]; };
  const Point &a = at(i - 1), &p = at(i), &b = at(i + 1);
  const double l1 = std::hypot(p.x - a.x, p.y - a.y), l2 = std::hypot(b.x - p.x, b.y - p.y);
  const double e1x = (p.x - a.x) / l1, e1y = (p.y - a.y) / l1, e2x = (b.x - p.x) / l2, e2y = (b.y - p.y) / l2;
  // Left normals of the two edges; their sum points into the wedge.
  double ux = -e1y - e2y, uy = e1x + e2x;
  double lu = std::hypot(ux, uy);
  if (!(lu > 1e-300)) {  // a cusp: straight back along the edge
    ux = -e1x;
    uy = -e1y;
    lu = 1.0;
  }
  ux /= lu;
  uy /= lu;
  // sin of half the wedge angle: the distance to each edge line per unit along u.
  const double half_sine = std::fabs(e2x * uy - e2y * ux);
  double room = INFINITY;
  for (int e = 0; e < n; ++e) {
    if (walk[e] == walk[((i % n) + n) % n] || walk[(e + 1) % n] == walk[((i % n) + n) % n]) continue;
    room = std::min(room, distance_to_segment(p, at(e), at(e + 1)));
  }
  if (!std::isfinite(room)) room = std::min(l1, l2);
  if (by_edges) {
    // The clearance of the two edges at the node: the distance from each to
    // the nearest walk node not on it (the ring quads on them must fit).
    for (const int e : {i - 1, i}) {
      const NodeId u = walk[((e % n) + n) % n], v = walk[(((e + 1) % n) + n) % n];
      for (int k = 0; k < n; ++k)
        if (walk[k] != u && walk[k] != v) room = std::min(room, distance_to_segment(at(k), at(e), at(e + 1)));
    }
  }
  double d = share * room / std::max(half_sine, 1e-300);
  d = std::min(d, std::min(l1, l2) / 3);
  return {p.x + ux * d, p.y + uy * d};
}

// Smallest corner sine of quad a, b, c, d (negative where a corner turns the
// wrong way), in rounded arithmetic: a soft measure for choosing a topology.
double soft_quality(const Point& a, const Point& b, const Point& c, const Point& d) {
  const Point* p[4] = {&a, &b, &c, &d};
  double worst = 1.0;
  for (int k = 0; k < 4; ++k) {
    const Point &u = *p[(k + 3) % 4], &v = *p[k], &w = *p[(k + 1) % 4];
    const double ex = v.x - u.x, ey = v.y - u.y, fx = w.x - v.x, fy = w.y - v.y;
    const double lengths = std::hypot(ex, ey) * std::hypot(fx, fy);
    worst = std::min(worst, lengths > 0 ? (ex * fy - ey * fx) / lengths : -1.0);
  }
  return worst;
}

// The quadrangulation of polygon q[0..n-1] (n even) by quads of its own
// corners whose worst corner (soft_quality) is best, by dynamic programming
// over the sub-chains i..j closed by j-i (O(n^4)); no validity test, the new
// nodes are moved afterwards. Quads as indices into q.
std::vector<std::array<int, 4>> best_soft_quads(const std::vector<Point>& q) {
  const int n = static_cast<int>(q.size());
  std::vector<double> best(static_cast<std::size_t>(n * n), -INFINITY);
  std::vector<std::array<int, 2>> top(static_cast<std::size_t>(n * n), {-1, -1});
  auto value = [&](int i, int j) { return j == i + 1 ? 2.0 : best[i * n + j]; };
  for (int len = 3; len < n; len += 2)
    for (int i = 0; i + len < n; ++i) {
      const int j = i + len;
      double& b = best[i * n + j];
      for (int k = i + 1; k < j; k += 2) {
        if (value(i, k) <= b) continue;
        for (int l = k + 1; l < j; l += 2) {
          const double sub = std::min({value(i, k), value(k, l), value(l, j)});
          if (sub <= b) continue;
          const double v = std::min(sub, soft_quality(q[i], q[k], q[l], q[j]));
          if (v > b) {
            b = v;
            top[i * n + j] = {k, l};
          }
        }
      }
    }
  std::vector<std::array<int, 4>> quads;
  std::vector<std::array<int, 2>> todo{{0, n - 1}};
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    if (j == i + 1) continue;
    const auto [k, l] = top[i * n + j];
    if (k < 0) return {};
    quads.push_back({i, k, l, j});
    todo.push_back({i, k});
    todo.push_back({k, l});
    todo.push_back({l, j});
  }
  return quads;
}

}  // namespace

bool quadrangulate_by_ring(const Walk& walk, WorkMesh& work) {
  const int n = static_cast<int>(walk.size());
  if (n < 4 || n % 2 != 0 || n > kMaxNodes) return false;
  const std::size_t nodes = work.size(), quads = work.quads.size();
  auto at = [&](int k) -> const Point& { return work.pts[walk[((k % n) + n) % n]]; };
  // First placements of the inner nodes (a share of the room at each node,
  // with the clearance of its two edges in the room if `by_edges`).
  auto first_placements = [&](bool by_edges) {
    std::vector<std::vector<Point>> starts;
    for (const double share : {0.3, 0.45, 0.1}) {
      std::vector<Point> inner(n);
      bool inside = true;
      for (int i = 0; i < n && inside; ++i) {
        inner[i] = inner_point(walk, work, i, share, by_edges);
        inside = std::isfinite(inner[i].x) && std::isfinite(inner[i].y) && in_wedge(at(i - 1), at(i), at(i + 1), inner[i]);
      }
      if (inside) starts.push_back(std::move(inner));
    }
    return starts;
  };
  // The ring, the inner quads, then the new nodes moved until every corner
  // holds. The rounded shoelace area is not required: quads this thin are
  // mostly below its rounding error (check_mesh is exact and decides).
  auto attempt = [&](const std::vector<Point>& inner, const std::vector<std::array<int, 4>>& topology) {
    if (topology.empty()) return false;
    std::vector<NodeId> c(n);
    for (int i = 0; i < n; ++i) c[i] = work.add_node(inner[i], work.spacing[walk[i]], false, 4);
    for (int i = 0; i < n; ++i) work.quads.push_back({walk[i], walk[(i + 1) % n], c[(i + 1) % n], c[i]});
    for (const auto& q : topology) work.quads.push_back({c[q[0]], c[q[1]], c[q[2]], c[q[3]]});
    bool ok = place_free_nodes(work, nodes, quads, false);
    for (int i = 0; i < n && ok; ++i) ok = in_wedge(at(i - 1), at(i), at(i + 1), work.pts[c[i]]);
    if (!ok) work.roll_back(nodes, quads);
    return ok;
  };
  // Inner topologies: the best-shaped quadrangulation of the inner loop as
  // first placed (for every start), then fans from a few apices. The starts
  // by the room at the node first; then (only where those all failed, so
  // nothing that meshed before changes) the starts that also keep within the
  // clearance of the node's edges: at a very sharp corner the first ones lie
  // deep along the wedge, e.g. in a pocket past the end of a channel's far
  // wall, and the ring quad on the corner's long edge then crosses that wall,
  // which moving one node at a time does not undo (touching_holes 713).
  // The best-shaped topologies of both kinds of start come before any fan:
  // fans are many attempts each, and where the room-based starts fail the
  // edge-clearance ones often hold at once (touching_holes 1316: 1.23 ->
  // 0.60 CPU s for the CLI, 713: 0.23 -> 0.14; 2429, won by a fan, 0.35 ->
  // 0.48).
  const std::array<std::vector<std::vector<Point>>, 2> start_sets{first_placements(false), first_placements(true)};
  for (const auto& starts : start_sets)
    for (const auto& inner : starts)
      if (attempt(inner, best_soft_quads(inner))) return true;
  for (const auto& starts : start_sets) {
    for (const auto& inner : starts)
      for (int a = 0; a < std::min(n, kFanApices); ++a) {
        const int apex = a * n / std::min(n, kFanApices);
        std::vector<std::array<int, 4>> fan;
        for (int k = 1; k + 2 < n; k += 2) fan.push_back({apex, (apex + k) % n, (apex + k + 1) % n, (apex + k + 2) % n});
        if (attempt(inner, fan)) return true;
      }
  }
  return false;
}

}  // namespace quadsplit::detail
