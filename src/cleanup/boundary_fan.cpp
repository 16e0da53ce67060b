#include "cleanup/boundary_fan.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "cleanup/local_polish.hpp"
#include "cleanup/quad_topology.hpp"
#include "smooth/ring_quality.hpp"

namespace quadsplit::detail {
namespace {

constexpr double kSineLimit = 0.5;  // sin 150 degrees: a corner above 150 degrees has a smaller sine

// Sine of quad q's corner k (counter-clockwise quads).
double corner_sine(const WorkMesh& w, const Quad& q, int k) {
  const Point &p = w.pts[q[k]], &a = w.pts[q[(k + 1) & 3]], &b = w.pts[q[(k + 3) & 3]];
  const double ux = a.x - p.x, uy = a.y - p.y, vx = b.x - p.x, vy = b.y - p.y;
  const double lu = std::hypot(ux, uy), lv = std::hypot(vx, vy);
  if (!(lu > 0.0) || !(lv > 0.0)) return 1.0;
  return (ux * vy - uy * vx) / (lu * lv);
}

class Fans {
 public:
  explicit Fans(WorkMesh& work) : t_(work) {}

  // One rotation at boundary node b, corner k of quad q (b = Q[k]).
  bool try_at(std::int32_t q, int k) {
    // Inner edges of (b, p, qq, r): p->qq is side k+1, qq->r is side k+2.
    for (int side : {(k + 2) & 3, (k + 1) & 3}) {
      const std::int32_t h = 4 * q + side;
      const std::int32_t tw = t_.twin[static_cast<std::size_t>(h)];
      if (tw < 0) continue;
      // The hexagon as the clean-up writes it: H = {b', c, d, a, e, f} for half-edge a->b'.
      const std::int32_t q1 = q, q2 = tw >> 2;
      if (q1 == q2) continue;
      const int k1 = side, k2 = tw & 3;
      const Quad Q1 = t_.work.quads[q1], Q2 = t_.work.quads[q2];
      const NodeId a = Q1[k1], bb = Q1[(k1 + 1) & 3];
      // An input edge (a leader: stress leaders seed 2004) must stay; other chords between input nodes may rotate.
      if (t_.work.input_edge(a, bb)) continue;
      const std::array<NodeId, 6> H = {bb, Q1[(k1 + 2) & 3], Q1[(k1 + 3) & 3], a, Q2[(k2 + 2) & 3], Q2[(k2 + 3) & 3]};
      bool distinct = true;
      for (int i = 0; i < 6; ++i)
        for (int j = i + 1; j < 6; ++j) distinct = distinct && H[i] != H[j];
      if (!distinct) continue;
      const NodeId b = Q1[k];
      int s = -1;  // the diagonal H[s] - H[s+3] through b
      for (int i = 1; i <= 2; ++i)
        if (H[i] == b || H[i + 3] == b) s = i;
      if (s < 0) continue;
      const NodeId x = H[s], y = H[s + 3];
      if (t_.work.fixed[x] && t_.work.fixed[y]) continue;  // no new edge between two input nodes
      if (!may_lose(a) || !may_lose(bb)) continue;
      if (has_edge(x, y)) continue;
      // Irregular interior nodes among the four whose quad count changes must not grow.
      const int more = irregular_change(a, -1) + irregular_change(bb, -1) + irregular_change(x, 1) +
                       irregular_change(y, 1);
      if (more > 0) {
        ++irregular_blocked_;
        continue;
      }
      std::array<NodeId, 6> movable{};
      std::size_t nfree = 0;
      for (NodeId v : H)
        if (t_.free[v] && t_.corner[v] >= 0) movable[nfree++] = v;
      region(movable.data(), nfree, q1, q2);
      const Judged before = judge();
      if (before.worst < 0.0) return false;

      const std::array<std::int32_t, 6> ext = t_.pair_outer_twins(h);
      const std::size_t mark = t_.mark();
      t_.write_hexagon(q1, q2, H, ext, s);
      t_.set_valence(a, t_.valence[a] - 1);
      t_.set_valence(bb, t_.valence[bb] - 1);
      t_.set_valence(x, t_.valence[x] + 1);
      t_.set_valence(y, t_.valence[y] + 1);
      if (nfree > 0) {
        polish_nodes(t_, movable.data(), nfree, scratch_);
        polish_nodes(t_, movable.data(), nfree, scratch_);
      }
      region(movable.data(), nfree, q1, q2);
      const Judged after = judge();
      const bool better = after.worst > 0.0 && after.worst >= before.worst && after.below <= before.below &&
                          (after.worst > before.worst + 1e-9 || after.below < before.below);
      if (better) {
        t_.forget();
        return true;
      }
      t_.undo_to(mark);
    }
    return false;
  }

  BoundaryFanStats run(const std::vector<std::pair<std::int32_t, int>>& candidates) {
    BoundaryFanStats stats;
    stats.candidates = candidates.size();
    for (const auto& [q, k] : candidates) {
      const Quad& quad = t_.work.quads[q];
      const NodeId b = quad[k];
      // Still one quad at b with a corner beyond the limit (an earlier move may have changed it).
      if (t_.valence[b] != 1 || !(corner_sine(t_.work, quad, k) < kSineLimit)) continue;
      if (try_at(q, k)) ++stats.moves;
    }
    stats.irregular_blocked = irregular_blocked_;
    return stats;
  }

 private:
  QuadTopology t_;
  PolishScratch scratch_;
  std::size_t irregular_blocked_ = 0;
  std::vector<std::int32_t> fan_, quads_;

  struct Judged {
    double worst = 2.0;
    int below = 0;
  };

  bool may_lose(NodeId v) const {
    if (t_.corner[v] < 0) return false;
    return t_.free[v] ? t_.valence[v] >= 4 : t_.valence[v] >= 2;
  }
  bool interior(NodeId v) {
    std::vector<std::int32_t>& s = fan_;
    return t_.star(v, s);
  }
  int irregular_change(NodeId v, int d) {
    if (!interior(v)) return 0;
    return (t_.valence[v] + d != 4 ? 1 : 0) - (t_.valence[v] != 4 ? 1 : 0);
  }
  bool has_edge(NodeId x, NodeId y) {
    t_.fan(x, fan_);
    for (std::int32_t h : fan_)
      if (t_.to(h) == y || t_.from(QuadTopology::prev(h)) == y) return true;
    return false;
  }
  // The quads at the nodes plus qa, qb, in quads_.
  void region(const NodeId* nodes, std::size_t n, std::int32_t qa, std::int32_t qb) {
    quads_.clear();
    quads_.push_back(qa);
    quads_.push_back(qb);
    for (std::size_t i = 0; i < n; ++i) {
      t_.fan(nodes[i], fan_);
      for (std::int32_t h : fan_) quads_.push_back(h >> 2);
    }
    std::sort(quads_.begin(), quads_.end());
    quads_.erase(std::unique(quads_.begin(), quads_.end()), quads_.end());
  }
  Judged judge() const {
    Judged j;
    const auto& p = t_.work.pts;
    for (std::int32_t q : quads_) {
      const Quad& c = t_.work.quads[q];
      const double sj = checked_quad_quality(p[c[0]], p[c[1]], p[c[2]], p[c[3]], t_.work.clearance);
      if (sj < 0.0) return {-1.0, 0};
      j.worst = std::min(j.worst, sj);
      j.below += sj < kSineLimit ? 1 : 0;
    }
    return j;
  }
};

}  // namespace

BoundaryFanStats boundary_fans(WorkMesh& work) {
  // Cheap first pass: quads per input node, then the corners above the limit at input nodes in one quad.
  std::vector<std::int32_t> count(work.size(), 0);
  for (const Quad& q : work.quads)
    for (NodeId v : q)
      if (work.fixed[v]) ++count[v];
  std::vector<std::pair<std::int32_t, int>> candidates;
  for (std::size_t q = 0; q < work.quads.size(); ++q)
    for (int k = 0; k < 4; ++k) {
      const NodeId v = work.quads[q][k];
      if (work.fixed[v] && count[v] == 1 && corner_sine(work, work.quads[q], k) < kSineLimit)
        candidates.emplace_back(static_cast<std::int32_t>(q), k);
    }
  if (candidates.empty()) return {};
  Fans f(work);
  return f.run(candidates);
}

}  // namespace quadsplit::detail
