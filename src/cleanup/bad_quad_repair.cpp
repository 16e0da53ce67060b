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

// Placements of the three best rewrites get the wide placement too.
constexpr std::size_t kWideRewrites = 3;
// The budget's unit: about what one option (a rewrite and a wide
// placement) of the repair before the screen cost, in quad evaluations.
constexpr std::size_t kEvaluationsPerOption = 4000;

double quality(const WorkMesh& w, const Quad& c) {
  return checked_quad_quality(w.pts[c[0]], w.pts[c[1]], w.pts[c[2]], w.pts[c[3]], w.clearance);
}

class Repairer : public LocalEdit {
 public:
  Repairer(WorkMesh& w, std::size_t budget) : LocalEdit(w), budget_(budget) {}
  bool spent() const { return evaluations_ >= budget_; }
  std::size_t evaluations() const { return evaluations_; }

  // The best option at quad q (rewrite 0: none; then each rotation of
  // sides()); kept if it pays. Every rewrite gets its own free nodes
  // placed; the three best of those results (in the order better() gives)
  // also get the wide placement, their free neighbours too (the costly
  // half of the options: most rewrites cannot pay however they are placed).
  bool try_at(std::int32_t q, int max_irregular) {
    if (at_sharp_corner(q)) return false;
    sides_ = sides(q);
    removals_.clear();
    for (NodeId v : w_.quads[q]) {
      std::array<NodeId, 6> H{};
      std::array<std::int32_t, 3> T{};
      if (star3(v, H, T)) removals_.push_back(v);
    }
    set_region(q);
    const Judged before = region_before_;
    if (!before.valid) return false;
    // An option pays if fewer quads are below 0.5 and the worst is not lower.
    const auto pays = [&](const Judged& j) {
      return j.valid && j.irregular - before.irregular <= max_irregular && j.below < before.below &&
             j.worst >= before.worst;
    };
    const int rewrites = 1 + 2 * static_cast<int>(sides_.size()) + 3 * static_cast<int>(removals_.size());
    Judged best = before;
    int best_option = -1;  // 2 rewrite + wide
    const auto consider = [&](int option) {
      Judged j;
      if (!attempt(q, option >> 1, (option & 1) != 0, best_option >= 0 ? &best : nullptr, pays, j)) return false;
      undo();
      // A removal is there to take an irregular node away: it may not add any.
      if ((option >> 1) > 2 * static_cast<int>(sides_.size()) && j.irregular > before.irregular) return false;
      if (pays(j) && (best_option < 0 || better(j, best))) best = j, best_option = option;
      if ((option & 1) == 0) ranked_.emplace_back(j, option >> 1);
      return true;
    };
    ranked_.clear();
    for (int r = 0; r < rewrites && !spent(); ++r) consider(2 * r);
    // First the results that keep the worst (what the wide placement then has to add is a quad fewer below 0.5).
    std::stable_sort(ranked_.begin(), ranked_.end(), [&](const auto& a, const auto& b) {
      const bool ka = a.first.valid && a.first.worst >= before.worst, kb = b.first.valid && b.first.worst >= before.worst;
      return ka != kb ? ka : better(a.first, b.first);
    });
    if (ranked_.size() > kWideRewrites) ranked_.resize(kWideRewrites);
    for (std::size_t i = 0; i < ranked_.size() && !spent(); ++i) consider(2 * ranked_[i].second + 1);
    if (best_option < 0) return false;
    Judged j;
    if (!attempt(q, best_option >> 1, (best_option & 1) != 0, nullptr, pays, j)) return false;
    if (!pays(j)) {  // (the same steps as the option judged: never, but the mesh must stay valid)
      undo();
      return false;
    }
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
  // sides_ and q's corners, and their free neighbours; and the quads at
  // them (the same set after any option: a rotation rewrites two of them
  // and gives a hexagon node new neighbours in the hexagon only), judged
  // before any option.
  void set_region(std::int32_t q) {
    nodes_.clear();
    free_.clear();
    std::array<NodeId, 6> H{};
    std::int32_t other = -1;
    for (const auto& [t, k] : sides_)
      if (hexagon(t, k, H, other)) nodes_.insert(nodes_.end(), H.begin(), H.end());
    std::array<std::int32_t, 3> T{};
    for (NodeId v : removals_)
      if (star3(v, H, T)) nodes_.insert(nodes_.end(), H.begin(), H.end());
    for (NodeId v : w_.quads[q]) nodes_.push_back(v);
    for (NodeId v : free_ring(nodes_)) nodes_.push_back(v);
    std::sort(nodes_.begin(), nodes_.end());
    nodes_.erase(std::unique(nodes_.begin(), nodes_.end()), nodes_.end());
    quads_.clear();
    irregular_.assign(nodes_.size(), 0);
    Judged& j = region_before_;
    j = Judged{};
    std::vector<std::uint8_t> free(nodes_.size(), 0);
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      const NodeId v = nodes_[i];
      quads_.insert(quads_.end(), inc(v).begin(), inc(v).end());
      const bool closed = interior(v);
      irregular_[i] = closed && inc(v).size() != 4 ? 1 : 0;
      free[i] = closed && !w_.fixed[v] ? 1 : 0;
      j.irregular += irregular_[i];
    }
    free_ = std::move(free);
    std::sort(quads_.begin(), quads_.end());
    quads_.erase(std::unique(quads_.begin(), quads_.end()), quads_.end());
    for (std::int32_t t : quads_) {
      const double sj = quality(w_, w_.quads[t]);
      if (sj <= 0.0) j.valid = false;
      j.worst = std::min(j.worst, sj);
      j.below += sj < kSineLimit ? 1 : 0;
    }
    sj_.assign(quads_.size(), 0.0);
    evaluations_ += quads_.size();
  }
  // An interior node in other than four quads.
  bool irregular(NodeId v) const { return inc(v).size() != 4 && interior(v); }
  // The irregular count of the region now, from the nodes the rewrite changed.
  int irregular_now() const {
    int n = region_before_.irregular;
    for (NodeId v : changed_) {
      const auto i = static_cast<std::size_t>(std::lower_bound(nodes_.begin(), nodes_.end(), v) - nodes_.begin());
      n += (irregular(v) ? 1 : 0) - irregular_[i];
    }
    return n;
  }

  // A free interior node. Within the region from the flags set_region()
  // kept: no rewrite here opens or closes a node's star, and a node it
  // takes every quad from (a removal's) has none.
  bool free_node(NodeId u) const {
    if (!free_.empty()) {
      const auto it = std::lower_bound(nodes_.begin(), nodes_.end(), u);
      if (it != nodes_.end() && *it == u) return free_[static_cast<std::size_t>(it - nodes_.begin())] != 0 && !inc(u).empty();
    }
    return !w_.fixed[u] && interior(u);
  }

  // The free interior nodes among `seeds` and their neighbours.
  template <class Nodes>
  std::vector<NodeId> free_ring(const Nodes& seeds) const {
    std::vector<NodeId> out;
    const auto take = [&](NodeId u) {
      if (free_node(u)) out.push_back(u);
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

  // A free interior node v in three quads T (counter-clockwise) and the
  // hexagon they fill, counter-clockwise: H[2 i] is the edge neighbour
  // before T[i] around v, H[2 i + 1] the corner of T[i] opposite v. False
  // if v is no such node or the hexagon's nodes are not distinct.
  bool star3(NodeId v, std::array<NodeId, 6>& H, std::array<std::int32_t, 3>& T) const {
    if (w_.fixed[v] || inc(v).size() != 3 || !interior(v)) return false;
    std::int32_t t = inc(v)[0];
    for (int i = 0; i < 3; ++i) {
      const Quad& Q = w_.quads[t];
      const int k = corner_of(Q, v);
      T[static_cast<std::size_t>(i)] = t;
      H[static_cast<std::size_t>(2 * i)] = Q[(k + 1) & 3];
      H[static_cast<std::size_t>(2 * i + 1)] = Q[(k + 2) & 3];
      t = edge(v, Q[(k + 3) & 3]).first;  // the next quad counter-clockwise: across v's edge to Q[k + 3]
      if (t < 0) return false;
    }
    if (t != T[0]) return false;
    for (int i = 0; i < 6; ++i)
      for (int j = i + 1; j < 6; ++j)
        if (H[i] == H[j]) return false;
    return true;
  }

  // The cut H[s]-H[s+3] of a valence-3 node's hexagon: not an edge already,
  // and the two edge neighbours off it (which lose a quad) keep one, an
  // interior one three.
  bool removal_allowed(const std::array<NodeId, 6>& H, int s) const {
    const NodeId x = H[s], y = H[s + 3];
    if (edge(x, y).first >= 0 || edge(y, x).first >= 0) return false;
    for (int i = 0; i < 6; i += 2) {
      if (i == s || i == s + 3) continue;
      const std::size_t has = inc(H[i]).size();
      if (has < 2 || (interior(H[i]) && has < 4)) return false;
    }
    return true;
  }

  // The screen before an option's placement. A quad of the region none of
  // whose corners moves keeps its quality; one with a corner whose node and
  // both neighbours stay keeps that corner's sine, which bounds its quality
  // from above. So the placement can leave no fewer quads below 0.5 than
  // these bounds say and no higher worst, and the irregular count is the
  // rewrite's. False if the option could then neither pay nor beat `best`
  // (if set): its placement is skipped. Keeps the fixed quads' values in sj_.
  template <class Pays>
  bool hopeful(const Judged* best, const Pays& pays) {
    std::sort(moved_.begin(), moved_.end());
    moved_.erase(std::unique(moved_.begin(), moved_.end()), moved_.end());
    const auto moves = [&](NodeId v) { return std::binary_search(moved_.begin(), moved_.end(), v); };
    Judged bound;  // below: a lower bound; worst: an upper bound
    bound.irregular = irregular_now();
    evaluations_ += quads_.size();
    for (std::size_t i = 0; i < quads_.size(); ++i) {
      const Quad& c = w_.quads[quads_[i]];
      if (c[0] == c[1]) {  // removed
        sj_[i] = 2.0;
        continue;
      }
      const bool m[4] = {moves(c[0]), moves(c[1]), moves(c[2]), moves(c[3])};
      double ub = 2.0;
      if (!m[0] && !m[1] && !m[2] && !m[3]) {
        ub = quality(w_, c);
        sj_[i] = ub;  // final: not computed again after the placement
      } else {
        sj_[i] = -INFINITY;  // computed after the placement
        for (int k = 0; k < 4; ++k) {
          if (m[k] || m[(k + 1) & 3] || m[(k + 3) & 3]) continue;
          const Point &p = w_.pts[c[k]], &a = w_.pts[c[(k + 1) & 3]], &b = w_.pts[c[(k + 3) & 3]];
          const double ix = p.x - b.x, iy = p.y - b.y, ox = a.x - p.x, oy = a.y - p.y;
          ub = std::min(ub, (ix * oy - iy * ox) / (std::sqrt(ix * ix + iy * iy) * std::sqrt(ox * ox + oy * oy)));
        }
      }
      if (!(ub > 0.0)) return false;  // invalid, wherever the free nodes go
      bound.worst = std::min(bound.worst, ub);
      bound.below += ub < kSineLimit - 1e-12 ? 1 : 0;
    }
    bound.worst += 1e-12;  // (a corner's sine by other arithmetic than the quad's)
    if (!pays(bound)) return false;
    if (best == nullptr) return true;
    if (bound.below != best->below) return bound.below < best->below;
    if (bound.irregular != best->irregular) return bound.irregular < best->irregular;
    return bound.worst > best->worst + 1e-12;
  }

  // The region after a placement that hopeful() let through.
  Judged judge_placed() {
    Judged j;
    j.irregular = irregular_now();
    evaluations_ += quads_.size();
    for (std::size_t i = 0; i < quads_.size(); ++i) {
      const double sj = sj_[i] == -INFINITY ? quality(w_, w_.quads[quads_[i]]) : sj_[i];
      if (sj_[i] == 2.0) continue;  // a removed quad
      if (sj <= 0.0) j.valid = false;
      j.worst = std::min(j.worst, sj);
      j.below += sj < kSineLimit ? 1 : 0;
    }
    return j;
  }

  // Rewrite `option` (0: none; 2 i + 1 + d: sides_[i] to its diagonal d),
  // then up to three rounds of placement of its free nodes (without a
  // rewrite: q's free corners), `wide`: with their free neighbours. The
  // screen is the wide one either way (a rewrite it lets through may need
  // the wide placement). False (the mesh as it was) if the option cannot be
  // made or hopeful() rejects it.
  template <class Pays>
  bool attempt(std::int32_t q, int option, bool wide, const Judged* best, const Pays& pays, Judged& out) {
    begin_log();
    moved_.clear();
    changed_.clear();
    own_.clear();
    if (option == 0) {
      for (NodeId v : w_.quads[q])
        if (free_node(v)) own_.push_back(v);
      moved_ = free_ring(w_.quads[q]);
      if (moved_.empty()) {
        undo();
        return false;
      }
    } else if (option > 2 * static_cast<int>(sides_.size())) {
      // Removal of the valence-3 node v: its hexagon cut by H[s]-H[s+3] into two quads, T[2] removed.
      const int r = option - 1 - 2 * static_cast<int>(sides_.size());
      const NodeId v = removals_[static_cast<std::size_t>(r / 3)];
      const int s = r % 3;
      std::array<NodeId, 6> H{};
      std::array<std::int32_t, 3> T{};
      if (!star3(v, H, T) || !removal_allowed(H, s)) {
        undo();
        return false;
      }
      for (NodeId u : H) save_inc(u);
      save_inc(v);
      set_quad(T[0], {H[s], H[s + 1], H[s + 2], H[s + 3]});
      set_quad(T[1], {H[s + 3], H[(s + 4) % 6], H[(s + 5) % 6], H[s]});
      set_quad(T[2], {v, v, v, v});  // removed (dropped at the end)
      for (NodeId u : H) {
        auto& l = mut(u);
        l.erase(std::remove_if(l.begin(), l.end(), [&](std::int32_t x) { return x == T[0] || x == T[1] || x == T[2]; }),
                l.end());
      }
      mut(v).clear();
      for (std::int32_t u : {T[0], T[1]})
        for (NodeId x : w_.quads[u]) mut(x).push_back(u);
      for (NodeId u : H)
        if (free_node(u)) own_.push_back(u);
      moved_ = free_ring(H);
      changed_.assign(H.begin(), H.end());
      changed_.push_back(v);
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
        if (free_node(v)) own_.push_back(v);
      moved_ = free_ring(H);
      changed_.assign(H.begin(), H.end());
    }
    if (!hopeful(best, pays)) {
      undo();
      return false;
    }
    if (!wide) {
      moved_ = own_;
      std::sort(moved_.begin(), moved_.end());
    }
    // Three rounds, or fewer: a round that moves no node ends it (the next would do the same).
    for (int round = 0; round < 3; ++round) {
      const std::size_t moves = old_points_.size();
      for (NodeId v : moved_) place(v);
      if (old_points_.size() == moves) break;
    }
    out = judge_placed();
    return true;
  }

  std::vector<std::pair<std::int32_t, int>> sides_;  // of the quad being repaired
  std::vector<NodeId> nodes_;                         // its region (sorted)
  std::vector<std::uint8_t> irregular_;               // per node of nodes_: irregular before any option
  std::vector<std::uint8_t> free_;                    // per node of nodes_: free and interior (empty: not yet known)
  std::vector<std::int32_t> quads_;                   // the quads at nodes_ (sorted)
  std::vector<double> sj_;                            // per quad of quads_ in an option (-inf: after the placement)
  Judged region_before_;                              // the region before any option
  std::vector<NodeId> changed_;                       // the nodes whose quads the option's rewrite changed
  std::vector<NodeId> removals_;                      // q's corners in three quads (free, interior)
  std::vector<NodeId> own_;                           // the rewrite's free nodes (q's free corners without one)
  std::vector<std::pair<Judged, int>> ranked_;        // rewrites by their own placement
  std::size_t budget_;                                // quad evaluations in all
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
  Repairer rep(work, std::min(std::max<std::size_t>(work.quads.size() / 8, 64), max_attempts) * kEvaluationsPerOption);
  for (int pass = 0; pass < 2; ++pass) {
    std::size_t made = 0;
    for (std::int32_t q : bad) {
      const Quad& c = work.quads[q];
      if (c[0] == c[1] || !(quality(work, c) < kSineLimit)) continue;  // removed or mended by an earlier move
      if (pass == 0) ++stats.candidates;
      if (rep.spent()) break;
      if (rep.try_at(q, max_irregular)) ++made;
    }
    stats.moves += made;
    if (made == 0) break;
  }
  stats.evaluations = rep.evaluations();
  // The quads removed with a valence-3 node go (the others keep their order).
  std::erase_if(work.quads, [](const Quad& c) { return c[0] == c[1]; });
  return stats;
}

}  // namespace quadsplit::detail
