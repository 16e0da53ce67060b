#include "cleanup/flat_vertex_insert.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

#include "cleanup/local_edit.hpp"

namespace quadsplit::detail {
namespace {

using namespace local_edit;  // NOLINT: the shared rewrite tools

// Quad q's corner k (counter-clockwise quads) at a fixed node and above 150 degrees: its sine
// below 0.5 and its cosine negative (a sharp corner's small sine is the domain's, not a flat one).
bool flat_corner(const WorkMesh& w, const Quad& q, int k) {
  if (!w.fixed[q[k]]) return false;
  const Point &p = w.pts[q[k]], &a = w.pts[q[(k + 1) & 3]], &b = w.pts[q[(k + 3) & 3]];
  const double ux = a.x - p.x, uy = a.y - p.y, vx = b.x - p.x, vy = b.y - p.y;
  const double lu = std::hypot(ux, uy), lv = std::hypot(vx, vy);
  if (!(lu > 0.0) || !(lv > 0.0)) return false;
  return (ux * vy - uy * vx) / (lu * lv) < kSineLimit && ux * vx + uy * vy < 0.0;
}

class Inserter : public LocalEdit {
 public:
  using LocalEdit::LocalEdit;

  // One corner: the best of the two sides, each alone or as a chain of two; kept if it pays.
  std::size_t try_at(std::int32_t q, int k, int max_irregular, FlatInsertStats& stats) {
    std::array<NodeId, 6> H{};
    // The region before: quads at the hexagon nodes of either side (a chain stays inside them).
    std::vector<NodeId> nodes;
    for (int side = 0; side < 2; ++side)
      if (hexagon(q, k, side, H, nullptr)) nodes.insert(nodes.end(), H.begin(), H.end());
    if (nodes.empty()) return 0;
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    const Judged before = judge(nodes);
    if (!before.valid) return 0;

    Judged best = before;
    int best_option = -1;
    for (int option = 0; option < 4; ++option) {
      Judged j;
      if (!attempt(q, k, option, nodes, j)) continue;
      undo();
      if (j.valid && j.irregular - before.irregular <= max_irregular && better(j, best)) best = j, best_option = option;
    }
    // It must mend a quad: fewer below 0.5, the worst not lower.
    const bool pays = best_option >= 0 && best.below < before.below && best.worst >= before.worst;
    if (!pays) return 0;
    Judged j;
    attempt(q, k, best_option, nodes, j);
    log_clear();
    const std::size_t made = best_option >= 2 ? 2 : 1;
    stats.nodes += made;
    return made;
  }

 private:
  // The hexagon of quad q = (b, p, q, r) (b at corner k) and its neighbour
  // across q-r (side 0) or p-q (side 1), counter-clockwise from b, with the
  // neighbour's index. False if the move is not allowed there.
  bool hexagon(std::int32_t q, int k, int side, std::array<NodeId, 6>& H, std::int32_t* neighbour) const {
    const Quad Q = w_.quads[q];
    const NodeId b = Q[k], p = Q[(k + 1) & 3], c = Q[(k + 2) & 3], r = Q[(k + 3) & 3];
    NodeId lose = -1, e0 = -1, e1 = -1;
    std::pair<std::int32_t, int> nb;
    if (side == 0) {
      nb = edge(r, c);
      if (nb.first < 0) return false;
      const Quad& N = w_.quads[nb.first];
      H = {b, p, c, N[(nb.second + 2) & 3], N[(nb.second + 3) & 3], r};
      lose = r, e0 = c, e1 = r;
    } else {
      nb = edge(c, p);
      if (nb.first < 0) return false;
      const Quad& M = w_.quads[nb.first];
      H = {b, p, M[(nb.second + 2) & 3], M[(nb.second + 3) & 3], c, r};
      lose = p, e0 = p, e1 = c;
    }
    if (nb.first == q) return false;
    for (int i = 0; i < 6; ++i)
      for (int j = i + 1; j < 6; ++j)
        if (H[i] == H[j]) return false;
    // An input edge (a leader) is never removed; a chord between two input nodes may be.
    if (w_.input_edge(e0, e1)) return false;
    // The losing node keeps a quad (an interior one keeps three).
    const std::size_t has = inc(lose).size();
    if (has < 2 || (interior(lose) && has < 4)) return false;
    if (neighbour) *neighbour = nb.first;
    return true;
  }

  // Rewrites the hexagon of (q, k, side) as three quads around a new node;
  // appends the node and the quads' nodes to moved_. Returns the new quad
  // (H4, H5, H0, n) or -1.
  std::int32_t insert(std::int32_t q, int k, int side) {
    std::array<NodeId, 6> H{};
    std::int32_t other = -1;
    if (!hexagon(q, k, side, H, &other)) return -1;
    // The new node: the best of a few starting points for the three quads.
    const auto& P = w_.pts;
    Point start[2];
    start[0] = {0.0, 0.0};
    for (NodeId v : H) start[0] = {start[0].x + P[v].x / 6.0, start[0].y + P[v].y / 6.0};
    start[1] = {(P[H[0]].x + P[H[2]].x + P[H[4]].x) / 3.0, (P[H[0]].y + P[H[2]].y + P[H[4]].y) / 3.0};
    double best = -INFINITY;
    Point at = start[0];
    for (const Point& s : start) {
      const double m = std::min({placement_quality(P[H[0]], P[H[1]], P[H[2]], s, w_.clearance),
                                 placement_quality(P[H[2]], P[H[3]], P[H[4]], s, w_.clearance),
                                 placement_quality(P[H[4]], P[H[5]], P[H[0]], s, w_.clearance)});
      if (m > best) best = m, at = s;
    }
    double h = 0.0;
    for (NodeId v : H) h += w_.spacing[v] / 6.0;
    for (NodeId v : H) save_inc(v);
    const NodeId n = w_.add_node(at, h, false, 4);
    over_[n];
    const std::int32_t third = static_cast<std::int32_t>(w_.quads.size());
    set_quad(q, {H[0], H[1], H[2], n});
    set_quad(other, {H[2], H[3], H[4], n});
    w_.quads.push_back({H[4], H[5], H[0], n});
    for (NodeId v : H) {
      auto& l = mut(v);
      l.erase(std::remove_if(l.begin(), l.end(), [&](std::int32_t x) { return x == q || x == other; }), l.end());
    }
    for (std::int32_t t : {q, other, third})
      for (NodeId v : w_.quads[t]) mut(v).push_back(t);
    moved_.push_back(n);
    for (NodeId v : H)
      if (!w_.fixed[v] && interior(v)) moved_.push_back(v);
    return third;
  }

  // Option 0/1: side 0/1 alone; 2/3: the same side, then again at the node that lost a quad.
  bool attempt(std::int32_t q, int k, int option, const std::vector<NodeId>& region, Judged& out) {
    const int side = option & 1;
    begin_log();
    moved_.clear();
    const std::int32_t third = insert(q, k, side);
    if (third < 0) {
      undo();
      return false;
    }
    if (option >= 2) {
      // The loser r (side 0) sits at corner 1 of (t, r, b, n); p (side 1) at corner 1 of (b, p, u, n).
      const std::int32_t lq = side == 0 ? third : q;
      const NodeId lost = w_.quads[lq][1];
      if (!w_.fixed[lost] || inc(lost).size() != 1 || insert(lq, 1, side) < 0) {
        undo();
        return false;
      }
    }
    std::sort(moved_.begin(), moved_.end());
    moved_.erase(std::unique(moved_.begin(), moved_.end()), moved_.end());
    for (int round = 0; round < 3; ++round)
      for (NodeId v : moved_) place(v);
    std::vector<NodeId> after = region;
    for (std::size_t v = log_nodes_; v < w_.size(); ++v) after.push_back(static_cast<NodeId>(v));
    out = judge(after);
    return true;
  }

};

}  // namespace

FlatInsertStats insert_at_flat_vertices(WorkMesh& work, int max_irregular) {
  // Cheap first pass: corners above 150 degrees at input nodes.
  std::vector<std::pair<std::int32_t, int>> candidates;
  for (std::size_t q = 0; q < work.quads.size(); ++q)
    for (int k = 0; k < 4; ++k)
      if (flat_corner(work, work.quads[q], k)) candidates.emplace_back(static_cast<std::int32_t>(q), k);
  FlatInsertStats stats;
  stats.candidates = candidates.size();
  if (candidates.empty()) return stats;
  Inserter ins(work);
  for (const auto& [q, k] : candidates) {
    // Still a corner beyond the limit (an earlier insertion may have changed it).
    if (!flat_corner(work, work.quads[q], k)) continue;
    stats.moves += ins.try_at(q, k, max_irregular, stats);
  }
  return stats;
}

}  // namespace quadsplit::detail
