#include "cleanup/pair_moves.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "cleanup/local_polish.hpp"
#include "smooth/ring_quality.hpp"

namespace quadsplit::detail {
namespace {

constexpr int kRelaxSteps = 4;  // as the single moves (topological_cleanup.cpp)
// Second rotations tried with the guard per first rotation, the cheapest first.
constexpr std::size_t kMaxSeconds = 3;
// The pattern search runs only if the relaxed pair is valid and this close to acceptable.
constexpr double kPolishGap = 0.1;
// A pair never gives a free node more quads than this.
constexpr std::int32_t kMaxValence = 5;

// One edge rotation: half-edge h (a -> b) of quad h / 4, its twin in the
// other quad; the hexagon b, c, d, a, e, f of the two quads (counter-
// clockwise) gets the diagonal H[s] - H[s + 3] (s = 1 or 2) instead of a-b.
struct Rotation {
  std::int32_t h = -1;
  int s = 0;
  std::int32_t q1 = -1, q2 = -1;
  std::array<NodeId, 6> H{};
  NodeId a = -1, b = -1, x = -1, y = -1;
};

class PairMoves {
 public:
  PairMoves(QuadTopology& t, const NodeCost& cost, double floor, bool interior_only, const PairMadeCallback& on_pair)
      : t_(t), cost_(cost), floor_(floor), interior_only_(interior_only), on_pair_(on_pair) {}

  PairMoveStats pass() {
    PairMoveStats stats;
    const std::size_t nq = t_.work.quads.size();
    for (std::size_t h = 0; h < 4 * nq; ++h) {
      const auto hh = static_cast<std::int32_t>(h);
      if (t_.dead[h >> 2] || t_.twin[h] <= hh) continue;
      for (int s = 1; s <= 2; ++s)
        if (try_pair(hh, s)) {
          ++stats.pairs;
          break;
        }
    }
    return stats;
  }

 private:
  QuadTopology& t_;
  const NodeCost& cost_;
  double floor_;
  bool interior_only_;
  const PairMadeCallback& on_pair_;
  std::vector<std::int32_t> fan_, star_, quads_, edges_;
  PolishScratch polish_scratch_;
  struct Second {
    double total;
    std::int32_t h;
    int s;
    Rotation r2;
  };
  std::vector<Second> seconds_;

  bool usable(NodeId v) const { return t_.free[v] && t_.corner[v] >= 0; }
  double quality(const Quad& q) const {
    const auto& p = t_.work.pts;
    return checked_quad_quality(p[q[0]], p[q[1]], p[q[2]], p[q[3]], t_.work.clearance);
  }
  // A free node of valence 4 is at its lowest cost: the common case, decided without the cost function.
  double cost(NodeId v, std::int32_t c) const { return t_.free[v] && c == 4 ? 0.0 : cost_(v, c); }
  int irregular(NodeId v, std::int32_t c) const { return t_.free[v] && c != 4 ? 1 : 0; }
  bool may_lose(NodeId v) const {
    if (t_.corner[v] < 0) return false;
    return t_.free[v] ? t_.valence[v] >= 4 : t_.valence[v] >= 2;
  }
  bool has_edge_any(NodeId x, NodeId y) {
    t_.fan(x, fan_);
    for (std::int32_t h : fan_)
      if (t_.to(h) == y || t_.from(QuadTopology::prev(h)) == y) return true;
    return false;
  }

  // The rotation's nodes (no checks but that both quads are live and distinct).
  bool locate(std::int32_t h, int s, Rotation& r) const {
    const std::int32_t tw = t_.twin[h];
    if (tw < 0) return false;
    r.h = h;
    r.s = s;
    r.q1 = h >> 2;
    r.q2 = tw >> 2;
    if (r.q1 == r.q2 || t_.dead[r.q1] || t_.dead[r.q2]) return false;
    const int k1 = h & 3, k2 = tw & 3;
    const Quad &Q1 = t_.work.quads[r.q1], &Q2 = t_.work.quads[r.q2];
    r.a = Q1[k1];
    r.b = Q1[(k1 + 1) & 3];
    r.H = {r.b, Q1[(k1 + 2) & 3], Q1[(k1 + 3) & 3], r.a, Q2[(k2 + 2) & 3], Q2[(k2 + 3) & 3]};
    r.x = r.H[s];
    r.y = r.H[s + 3];
    return true;
  }
  // Summed cost change of the four nodes (negative: better).
  double delta(const Rotation& r) const {
    const auto va = t_.valence[r.a], vb = t_.valence[r.b], vx = t_.valence[r.x], vy = t_.valence[r.y];
    return cost(r.a, va - 1) - cost(r.a, va) + cost(r.b, vb - 1) - cost(r.b, vb) + cost(r.x, vx + 1) -
           cost(r.x, vx) + cost(r.y, vy + 1) - cost(r.y, vy);
  }
  int more_irregular(const Rotation& r) const {
    const auto va = t_.valence[r.a], vb = t_.valence[r.b], vx = t_.valence[r.x], vy = t_.valence[r.y];
    return irregular(r.a, va - 1) - irregular(r.a, va) + irregular(r.b, vb - 1) - irregular(r.b, vb) +
           irregular(r.x, vx + 1) - irregular(r.x, vx) + irregular(r.y, vy + 1) - irregular(r.y, vy);
  }
  // The rotation lowers the cost of at least one of its nodes (else it cannot start a pair worth making).
  bool helps_one(const Rotation& r) const {
    const auto lower = [&](NodeId v, int d) {
      const auto c = t_.valence[v];
      if (t_.free[v] && c == 4) return false;
      return cost_(v, c + d) < cost_(v, c);
    };
    return lower(r.a, -1) || lower(r.b, -1) || lower(r.x, 1) || lower(r.y, 1);
  }
  // The topological rules of a single rotation (topological_cleanup.cpp, try_swap).
  bool allowed(const Rotation& r) {
    if (interior_only_ && !(t_.free[r.a] && t_.free[r.b] && t_.free[r.x] && t_.free[r.y])) return false;
    // No edge between two input nodes, even a chord that is no input edge:
    // allowing chords here lowered ec_earcut_text's minimum (0.248 -> 0.149).
    if (t_.work.fixed[r.a] && t_.work.fixed[r.b]) return false;
    if (!may_lose(r.a) || !may_lose(r.b)) return false;
    if (t_.corner[r.x] < 0 || t_.corner[r.y] < 0) return false;
    // No free node above valence 5: its quads could not all be good (7 quads: mean angle 51 degrees).
    if ((t_.free[r.x] && t_.valence[r.x] >= kMaxValence) || (t_.free[r.y] && t_.valence[r.y] >= kMaxValence)) return false;
    for (int i = 0; i < 6; ++i)
      for (int j = i + 1; j < 6; ++j)
        if (r.H[i] == r.H[j]) return false;
    if (t_.work.fixed[r.x] && t_.work.fixed[r.y]) return false;
    return !has_edge_any(r.x, r.y);
  }
  // Rewrites the two quads with the new diagonal (QuadTopology::write_hexagon).
  void apply(const Rotation& r) {
    t_.write_hexagon(r.q1, r.q2, r.H, t_.pair_outer_twins(r.h), r.s);
    t_.set_valence(r.a, t_.valence[r.a] - 1);
    t_.set_valence(r.b, t_.valence[r.b] - 1);
    t_.set_valence(r.x, t_.valence[r.x] + 1);
    t_.set_valence(r.y, t_.valence[r.y] + 1);
  }

  // Worst quality over the quads around the free nodes and the listed quads (-1 if one is invalid).
  double worst(const std::vector<NodeId>& nodes, const std::array<std::int32_t, 4>& extra) {
    quads_.assign(extra.begin(), extra.end());
    for (NodeId v : nodes)
      if (t_.star(v, star_))
        for (std::int32_t h : star_) quads_.push_back(h >> 2);
    std::sort(quads_.begin(), quads_.end());
    quads_.erase(std::unique(quads_.begin(), quads_.end()), quads_.end());
    double m = 2.0;
    for (std::int32_t q : quads_) {
      const double s = quality(t_.work.quads[q]);
      if (s < 0.0) return -1.0;
      m = std::min(m, s);
    }
    return m;
  }

  void relax(const std::vector<NodeId>& nodes) {
    for (int it = 0; it < kRelaxSteps; ++it)
      for (NodeId v : nodes) {
        if (!t_.star(v, star_) || star_.empty()) continue;
        double sx = 0, sy = 0;
        for (std::int32_t h : star_) {
          const Point& p = t_.work.pts[t_.to(h)];
          sx += p.x;
          sy += p.y;
        }
        const double k = static_cast<double>(star_.size());
        t_.set_point(v, {sx / k, sy / k});
      }
  }

  // Pattern search on the free nodes (cleanup/local_polish.hpp).
  void polish(const std::vector<NodeId>& nodes) { polish_nodes(t_, nodes.data(), nodes.size(), polish_scratch_); }

  // The second rotations after r1 (applied) that make a pair worth trying: a total cost change
  // below zero and no irregular free node added; in seconds_, lowest total first (ties: half-edge order).
  void find_seconds(const Rotation& r1, double d1, int i1) {
    edges_.clear();
    seconds_.clear();
    for (NodeId v : {r1.a, r1.b, r1.x, r1.y}) {
      t_.fan(v, fan_);
      for (std::int32_t h : fan_)
        for (int k = 0; k < 4; ++k) {
          const std::int32_t e = (h & ~3) | k, tw = t_.twin[e];
          if (tw >= 0) edges_.push_back(std::min(e, tw));
        }
    }
    std::sort(edges_.begin(), edges_.end());
    edges_.erase(std::unique(edges_.begin(), edges_.end()), edges_.end());
    const std::int32_t diagonal = std::min(4 * r1.q1 + 3, 4 * r1.q2 + 3);  // r1 again: a single rotation
    for (std::int32_t e : edges_) {
      if (e == diagonal) continue;
      for (int s = 1; s <= 2; ++s) {
        Rotation r2;
        if (!locate(e, s, r2)) continue;
        if (t_.corner[r2.x] < 0 || t_.corner[r2.y] < 0) continue;
        const double total = d1 + delta(r2);
        if (!(total < -1e-9) || i1 + more_irregular(r2) > 0) continue;
        if (!allowed(r2)) continue;
        seconds_.push_back({total, e, s, r2});
      }
    }
    std::stable_sort(seconds_.begin(), seconds_.end(),
                     [](const Second& p, const Second& q) { return p.total < q.total; });
    if (seconds_.size() > kMaxSeconds) seconds_.resize(kMaxSeconds);
  }

  // A hexagon node is not free (as in the single moves, the pattern search runs only there).
  bool at_boundary(const Rotation& r1, const Rotation& r2) const {
    for (int i = 0; i < 6; ++i)
      if (!t_.free[r1.H[i]] || !t_.free[r2.H[i]]) return true;
    return false;
  }

  static void add_free(const QuadTopology& t, const Rotation& r, std::vector<NodeId>& out) {
    for (NodeId v : r.H)
      if (t.free[v] && t.corner[v] >= 0 && std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
  }

  bool try_pair(std::int32_t h, int s) {
    Rotation r1;
    if (!locate(h, s, r1) || t_.corner[r1.x] < 0 || t_.corner[r1.y] < 0 || !helps_one(r1)) return false;
    if (!allowed(r1)) return false;
    const double d1 = delta(r1);
    const int i1 = more_irregular(r1);
    const std::size_t mark = t_.mark();
    apply(r1);
    find_seconds(r1, d1, i1);
    t_.undo_to(mark);
    for (const Second& second : seconds_) {
      const Rotation& r2 = second.r2;
      std::vector<NodeId> nodes;
      add_free(t_, r1, nodes);
      add_free(t_, r2, nodes);
      const std::array<std::int32_t, 4> rewritten = {r1.q1, r1.q2, r2.q1, r2.q2};
      const double before = worst(nodes, rewritten);
      if (before < 0.0) return false;
      apply(r1);
      Rotation again;
      if (!locate(second.h, second.s, again) || again.H != r2.H) {  // cannot happen: the same edits as above
        t_.undo_to(mark);
        return false;
      }
      apply(again);
      relax(nodes);
      const auto ok = [&](double after) { return after > 0.0 && after >= std::min(before, floor_); };
      double after = worst(nodes, rewritten);
      // The pattern search (the costly part) only where it may close the gap.
      const double target = std::min(before, floor_);
      if (!ok(after) && !nodes.empty() && at_boundary(r1, r2) && after > 0.0 && after >= target - kPolishGap) {
        polish(nodes);
        after = worst(nodes, rewritten);
      }
      if (ok(after)) {
        t_.forget();
        if (on_pair_) {
          std::array<NodeId, 12> changed{};
          std::copy(r1.H.begin(), r1.H.end(), changed.begin());
          std::copy(r2.H.begin(), r2.H.end(), changed.begin() + 6);
          on_pair_(changed.data(), static_cast<int>(changed.size()));
        }
        return true;
      }
      t_.undo_to(mark);
    }
    return false;
  }
};

}  // namespace

PairMoveStats pair_moves_pass(QuadTopology& t, const NodeCost& cost, double floor, bool interior_only,
                              const PairMadeCallback& on_pair) {
  PairMoves moves(t, cost, floor, interior_only, on_pair);
  return moves.pass();
}

}  // namespace quadsplit::detail
