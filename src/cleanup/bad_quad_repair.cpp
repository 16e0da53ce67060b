#include "cleanup/bad_quad_repair.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "cleanup/local_edit.hpp"

namespace quadsplit::detail {
namespace {

using namespace local_edit;  // NOLINT: the shared rewrite tools

double quality(const WorkMesh& w, const Quad& c) {
  return checked_quad_quality(w.pts[c[0]], w.pts[c[1]], w.pts[c[2]], w.pts[c[3]], w.clearance);
}

class Repairer : public LocalEdit {
 public:
  Repairer(WorkMesh& w, std::size_t budget) : LocalEdit(w), budget_(budget) {}
  bool spent() const { return budget_ == 0; }

  // The best option at quad q (0: placement only; then each rotation of
  // sides()); kept if it pays.
  bool try_at(std::int32_t q, int max_irregular) {
    if (at_sharp_corner(q)) return false;
    sides_ = sides(q);
    std::vector<NodeId> nodes = region(q);
    const Judged before = judge(nodes);
    if (!before.valid) return false;
    Judged best = before;
    int best_option = -1;
    const int options = 2 * (1 + 2 * static_cast<int>(sides_.size()));
    for (int option = 0; option < options && budget_ > 0; ++option) {
      --budget_;
      Judged j;
      if (!attempt(q, option, nodes, j)) continue;
      undo();
      if (j.valid && j.irregular - before.irregular <= max_irregular && better(j, best)) best = j, best_option = option;
    }
    const bool pays = best_option >= 0 && best.below < before.below && best.worst >= before.worst;
    if (!pays) return false;
    Judged j;
    attempt(q, best_option, nodes, j);
    log_clear();
    return true;
  }

 private:
  // A corner of q is an input node on the mesh boundary whose quads fill
  // less than 90 degrees: what the 30-150 rule leaves to the corner
  // (and what no move here mends), so not worth the options' cost.
  bool at_sharp_corner(std::int32_t q) const {
    for (NodeId v : w_.quads[q]) {
      if (!w_.fixed[v] || interior(v)) continue;
      double sum = 0.0;
      for (std::int32_t t : inc(v)) {
        const Quad& T = w_.quads[t];
        const int k = corner_of(T, v);
        const Point &p = w_.pts[v], &a = w_.pts[T[(k + 1) & 3]], &b = w_.pts[T[(k + 3) & 3]];
        const double ux = a.x - p.x, uy = a.y - p.y, vx = b.x - p.x, vy = b.y - p.y;
        sum += std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
      }
      if (sum < 0.5 * 3.14159265358979323846) return true;
    }
    return false;
  }

  // The edges an option may rotate, as (quad, side) with the side's hexagon
  // allowed: every edge at a corner of q, each once.
  std::vector<std::pair<std::int32_t, int>> sides(std::int32_t q) const {
    std::vector<std::pair<std::int32_t, int>> out;
    std::vector<std::pair<NodeId, NodeId>> seen;
    std::array<NodeId, 6> H{};
    std::int32_t other = -1;
    for (NodeId v : w_.quads[q])
      for (std::int32_t t : inc(v)) {
        const Quad& T = w_.quads[t];
        const int c = corner_of(T, v);
        for (int k : {c, (c + 3) & 3}) {  // the two sides of t at v
          const NodeId a = T[k], b = T[(k + 1) & 3];
          const std::pair<NodeId, NodeId> e{std::min(a, b), std::max(a, b)};
          if (std::find(seen.begin(), seen.end(), e) != seen.end()) continue;
          seen.push_back(e);
          if (hexagon(t, k, H, other)) out.emplace_back(t, k);
        }
      }
    return out;
  }

  // The nodes whose quads an option may change: the hexagons' nodes of
  // sides_ and q's corners, and their free neighbours.
  std::vector<NodeId> region(std::int32_t q) const {
    std::vector<NodeId> nodes;
    std::array<NodeId, 6> H{};
    std::int32_t other = -1;
    for (const auto& [t, k] : sides_)
      if (hexagon(t, k, H, other)) nodes.insert(nodes.end(), H.begin(), H.end());
    for (NodeId v : w_.quads[q]) nodes.push_back(v);
    for (NodeId v : free_ring(nodes)) nodes.push_back(v);
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    return nodes;
  }

  // The free interior nodes among `seeds` and their neighbours.
  template <class Nodes>
  std::vector<NodeId> free_ring(const Nodes& seeds) const {
    std::vector<NodeId> out;
    const auto take = [&](NodeId u) {
      if (!w_.fixed[u] && interior(u)) out.push_back(u);
    };
    for (NodeId v : seeds) {
      take(v);
      for (std::int32_t t : inc(v)) {
        const Quad& T = w_.quads[t];
        const int k = corner_of(T, v);
        take(T[(k + 1) & 3]);
        take(T[(k + 3) & 3]);
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  // The hexagon of q = (a, b, c, d) (a at corner k, side k from a to b) and
  // its neighbour across a-b, counter-clockwise from b: (b, c, d, a, e, f);
  // the current diagonal is H[3]-H[0]. False if the side may not be rotated.
  bool hexagon(std::int32_t q, int k, std::array<NodeId, 6>& H, std::int32_t& other) const {
    const Quad Q = w_.quads[q];
    const NodeId a = Q[k], b = Q[(k + 1) & 3];
    if (w_.input_edge(a, b)) return false;
    const auto nb = edge(b, a);
    if (nb.first < 0 || nb.first == q) return false;
    const Quad& N = w_.quads[nb.first];
    H = {b, Q[(k + 2) & 3], Q[(k + 3) & 3], a, N[(nb.second + 2) & 3], N[(nb.second + 3) & 3]};
    for (int i = 0; i < 6; ++i)
      for (int j = i + 1; j < 6; ++j)
        if (H[i] == H[j]) return false;
    // a and b lose a quad: each keeps one, an interior one three.
    for (NodeId v : {a, b}) {
      const std::size_t has = inc(v).size();
      if (has < 2 || (interior(v) && has < 4)) return false;
    }
    other = nb.first;
    return true;
  }

  // Option o: rewrite o / 2 (0: none; 2 i + 1 + d: sides_[i] to its diagonal
  // d), its free nodes placed alone (o even) or with their free neighbours.
  bool attempt(std::int32_t q, int o, const std::vector<NodeId>& nodes, Judged& out) {
    const int option = o >> 1;
    const bool wide = (o & 1) != 0;
    begin_log();
    moved_.clear();
    if (option == 0) {
      for (NodeId v : w_.quads[q])
        if (!w_.fixed[v] && interior(v)) moved_.push_back(v);
      if (wide) moved_ = free_ring(w_.quads[q]);
      if (moved_.empty()) {
        undo();
        return false;
      }
    } else {
      // (Plain copies, not a structured binding: clang 14, the fuzz build's compiler, cannot capture one.)
      const std::int32_t t = sides_[static_cast<std::size_t>((option - 1) >> 1)].first;
      const int k = sides_[static_cast<std::size_t>((option - 1) >> 1)].second;
      const int s = 1 + ((option - 1) & 1);
      std::array<NodeId, 6> H{};
      std::int32_t other = -1;
      if (!hexagon(t, k, H, other)) {
        undo();
        return false;
      }
      const NodeId x = H[s], y = H[s + 3];
      // The new diagonal must not be an edge already (it would be there twice).
      if (edge(x, y).first >= 0 || edge(y, x).first >= 0) {
        undo();
        return false;
      }
      for (NodeId v : H) save_inc(v);
      set_quad(t, {H[s], H[(s + 1) % 6], H[(s + 2) % 6], H[(s + 3) % 6]});
      set_quad(other, {H[(s + 3) % 6], H[(s + 4) % 6], H[(s + 5) % 6], H[s]});
      for (NodeId v : H) {
        auto& l = mut(v);
        l.erase(std::remove_if(l.begin(), l.end(), [&](std::int32_t u) { return u == t || u == other; }), l.end());
      }
      for (std::int32_t u : {t, other})
        for (NodeId v : w_.quads[u]) mut(v).push_back(u);
      for (NodeId v : H)
        if (!w_.fixed[v] && interior(v)) moved_.push_back(v);
      if (wide) moved_ = free_ring(H);
    }
    for (int round = 0; round < 3; ++round)
      for (NodeId v : moved_) place(v);
    out = judge(nodes);
    return true;
  }

  std::vector<std::pair<std::int32_t, int>> sides_;  // of the quad being repaired
  std::size_t budget_;                                // attempts left
};

}  // namespace

BadQuadRepairStats repair_bad_quads(WorkMesh& work, int max_irregular, std::size_t max_candidates,
                                    std::size_t max_attempts) {
  BadQuadRepairStats stats;
  std::vector<std::int32_t> bad;
  for (std::size_t q = 0; q < work.quads.size(); ++q)
    if (quality(work, work.quads[q]) < kSineLimit) bad.push_back(static_cast<std::int32_t>(q));
  if (bad.empty()) return stats;
  if (bad.size() > max_candidates) bad.resize(max_candidates);
  Repairer rep(work, std::min(std::max<std::size_t>(work.quads.size() / 8, 64), max_attempts));
  for (int pass = 0; pass < 2; ++pass) {
    std::size_t made = 0;
    for (std::int32_t q : bad) {
      if (!(quality(work, work.quads[q]) < kSineLimit)) continue;  // mended by an earlier move
      if (pass == 0) ++stats.candidates;
      if (rep.spent()) break;
      if (rep.try_at(q, max_irregular)) ++made;
    }
    stats.moves += made;
    if (made == 0) break;
  }
  return stats;
}

}  // namespace quadsplit::detail
