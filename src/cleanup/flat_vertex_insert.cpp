#include "cleanup/flat_vertex_insert.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/edge_floor.hpp"
#include "smooth/ring_quality.hpp"

namespace quadsplit::detail {
namespace {

constexpr double kSineLimit = 0.5;  // sin 150 degrees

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

int corner_of(const Quad& q, NodeId v) {
  for (int k = 0; k < 4; ++k)
    if (q[k] == v) return k;
  return -1;
}

// What the placement maximises: the checked quality (core/ring_quality.hpp)
// of a valid quad; below -1 for an invalid one, by its smallest signed corner
// sine, so that a search from a folded start can still climb to a valid one.
double placement_quality(const Point& p0, const Point& p1, const Point& p2, const Point& p3, double clearance) {
  const double q = checked_quad_quality(p0, p1, p2, p3, clearance);
  if (q > 0.0) return q;
  const Point* c[4] = {&p0, &p1, &p2, &p3};
  double m = 1.0;
  for (int k = 0; k < 4; ++k) {
    const Point &p = *c[k], &a = *c[(k + 1) & 3], &b = *c[(k + 3) & 3];
    const double ux = a.x - p.x, uy = a.y - p.y, vx = b.x - p.x, vy = b.y - p.y;
    const double l = std::hypot(ux, uy) * std::hypot(vx, vy);
    m = std::min(m, l > 0.0 ? (ux * vy - uy * vx) / l : -1.0);
  }
  return -2.0 + 0.5 * m;  // in [-2.5, -1.5]
}

struct Judged {
  double worst = 2.0;
  int below = 0;
  int irregular = 0;
  bool valid = true;
};

// Lexicographic: fewer quads below 0.5, then fewer irregular nodes, then a higher worst.
bool better(const Judged& a, const Judged& b) {
  if (a.valid != b.valid) return a.valid;
  if (a.below != b.below) return a.below < b.below;
  if (a.irregular != b.irregular) return a.irregular < b.irregular;
  return a.worst > b.worst + 1e-12;
}

class Inserter {
 public:
  // The quads at each node in compressed rows (two passes, no per-node
  // allocation: a 10^5-quad mesh with one candidate pays for this only);
  // the few rows an insertion changes, and the new nodes', live in over_.
  explicit Inserter(WorkMesh& w) : w_(w), start_(w.size() + 1, 0) {
    for (const Quad& q : w.quads)
      for (NodeId v : q) ++start_[static_cast<std::size_t>(v) + 1];
    for (std::size_t v = 0; v < w.size(); ++v) start_[v + 1] += start_[v];
    rows_.resize(static_cast<std::size_t>(start_.back()));
    std::vector<std::int32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t q = 0; q < w.quads.size(); ++q)
      for (NodeId v : w.quads[q]) rows_[static_cast<std::size_t>(fill[v]++)] = static_cast<std::int32_t>(q);
  }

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
  WorkMesh& w_;
  std::vector<std::int32_t> start_, rows_;                        // quads at each node (as built)
  std::unordered_map<NodeId, std::vector<std::int32_t>> over_;  // rows changed since
  // Undo log of one attempt.
  std::size_t log_nodes_ = 0, log_quads_ = 0;
  bool logging_ = false;
  std::vector<std::pair<std::int32_t, Quad>> old_quads_;
  std::vector<std::pair<NodeId, Point>> old_points_;
  struct OldRow {
    NodeId v;
    bool had;  // an over_ row existed
    std::vector<std::int32_t> row;
  };
  std::vector<OldRow> old_inc_;

  std::span<const std::int32_t> inc(NodeId v) const {
    if (!over_.empty()) {
      const auto it = over_.find(v);
      if (it != over_.end()) return it->second;
    }
    if (static_cast<std::size_t>(v) + 1 >= start_.size()) return {};
    return {rows_.data() + start_[v], static_cast<std::size_t>(start_[v + 1] - start_[v])};
  }
  std::vector<std::int32_t>& mut(NodeId v) {
    const auto it = over_.find(v);
    if (it != over_.end()) return it->second;
    const std::span<const std::int32_t> r = inc(v);
    return over_[v] = std::vector<std::int32_t>(r.begin(), r.end());
  }
  std::vector<NodeId> moved_;  // nodes to place after a rewrite

  void begin_log() {
    log_nodes_ = w_.size();
    log_quads_ = w_.quads.size();
    logging_ = true;
  }
  void log_clear() {
    old_quads_.clear();
    old_points_.clear();
    old_inc_.clear();
    logging_ = false;
  }
  void undo() {
    for (auto it = old_points_.rbegin(); it != old_points_.rend(); ++it) w_.pts[it->first] = it->second;
    for (auto it = old_quads_.rbegin(); it != old_quads_.rend(); ++it) w_.quads[it->first] = it->second;
    for (auto it = old_inc_.rbegin(); it != old_inc_.rend(); ++it) {
      if (it->had)
        over_[it->v] = std::move(it->row);
      else
        over_.erase(it->v);
    }
    for (std::size_t v = log_nodes_; v < w_.size(); ++v) over_.erase(static_cast<NodeId>(v));
    w_.roll_back(log_nodes_, log_quads_);
    log_clear();
  }
  void save_inc(NodeId v) {
    if (static_cast<std::size_t>(v) >= log_nodes_) return;  // a new node: dropped by undo
    const auto it = over_.find(v);
    if (it != over_.end())
      old_inc_.push_back({v, true, it->second});
    else
      old_inc_.push_back({v, false, {}});
  }
  void set_quad(std::int32_t q, const Quad& quad) {
    old_quads_.emplace_back(q, w_.quads[q]);
    w_.quads[q] = quad;
  }
  void set_point(NodeId v, const Point& p) {
    old_points_.emplace_back(v, w_.pts[v]);
    w_.pts[v] = p;
  }

  // Quad and corner of the directed edge a -> c, or {-1, -1}.
  std::pair<std::int32_t, int> edge(NodeId a, NodeId c) const {
    for (std::int32_t q : inc(a)) {
      const Quad& Q = w_.quads[q];
      const int k = corner_of(Q, a);
      if (Q[(k + 1) & 3] == c) return {q, k};
    }
    return {-1, -1};
  }
  // Closed star: every edge at v is shared by two quads.
  bool interior(NodeId v) const {
    if (inc(v).empty()) return false;
    for (std::int32_t q : inc(v)) {
      const Quad& Q = w_.quads[q];
      const int k = corner_of(Q, v);
      if (edge(Q[(k + 1) & 3], v).first < 0 || edge(v, Q[(k + 3) & 3]).first < 0) return false;
    }
    return true;
  }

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

  // Compass search for v: the position where the worst checked quality of its quads is highest.
  void place(NodeId v) {
    static constexpr double kDir[8][2] = {{1, 0},  {0.7071, 0.7071},   {0, 1},  {-0.7071, 0.7071},
                                          {-1, 0}, {-0.7071, -0.7071}, {0, -1}, {0.7071, -0.7071}};
    const std::span<const std::int32_t> quads = inc(v);
    if (quads.empty()) return;
    const Point p0 = w_.pts[v];
    double h = INFINITY, mean = 0.0;
    std::size_t edges = 0;
    for (std::int32_t q : quads) {
      const Quad& Q = w_.quads[q];
      const int k = corner_of(Q, v);
      for (NodeId u : {Q[(k + 1) & 3], Q[(k + 3) & 3]}) {
        const double l = std::hypot(w_.pts[u].x - p0.x, w_.pts[u].y - p0.y);
        h = std::min(h, l);
        mean += l;
        ++edges;
      }
    }
    mean /= static_cast<double>(edges);
    if (!(h > 0.0)) return;
    const double floor = std::min(h, kMinEdgeFraction * mean);
    const auto too_short = [&](const Point& p) {
      for (std::int32_t q : quads) {
        const Quad& Q = w_.quads[q];
        const int k = corner_of(Q, v);
        for (NodeId u : {Q[(k + 1) & 3], Q[(k + 3) & 3]}) {
          const Point& o = w_.pts[u];
          if ((o.x - p.x) * (o.x - p.x) + (o.y - p.y) * (o.y - p.y) < floor * floor) return true;
        }
      }
      return false;
    };
    const auto worst = [&]() {
      double m = 2.0;
      for (std::int32_t q : quads) {
        const Quad& Q = w_.quads[q];
        m = std::min(m, placement_quality(w_.pts[Q[0]], w_.pts[Q[1]], w_.pts[Q[2]], w_.pts[Q[3]], w_.clearance));
      }
      return m;
    };
    double best = worst();
    Point best_p = p0;
    for (double step = 0.25 * h; step > 0.01 * h; step *= 0.5)
      for (int walk = 0; walk < 4; ++walk) {
        bool improved = false;
        const Point c = best_p;
        for (const auto& d : kDir) {
          const Point p{c.x + step * d[0], c.y + step * d[1]};
          if (too_short(p)) continue;
          w_.pts[v] = p;
          const double m = worst();
          if (m > best + 1e-9) best = m, best_p = p, improved = true;
        }
        w_.pts[v] = p0;
        if (!improved) break;
      }
    if (!(best_p == p0)) set_point(v, best_p);
  }

  // Worst checked quality, quads below 0.5 and irregular interior nodes over the quads at `nodes`.
  Judged judge(const std::vector<NodeId>& nodes) const {
    Judged j;
    std::vector<std::int32_t> quads;
    for (NodeId v : nodes) {
      quads.insert(quads.end(), inc(v).begin(), inc(v).end());
      if (interior(v) && inc(v).size() != 4) ++j.irregular;
    }
    std::sort(quads.begin(), quads.end());
    quads.erase(std::unique(quads.begin(), quads.end()), quads.end());
    for (std::int32_t q : quads) {
      const Quad& c = w_.quads[q];
      const double sj = checked_quad_quality(w_.pts[c[0]], w_.pts[c[1]], w_.pts[c[2]], w_.pts[c[3]], w_.clearance);
      if (sj <= 0.0) j.valid = false;
      j.worst = std::min(j.worst, sj);
      j.below += sj < kSineLimit ? 1 : 0;
    }
    return j;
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
