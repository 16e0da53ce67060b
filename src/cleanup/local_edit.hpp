#pragma once
// A local rewrite of a few quads with an undo log, the quads at each node
// in compressed rows, a compass-search placement of free nodes and a judge
// of a region: shared by the flat-vertex insertion
// (src/cleanup/flat_vertex_insert.cpp) and the bad-quad repair
// (src/cleanup/bad_quad_repair.cpp). Internal to those two files.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/edge_floor.hpp"
#include "core/work_mesh.hpp"
#include "smooth/ring_quality.hpp"

namespace quadsplit::detail::local_edit {

inline constexpr double kSineLimit = 0.5;  // sin 150 degrees

inline int corner_of(const Quad& q, NodeId v) {
  for (int k = 0; k < 4; ++k)
    if (q[k] == v) return k;
  return -1;
}

// What the placement maximises: the checked quality (core/ring_quality.hpp)
// of a valid quad; below -1 for an invalid one, by its smallest signed corner
// sine, so that a search from a folded start can still climb to a valid one.
inline double placement_quality(const Point& p0, const Point& p1, const Point& p2, const Point& p3, double clearance) {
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
inline bool better(const Judged& a, const Judged& b) {
  if (a.valid != b.valid) return a.valid;
  if (a.below != b.below) return a.below < b.below;
  if (a.irregular != b.irregular) return a.irregular < b.irregular;
  return a.worst > b.worst + 1e-12;
}

class LocalEdit {
 public:
  // The quads at each node in compressed rows (two passes, no per-node
  // allocation: a 10^5-quad mesh with one candidate pays for this only);
  // the few rows an insertion changes, and the new nodes', live in over_.
  explicit LocalEdit(WorkMesh& w) : w_(w), start_(w.size() + 1, 0) {
    for (const Quad& q : w.quads)
      for (NodeId v : q) ++start_[static_cast<std::size_t>(v) + 1];
    for (std::size_t v = 0; v < w.size(); ++v) start_[v + 1] += start_[v];
    rows_.resize(static_cast<std::size_t>(start_.back()));
    std::vector<std::int32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t q = 0; q < w.quads.size(); ++q)
      for (NodeId v : w.quads[q]) rows_[static_cast<std::size_t>(fill[v]++)] = static_cast<std::int32_t>(q);
  }

  // The members and helpers below are the moves' tools (the moves derive).
 protected:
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
  std::size_t evaluations_ = 0;  // quad qualities place() has computed (what it costs)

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
    // The worst over v's quads; it may stop at the first one at or below
    // `stop` (a trial that only wins above that decides the same). The quad
    // that stopped the last trial goes first: it most likely stops the next.
    std::size_t lead = 0;
    const auto worst = [&](double stop) {
      double m = 2.0;
      for (std::size_t i = 0; i < quads.size(); ++i) {
        const std::size_t at = lead + i < quads.size() ? lead + i : lead + i - quads.size();
        const Quad& Q = w_.quads[quads[at]];
        m = std::min(m, placement_quality(w_.pts[Q[0]], w_.pts[Q[1]], w_.pts[Q[2]], w_.pts[Q[3]], w_.clearance));
        ++evaluations_;
        if (m <= stop) {
          lead = at;
          break;
        }
      }
      return m;
    };
    double best = worst(-INFINITY);
    Point best_p = p0;
    for (double step = 0.25 * h; step > 0.01 * h; step *= 0.5)
      for (int walk = 0; walk < 4; ++walk) {
        bool improved = false;
        const Point c = best_p;
        for (const auto& d : kDir) {
          const Point p{c.x + step * d[0], c.y + step * d[1]};
          if (too_short(p)) continue;
          w_.pts[v] = p;
          const double m = worst(best + 1e-9);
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

}  // namespace quadsplit::detail::local_edit
