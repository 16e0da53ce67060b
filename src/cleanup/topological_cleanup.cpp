#include "cleanup/topological_cleanup.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "cleanup/irregular_count.hpp"
#include "cleanup/local_polish.hpp"
#include "cleanup/pair_moves.hpp"
#include "cleanup/quad_topology.hpp"
#include "smooth/parallel_ranges.hpp"
#include "smooth/ring_quality.hpp"

namespace quadsplit::detail {
namespace {

constexpr double kFloor = 0.5;        // a move may lower good quads down to this, never below the mesh minimum
constexpr double kSwapGain = 0.05;    // a rotation that keeps irregularity must gain this much worst quality
constexpr int kRelaxSteps = 4;
// A boundary node one quad away from what its angle wants costs about as much as an irregular interior node.
constexpr double kBoundaryWeight = 48.0;
// At the boundary, a rotation may cost up to this much structure (one more
// irregular node) if it lifts a quad below kRescueBelow.
constexpr double kRescueCost = 70.0;
constexpr double kRescueBelow = 0.5;
// A node elimination may lower the worst quad around it only down to this (or the mesh minimum).
constexpr double kRemovalFloor = 0.75;

// With CleanupRules::high_valence_above = k, each quad above k at a free
// node costs this much more: more than a boundary node gains by handing a
// quad to the interior (kBoundaryWeight), so the boundary moves do not pile
// quads onto one interior node (gmsh_stator had a valence-7 node fanned into
// 0.53 quads beside a straight boundary).
constexpr int kHighValenceStep = 48;

class Cleanup {
 public:
  Cleanup(WorkMesh& work, double mesh_min, const CleanupRules& rules, int threads)
      : t_(work, threads), rules_(rules), threads_(threads) {
    double m = mesh_min;
    if (m < -1.0) {
      m = 2.0;
      for (const Quad& q : work.quads) m = std::min(m, quality(q));
    }
    floor_ = std::max(m + 1e-12, kFloor);
  }

  CleanupStats run(int passes) {
    CleanupStats stats;
    const std::size_t nq = t_.work.quads.size();
    const auto nv = static_cast<NodeId>(t_.work.size());
    // A pass after the first tries a candidate again only if a move was
    // accepted near it since its last try (else it would fail the same way):
    // each try reads the state within two quads of its nodes, each move
    // writes within one quad of its hexagon (or collapsed quad), and an
    // accepted move stamps every node within kDirtyRadius quads of that.
    // Skipping only what would fail again, the result is that of full passes.
    stamp_.assign(static_cast<std::size_t>(nv), 0);
    // Candidates a pass visits (bits, ascending; all in the first pass):
    // the stamping also marks the candidates whose nodes it stamps, so a
    // later pass walks only the marked ones (a superset of the stale ones).
    todo_collapse_.assign((nq + 63) / 64, ~std::uint64_t{0});
    todo_remove_.assign((static_cast<std::size_t>(nv) + 63) / 64, ~std::uint64_t{0});
    todo_swap_.assign((4 * nq + 63) / 64, ~std::uint64_t{0});
    std::vector<std::uint32_t> tried_collapse(2 * nq, 0), tried_remove(static_cast<std::size_t>(nv), 0),
        tried_swap(4 * nq, 0);
    auto stale = [&](std::uint32_t tried, const Quad& q) {
      return stamp_[q[0]] > tried || stamp_[q[1]] > tried || stamp_[q[2]] > tried || stamp_[q[3]] > tried;
    };
    // With threads, the first pass first runs the read-only first tests of
    // every collapse and rotation in parallel on the mesh as it is; the pass
    // then skips a candidate that failed them unless a move was accepted near
    // it since: the same result for every thread count. (Later passes try
    // little beyond the stamped candidates: the parallel tests would cost more.)
    // The first tests also write the todo bits: set for the hopeful
    // candidates only, and set by touched() for every candidate of a quad
    // whose hopeful bits it raises, so the pass visits what it would try
    // with every bit set and skips the rest without a look. A skipped one
    // keeps tried = 0; that is the same as its visit's clock for the later
    // passes' staleness test, because a candidate is hopeless at its visit
    // only if no node of its quads was stamped before it (a stamp raises
    // the hopeful bits of the quads at the node and of their edge neighbours).
    const std::size_t chunks = chunk_count(nq, threads_, kQuadsPerThread);
    // (An accepted move sets every bit of the quads at the nodes it stamps
    // and of their edge neighbours: all that a candidate's first tests read.)
    std::vector<std::uint8_t> hopeful(chunks > 1 ? nq : 0, 0);
    for (int p = 0; p < passes; ++p) {
      std::size_t changed = 0;
      const bool first_tests = chunks > 1 && p == 0;
      hopeful_ = first_tests ? &hopeful : nullptr;
      if (first_tests) {
        // In 64-quad words: a chunk also writes its words of the todo bits,
        // which then hold the hopeful candidates only (see touched()), so the
        // pass walks those instead of every quad and half-edge.
        const std::size_t words = (nq + 63) / 64;
        for_chunks(words, chunks, [&](std::size_t wb, std::size_t we, std::size_t) {
          for (std::size_t w = wb; w < we; ++w) {
            std::uint64_t collapse_word = 0, swap_words[4] = {0, 0, 0, 0};
            for (std::size_t q = 64 * w; q < std::min(nq, 64 * w + 64); ++q) {
              if (t_.dead[q]) continue;
              std::uint8_t bits = 0;
              for (int k = 0; k < 2; ++k)
                if (collapse_hopeful(static_cast<std::int32_t>(q), k)) bits |= static_cast<std::uint8_t>(1 << k);
              for (int k = 0; k < 4; ++k) {
                const auto h = static_cast<std::int32_t>(4 * q) + k;
                if (t_.twin[static_cast<std::size_t>(h)] > h && swap_hopeful(h)) {
                  bits |= static_cast<std::uint8_t>(4 << k);
                  const auto hu = static_cast<std::size_t>(h);
                  swap_words[(hu >> 6) - 4 * w] |= std::uint64_t{1} << (hu & 63);
                }
              }
              if (bits & 3) collapse_word |= std::uint64_t{1} << (q & 63);
              hopeful[q] = bits;
            }
            todo_collapse_[w] = collapse_word;
            for (std::size_t i = 0; i < 4 && 4 * w + i < todo_swap_.size(); ++i) todo_swap_[4 * w + i] = swap_words[i];
          }
        });
        // Likewise the node removals: a node's valence and corner change
        // only in a move that stamps it (and so marks it again).
        for_chunks(todo_remove_.size(), chunks, [&](std::size_t wb, std::size_t we, std::size_t) {
          for (std::size_t w = wb; w < we; ++w) {
            std::uint64_t word = 0;
            for (std::size_t v = 64 * w; v < std::min(static_cast<std::size_t>(nv), 64 * w + 64); ++v)
              if (t_.free[v] && t_.valence[v] == 3 && t_.corner[v] >= 0) word |= std::uint64_t{1} << (v & 63);
            todo_remove_[w] = word;
          }
        });
      }
      auto hopeless = [&](std::size_t q, int bit) { return first_tests && !(hopeful[q] & (1 << bit)); };
      each_marked(todo_collapse_, nq, [&](std::size_t q) {
        for (int k = 0; k < 2; ++k) {
          if (t_.dead[q]) continue;
          const Quad before = t_.work.quads[q];
          std::uint32_t& tried = tried_collapse[2 * q + static_cast<std::size_t>(k)];
          if (p > 0 && !stale(tried, before)) continue;
          tried = clock_;
          if (hopeless(q, k)) continue;
          if (try_collapse(static_cast<std::int32_t>(q), k)) {
            ++stats.collapses, ++changed;
            touched(before.data(), 4);
          }
        }
      });
      each_marked(todo_remove_, static_cast<std::size_t>(nv), [&](std::size_t vi) {
        const auto v = static_cast<NodeId>(vi);
        std::uint32_t& tried = tried_remove[vi];
        if (p > 0 && !(stamp_[v] > tried)) return;
        tried = clock_;
        if (!(t_.free[v] && t_.valence[v] == 3 && t_.corner[v] >= 0)) return;
        NodeId ring[7];
        int n = 0;
        ring[n++] = v;
        if (t_.star(v, star_) && star_.size() == 3)
          for (std::int32_t h : star_) ring[n++] = t_.to(h), ring[n++] = t_.to(QuadTopology::next(h));
        if (try_remove3(v)) {
          ++stats.removals, ++changed;
          touched(ring, n);
        }
      });
      each_marked(todo_swap_, 4 * nq, [&](std::size_t h) {
        const auto hh = static_cast<std::int32_t>(h);
        if (t_.dead[h >> 2] || !(t_.twin[h] > hh)) return;
        const Quad q1 = t_.work.quads[h >> 2], q2 = t_.work.quads[static_cast<std::size_t>(t_.twin[h] >> 2)];
        std::uint32_t& tried = tried_swap[h];
        if (p > 0 && !stale(tried, q1) && !stale(tried, q2)) return;
        tried = clock_;
        if (hopeless(h >> 2, 2 + static_cast<int>(h & 3))) return;
        if (try_swap(hh)) {
          ++stats.swaps, ++changed;
          const NodeId hex[8] = {q1[0], q1[1], q1[2], q1[3], q2[0], q2[1], q2[2], q2[3]};
          touched(hex, 8);
        }
      });
      if (rules_.pair_moves) {  // src/cleanup/pair_moves.hpp; a pair counts as two rotations too
        const auto node_cost = [this](NodeId v, std::int32_t c) { return cost(v, c); };
        // A pair stamps its hexagons like any accepted move, so the next pass retries what it may have unblocked.
        const auto made = [this](const NodeId* nodes, int count) { touched(nodes, count); };
        const std::size_t pairs =
            pair_moves_pass(t_, node_cost, floor_, rules_.pair_moves_interior_only, made).pairs;
        stats.pairs += pairs, stats.swaps += 2 * pairs, changed += pairs;
      }
      ++stats.passes;
      if (changed == 0) break;
    }
    hopeful_ = nullptr;
    std::vector<Quad>& quads = t_.work.quads;
    std::size_t w = 0;
    for (std::size_t q = 0; q < quads.size(); ++q)
      if (!t_.dead[q]) quads[w++] = quads[q];
    quads.resize(w);
    return stats;
  }

 private:
  QuadTopology t_;
  CleanupRules rules_;
  int threads_ = 1;
  static constexpr std::size_t kQuadsPerThread = 50000;  // below this a thread costs more than it saves
  double floor_ = kFloor;

  // Irregular nodes first (the share users see), then how far they are from 4.
  int irregularity(std::int32_t valence) const {
    const int high = rules_.high_valence_above;
    return (valence != 4 ? 64 : 0) + (valence - 4) * (valence - 4) +
           (high > 0 && valence > high ? kHighValenceStep * (valence - high) : 0);
  }
  std::vector<std::int32_t> star_, star2_, around_;
  PolishScratch polish_scratch_;
  // Accepted moves so far, and per node the count when one was accepted near it.
  static constexpr int kDirtyRadius = 3;
  std::uint32_t clock_ = 0;
  std::vector<std::uint32_t> stamp_, reach_;
  std::vector<NodeId> frontier_, next_frontier_;
  std::vector<std::uint64_t> todo_collapse_, todo_remove_, todo_swap_;
  std::vector<std::uint8_t>* hopeful_ = nullptr;  // the pass's first-test bits, when run in parallel
  std::vector<std::int32_t> fan_;

  // An accepted move around `seeds` (the nodes of its quads before the
  // move): stamps the nodes within kDirtyRadius quads of them.
  void touched(const NodeId* seeds, int n) {
    ++clock_;
    if (reach_.size() != stamp_.size()) reach_.assign(stamp_.size(), 0);
    auto mark = [](std::vector<std::uint64_t>& bits, std::size_t i) { bits[i >> 6] |= std::uint64_t{1} << (i & 63); };
    // Marks the candidates of stamped node v, whose quads are in fan_.
    auto mark_fan = [&](NodeId v) {
      mark(todo_remove_, static_cast<std::size_t>(v));
      for (std::int32_t h : fan_) {
        const std::int32_t q = h >> 2;
        mark(todo_collapse_, static_cast<std::size_t>(q));
        if (hopeful_) (*hopeful_)[static_cast<std::size_t>(q)] = 0xff;
        for (int k = 0; k < 4; ++k) {
          mark(todo_swap_, static_cast<std::size_t>(4 * q + k));
          const std::int32_t tw = t_.twin[static_cast<std::size_t>(4 * q + k)];
          if (tw < 0) continue;
          mark(todo_swap_, static_cast<std::size_t>(tw));
          if (hopeful_) {
            // Every candidate of the edge neighbour, as with all todo bits set.
            const std::int32_t nb = tw >> 2;
            (*hopeful_)[static_cast<std::size_t>(nb)] = 0xff;
            mark(todo_collapse_, static_cast<std::size_t>(nb));
            for (int j = 0; j < 4; ++j) mark(todo_swap_, static_cast<std::size_t>(4 * nb + j));
          }
        }
      }
    };
    frontier_.clear();
    for (int i = 0; i < n; ++i)
      if (reach_[seeds[i]] != clock_) reach_[seeds[i]] = clock_, frontier_.push_back(seeds[i]);
    for (NodeId v : frontier_) stamp_[v] = clock_;
    for (int r = 0; r < kDirtyRadius; ++r) {
      next_frontier_.clear();
      for (NodeId v : frontier_) {
        t_.fan(v, fan_);
        mark_fan(v);
        for (std::int32_t h : fan_)
          for (NodeId u : t_.work.quads[h >> 2])
            if (reach_[u] != clock_) {
              reach_[u] = clock_;
              stamp_[u] = clock_;
              next_frontier_.push_back(u);
            }
      }
      frontier_.swap(next_frontier_);
    }
    for (NodeId v : frontier_) {
      t_.fan(v, fan_);
      mark_fan(v);
    }
  }

  // Calls f(i) for the marked i < n in ascending order, unmarking each
  // first; an i marked during the walk is visited in it if it lies ahead,
  // else left for the next walk.
  template <class F>
  static void each_marked(std::vector<std::uint64_t>& bits, std::size_t n, F&& f) {
    std::size_t i = 0;
    while (i < n) {
      std::size_t w = i >> 6;
      std::uint64_t word = bits[w] & (~std::uint64_t{0} << (i & 63));
      while (word == 0) {
        if (++w >= bits.size()) return;
        word = bits[w];
      }
      const std::size_t j = (w << 6) + static_cast<std::size_t>(std::countr_zero(word));
      if (j >= n) return;
      bits[w] &= ~(std::uint64_t{1} << (j & 63));
      f(j);
      i = j + 1;
    }
  }

  double quality(const Quad& q) const {
    const auto& p = t_.work.pts;
    return checked_quad_quality(p[q[0]], p[q[1]], p[q[2]], p[q[3]], t_.work.clearance);
  }
  bool usable(NodeId v) const { return t_.free[v] && t_.corner[v] >= 0; }

  // Distinct live quads around the nodes (all interior), in around_.
  void collect_quads(const NodeId* nodes, int n) {
    around_.clear();
    for (int i = 0; i < n; ++i) {
      if (!t_.star(nodes[i], star2_)) continue;
      for (std::int32_t h : star2_) around_.push_back(h >> 2);
    }
    std::sort(around_.begin(), around_.end());
    around_.erase(std::unique(around_.begin(), around_.end()), around_.end());
  }
  // Worst quality over around_ (-1 if one is invalid).
  double worst_around() const {
    double m = 2.0;
    for (std::int32_t q : around_) {
      const double s = quality(t_.work.quads[q]);
      if (s < 0.0) return -1.0;
      m = std::min(m, s);
    }
    return m;
  }
  double worst_near(const NodeId* nodes, int n) {
    collect_quads(nodes, n);
    return worst_around();
  }
  // Worst quality around the nodes and the two quads qa, qb (-1 if one is invalid).
  double worst_near(const NodeId* nodes, int n, std::int32_t qa, std::int32_t qb) {
    collect_quads(nodes, n);
    around_.push_back(qa);
    around_.push_back(qb);
    return worst_around();
  }

  bool has_edge(NodeId x, NodeId y) {
    if (!t_.star(x, star2_)) return true;
    for (std::int32_t h : star2_)
      if (t_.to(h) == y) return true;
    return false;
  }

  // A few Gauss-Seidel Laplacian steps on the given (interior) nodes.
  void relax(const NodeId* nodes, int n) {
    for (int it = 0; it < kRelaxSteps; ++it)
      for (int i = 0; i < n; ++i) {
        if (!t_.star(nodes[i], star2_) || star2_.empty()) continue;
        double sx = 0, sy = 0;
        for (std::int32_t h : star2_) {
          const Point& p = t_.work.pts[t_.to(h)];
          sx += p.x;
          sy += p.y;
        }
        const double k = static_cast<double>(star2_.size());
        t_.set_point(nodes[i], {sx / k, sy / k});
      }
  }

  bool accept(double before, double after) const { return after > 0.0 && after >= std::min(before, floor_); }

  bool try_collapse(std::int32_t q, int k) {
    if (!collapse_hopeful(q, k)) return false;
    const Quad quad = t_.work.quads[q];
    const NodeId a = quad[k], b = quad[k + 1], c = quad[(k + 2) % 4], d = quad[(k + 3) % 4];
    // The third neighbours of a and c must differ (else two edges would merge).
    NodeId x = -1, y = -1;
    if (!t_.star(a, star_)) return false;
    for (std::int32_t h : star_)
      if (t_.to(h) != b && t_.to(h) != d) x = t_.to(h);
    if (!t_.star(c, star_)) return false;
    for (std::int32_t h : star_)
      if (t_.to(h) != b && t_.to(h) != d) y = t_.to(h);
    if (x < 0 || y < 0 || x == y || x == c || y == a) return false;
    const NodeId old_nodes[4] = {a, b, c, d};
    const double before = worst_near(old_nodes, 4);
    if (before < 0.0) return false;

    const std::size_t mark = t_.mark();
    const std::int32_t h_ab = 4 * q + k, h_bc = QuadTopology::next(h_ab), h_cd = QuadTopology::next(h_bc),
                       h_da = QuadTopology::next(h_cd);
    const std::int32_t t1 = t_.twin[h_ab], t2 = t_.twin[h_bc], t3 = t_.twin[h_cd], t4 = t_.twin[h_da];
    if (t1 < 0 || t2 < 0 || t3 < 0 || t4 < 0) return false;
    t_.star(c, star_);
    for (std::int32_t h : star_)
      if ((h >> 2) != q) t_.set_corner(h >> 2, h & 3, a);
    t_.set_twin(t1, t2);
    t_.set_twin(t2, t1);
    t_.set_twin(t3, t4);
    t_.set_twin(t4, t3);
    t_.set_dead(q);
    t_.set_node_corner(a, t4);
    t_.set_node_corner(b, t1);
    t_.set_node_corner(d, t3);
    t_.set_node_corner(c, -1);
    t_.set_valence(a, 4);
    t_.set_valence(b, t_.valence[b] - 1);
    t_.set_valence(d, t_.valence[d] - 1);
    t_.set_valence(c, 0);
    const Point &pa = t_.work.pts[a], &pc = t_.work.pts[c];
    t_.set_point(a, {0.5 * (pa.x + pc.x), 0.5 * (pa.y + pc.y)});
    const NodeId moved[3] = {a, b, d};
    relax(moved, 3);
    const double after = worst_near(moved, 3);
    if (accept(before, after)) {
      t_.forget();
      return true;
    }
    t_.undo_to(mark);
    return false;
  }

  // What a node costs at quad count c: a free node's irregularity, or for a
  // boundary (or fixed) node how far c is from the count its angle wants.
  double cost(NodeId v, std::int32_t c) const {
    if (t_.free[v]) return irregularity(c);
    const double d = c - static_cast<double>(t_.wanted[v]);
    return kBoundaryWeight * d * d;
  }
  // 1 if v would be an irregular interior node at quad count c (what the irregular share counts).
  int irregular(NodeId v, std::int32_t c) const { return t_.free[v] && c != 4 ? 1 : 0; }
  // Quads at a node may go down to 3 (interior) or 1 (boundary, fixed nodes: their fan is open or pinned).
  bool may_lose(NodeId v) const {
    if (t_.corner[v] < 0) return false;
    return t_.free[v] ? t_.valence[v] >= 4 : t_.valence[v] >= 2;
  }

  bool has_edge_any(NodeId x, NodeId y) {
    t_.fan(x, star2_);
    for (std::int32_t h : star2_)
      if (t_.to(h) == y || t_.from(QuadTopology::prev(h)) == y) return true;
    return false;
  }

  // Pattern search on the free nodes (cleanup/local_polish.hpp).
  void polish(const NodeId* nodes, int n) { polish_nodes(t_, nodes, static_cast<std::size_t>(n), polish_scratch_); }

  // Node elimination: the three quads around an interior node v of valence 3
  // form a hexagon n0 o0 n1 o1 n2 o2 (n: v's edge neighbours); it becomes two
  // quads split by a diagonal, so v goes, two of the n lose a quad and one o gains one.
  bool try_remove3(NodeId v) {
    if (!t_.star(v, star_) || star_.size() != 3) return false;
    std::array<NodeId, 6> H{};
    std::array<std::int32_t, 6> ext{};
    std::array<std::int32_t, 3> qs{};
    for (int k = 0; k < 3; ++k) {
      const std::int32_t hk = star_[k];
      qs[k] = hk >> 2;
      H[2 * k] = t_.to(hk);
      H[2 * k + 1] = t_.to(QuadTopology::next(hk));
      ext[2 * k] = t_.twin[QuadTopology::next(hk)];
      ext[2 * k + 1] = t_.twin[QuadTopology::next(QuadTopology::next(hk))];
    }
    for (int i = 0; i < 6; ++i)
      for (int j = i + 1; j < 6; ++j)
        if (H[i] == H[j]) return false;
    for (int k = 0; k < 3; ++k)
      if (t_.work.quads[qs[k]][0] < 0) return false;
    std::array<NodeId, 6> hex_free{};
    int nfree = 0;
    for (NodeId u : H)
      if (usable(u)) hex_free[nfree++] = u;
    // Only next to the boundary: inside, the collapses and rotations do better
    // (two larger quads there cost more worst quality than the smoothers recover).
    bool at_boundary = false;
    for (NodeId u : H) at_boundary = at_boundary || !t_.free[u];
    if (!at_boundary) return false;
    double before = -2.0;
    for (int s = 0; s < 3; ++s) {
      // Diagonal H[s] - H[s+3]; the n's (even positions) not on it lose a quad, the o on it gains one.
      const NodeId x = H[s], y = H[s + 3];
      double gain = cost(v, 3);
      int more_irregular = -1;  // v goes
      bool ok = true;
      for (int i = 0; i < 6; ++i) {
        const NodeId u = H[i];
        const bool on_diag = i == s || i == s + 3;
        const int d = (i % 2 == 0) ? (on_diag ? 0 : -1) : (on_diag ? 1 : 0);
        if (d == 0) continue;
        if (d < 0 && !may_lose(u)) ok = false;
        gain += cost(u, t_.valence[u]) - cost(u, t_.valence[u] + d);
        more_irregular += irregular(u, t_.valence[u] + d) - irregular(u, t_.valence[u]);
      }
      // One interior node fewer: the irregular share drops only if the irregular count does.
      if (!ok || gain <= 0.0 || more_irregular >= 0) continue;
      if (has_edge_any(x, y)) continue;
      if (before < -1.0) {
        collect_quads(hex_free.data(), nfree);
        for (std::int32_t q : qs) around_.push_back(q);
        std::sort(around_.begin(), around_.end());
        around_.erase(std::unique(around_.begin(), around_.end()), around_.end());
        before = worst_around();
        if (before < 0.0) return false;
      }
      const std::size_t mark = t_.mark();
      const std::int32_t qa = qs[0], qb = qs[1];
      t_.write_hexagon(qa, qb, H, ext, s);
      t_.set_dead(qs[2]);
      for (int i = 0; i < 6; ++i) {
        const bool on_diag = i == s || i == s + 3;
        const int d = (i % 2 == 0) ? (on_diag ? 0 : -1) : (on_diag ? 1 : 0);
        if (d != 0) t_.set_valence(H[i], t_.valence[H[i]] + d);
      }
      t_.set_node_corner(v, -1);
      t_.set_valence(v, 0);
      relax(hex_free.data(), nfree);
      auto after_move = [&]() { return worst_near(hex_free.data(), nfree, qa, qb); };
      // Stricter than the other moves: the smoothers recover less around the two larger quads.
      auto ok_now = [&](double after) { return after > 0.0 && after >= std::min(before, std::max(floor_, kRemovalFloor)); };
      double after = after_move();
      if (!ok_now(after) && nfree > 0) {
        polish(hex_free.data(), nfree);
        after = after_move();
      }
      if (ok_now(after)) {
        t_.forget();
        return true;
      }
      t_.undo_to(mark);
    }
    return false;
  }

  // The read-only first tests of try_collapse / try_swap (keep them the
  // same): false means that try would return false before changing anything.
  bool collapse_hopeful(std::int32_t q, int k) const {
    const Quad& quad = t_.work.quads[q];
    const NodeId a = quad[k], b = quad[k + 1], c = quad[(k + 2) % 4], d = quad[(k + 3) % 4];
    if (!usable(a) || !usable(b) || !usable(c) || !usable(d)) return false;
    if (t_.valence[a] != 3 || t_.valence[c] != 3 || t_.valence[b] < 4 || t_.valence[d] < 4) return false;
    return irregularity(3) + irregularity(3) + irregularity(t_.valence[b]) + irregularity(t_.valence[d]) -
               irregularity(4) - irregularity(t_.valence[b] - 1) - irregularity(t_.valence[d] - 1) >
           0;
  }
  // A rotation of half-edge h as far as its first, read-only tests: the two
  // quads, the hexagon b, c, d, a, e, f (counter-clockwise) and the gain of
  // each new diagonal H[s]-H[s+3] (-1e300 where it is not possible).
  struct SwapPlan {
    std::int32_t q1 = -1, q2 = -1;
    int k1 = 0, k2 = 0;
    Quad Q1{}, Q2{};
    NodeId a = -1, b = -1;
    std::array<NodeId, 6> H{};
    bool at_boundary = false;
    double gains[3] = {0, -1e300, -1e300};
  };
  // False if the rotation cannot pay off (the cheap exit of most edges of a
  // regular region); try_swap and the parallel first tests share it.
  bool plan_swap(std::int32_t h, SwapPlan& p) const {
    const std::int32_t tw = t_.twin[h];
    p.q1 = h >> 2, p.q2 = tw >> 2;
    if (p.q1 == p.q2 || t_.dead[p.q2]) return false;
    p.k1 = h & 3, p.k2 = tw & 3;
    p.Q1 = t_.work.quads[p.q1], p.Q2 = t_.work.quads[p.q2];
    const Quad &Q1 = p.Q1, &Q2 = p.Q2;
    const int k1 = p.k1, k2 = p.k2;
    const NodeId a = p.a = Q1[k1], b = p.b = Q1[(k1 + 1) % 4];
    // An input edge (a leader) must stay; a chord between two input nodes may rotate.
    if (t_.work.input_edge(a, b)) return false;
    if (!may_lose(a) || !may_lose(b)) return false;
    p.H = {b, Q1[(k1 + 2) % 4], Q1[(k1 + 3) % 4], a, Q2[(k2 + 2) % 4], Q2[(k2 + 3) % 4]};
    for (NodeId v : p.H) p.at_boundary = p.at_boundary || !t_.free[v];
    const double base = cost(a, t_.valence[a] - 1) - cost(a, t_.valence[a]) + cost(b, t_.valence[b] - 1) -
                        cost(b, t_.valence[b]);
    bool hope = false;
    for (int s = 1; s <= 2; ++s) {
      const NodeId x = p.H[s], y = p.H[s + 3];
      if (t_.corner[x] < 0 || t_.corner[y] < 0) continue;
      p.gains[s] = -(base + cost(x, t_.valence[x] + 1) - cost(x, t_.valence[x]) + cost(y, t_.valence[y] + 1) -
                     cost(y, t_.valence[y]));
      hope = hope || p.gains[s] >= 0.0 || (p.at_boundary && p.gains[s] >= -kRescueCost);
    }
    return hope;
  }
  bool swap_hopeful(std::int32_t h) const {
    SwapPlan p;
    return plan_swap(h, p);
  }

  bool try_swap(std::int32_t h) {
    SwapPlan plan;
    if (!plan_swap(h, plan)) return false;
    const std::int32_t q1 = plan.q1, q2 = plan.q2;
    const int k1 = plan.k1;
    const Quad &Q1 = plan.Q1, &Q2 = plan.Q2;
    const NodeId a = plan.a, b = plan.b;
    const std::array<NodeId, 6>& H = plan.H;
    const bool at_boundary = plan.at_boundary;
    const double* gains = plan.gains;
    for (int i = 0; i < 6; ++i)
      for (int j = i + 1; j < 6; ++j)
        if (H[i] == H[j]) return false;
    // A move that does not lower the cost must rescue a bad quad at the boundary.
    double here = 2.0;
    if (at_boundary && gains[1] <= 0.0 && gains[2] <= 0.0) {
      here = std::min(quality(Q1), quality(Q2));
      if (!(here < kRescueBelow)) return false;
    }
    const std::array<std::int32_t, 6> ext = t_.pair_outer_twins(4 * q1 + k1);  // b->c, c->d, d->a, a->e, e->f, f->b
    std::array<NodeId, 6> hex_free{};
    int nfree = 0;
    for (NodeId v : H)
      if (usable(v)) hex_free[nfree++] = v;
    double before = -2.0;
    const bool chord = t_.work.fixed[a] && t_.work.fixed[b];
    // A chord between two input nodes (no input edge) rotates only to lift a
    // quad below 0.5: otherwise 2 more of 120 generated domains ended with a
    // lower minimum (a less irregular default split beat a better variant).
    if (chord && !(std::min(quality(Q1), quality(Q2)) < kRescueBelow)) return false;
    auto over_full = [&](NodeId v) { return static_cast<float>(t_.valence[v]) > t_.wanted[v] + 1.5f; };
    for (int s = 1; s <= 2; ++s) {
      const NodeId x = H[s], y = H[s + 3];
      const double gain = gains[s];
      if (gain < -1e299) continue;
      const int more_irregular = irregular(a, t_.valence[a] - 1) - irregular(a, t_.valence[a]) +
                                 irregular(b, t_.valence[b] - 1) - irregular(b, t_.valence[b]) +
                                 irregular(x, t_.valence[x] + 1) - irregular(x, t_.valence[x]) +
                                 irregular(y, t_.valence[y] + 1) - irregular(y, t_.valence[y]);
      // Never more irregular interior nodes, except by one to lift a bad quad at the boundary.
      const bool rescue_only = more_irregular > 0 || gain < 0.0;
      if (more_irregular > 1 || (rescue_only && !at_boundary)) continue;
      // A chord between two input nodes (no input edge) rotates only to take a
      // quad from an input node with two or more too many (gmsh_foil_bernhard's
      // V180/4). With one too many, tests/data/quality/hook_bar.poly's bar lost
      // its ring variant (min SJ 0.49 -> 0.38).
      if (chord && !over_full(a) && !over_full(b)) continue;
      if (gain < 0.0 && !(at_boundary && gain >= -kRescueCost)) continue;
      if (gain == 0.0 && !at_boundary && !(t_.free[x] && t_.free[y])) continue;
      if (t_.work.fixed[x] && t_.work.fixed[y]) continue;  // keep input nodes' edges to the interior
      if (has_edge_any(x, y)) continue;
      if (before < -1.0) {
        before = worst_near(hex_free.data(), nfree, q1, q2);
        if (before < 0.0) return false;
      }
      const std::size_t mark = t_.mark();
      t_.write_hexagon(q1, q2, H, ext, s);  // the new diagonal H[s]-H[s+3]
      t_.set_valence(a, t_.valence[a] - 1);
      t_.set_valence(b, t_.valence[b] - 1);
      t_.set_valence(x, t_.valence[x] + 1);
      t_.set_valence(y, t_.valence[y] + 1);
      relax(hex_free.data(), nfree);
      auto after_move = [&]() { return worst_near(hex_free.data(), nfree, q1, q2); };
      // And only for a clear gain in worst quality: on the cost gain alone
      // gmsh_transformador's optimized minimum dropped (0.5426 -> 0.5389).
      auto ok_now = [&](double after) {
        if (chord && !(after >= before + kSwapGain)) return false;
        if (rescue_only) return after > 0.0 && after >= before + kSwapGain && after >= std::min(kRescueBelow, before + 0.2);
        if (gain > 0.0) return accept(before, after);
        if (gain == 0.0 && !at_boundary) return after > 0.0 && after >= before + kSwapGain;
        // At the boundary without a cost gain: only to lift the worst quad clearly (towards the 30-150 degree range).
        return after > 0.0 && after >= before + kSwapGain && after >= std::min(kRescueBelow, before + 0.2);
      };
      double after = after_move();
      if (!ok_now(after) && at_boundary && nfree > 0) {
        polish(hex_free.data(), nfree);
        after = after_move();
      }
      if (ok_now(after)) {
        t_.forget();
        return true;
      }
      t_.undo_to(mark);
    }
    return false;
  }
};

}  // namespace

CleanupStats topological_cleanup(WorkMesh& work, int passes, double mesh_min, const CleanupRules& rules,
                                 int threads) {
  if (work.quads.empty() || passes <= 0) return {};
  // Every move needs an irregular free node; without one (a structured
  // mesh) one counting pass is all it costs.
  if (!any_irregular_free_node(work, threads)) return {};
  Cleanup c(work, mesh_min, rules, threads);
  return c.run(passes);
}

}  // namespace quadsplit::detail
