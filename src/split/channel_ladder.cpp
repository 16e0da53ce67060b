#include "split/channel_ladder.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <utility>
#include <vector>

#include "check/float_judge.hpp"
#include "geometry/convex_quad.hpp"

namespace quadsplit::detail {
namespace {

constexpr std::size_t kMinNodes = 8, kMaxNodes = 48;
// Where a free node sits: on a segment from a point of B (t = 0) to a point
// of A (t = 1), either its rung segment (a node of each wall) or the segment
// across the channel at one of its rung nodes (that node and the point of the
// other wall facing it). Positions for a node with rungs to both walls, for
// an apex bulging toward B and for one bulging toward A; a channel only 3
// ulps wide still has two distinct rows (1/3, 2/3).
constexpr std::array<double, 3> kBoth = {0.5, 1.0 / 3.0, 2.0 / 3.0};
constexpr std::array<double, 2> kTowardB = {0.25, 1.0 / 3.0};
constexpr std::array<double, 2> kTowardA = {0.75, 2.0 / 3.0};
constexpr std::size_t kBothCount = kBoth.size() + 2;  // rung segment x 3, across at b, across at a
// Face tests per call (a loop that is no channel fails within this).
constexpr std::size_t kBudget = 400000;

// A face corner: a walk node (>= 0) or free node m of the row (-1 - m).
using Ref = std::int32_t;
using Face = std::array<Ref, 4>;

Point lerp(const Point& from, const Point& to, double t) {
  return {from.x + (to.x - from.x) * t, from.y + (to.y - from.y) * t};
}

class Ladder {
 public:
  Ladder(const WorkMesh& work, std::vector<NodeId> a, std::vector<NodeId> b, bool start_on_a, bool end_on_a,
         bool want_float, std::size_t& budget)
      : work_(work), a_(std::move(a)), b_(std::move(b)), na_(static_cast<int>(a_.size()) - 1),
        nb_(static_cast<int>(b_.size()) - 1), start_on_a_(start_on_a), end_on_a_(end_on_a), want_float_(want_float),
        budget_(budget), failed_(static_cast<std::size_t>((na_ + 1) * (nb_ + 1)) * kBothCount, 0) {
    const Point &s0 = work.pts[a_.front()], &s1 = work.pts[b_.front()];
    const Point &e0 = work.pts[a_.back()], &e1 = work.pts[b_.back()];
    origin_ = {(s0.x + s1.x) / 2, (s0.y + s1.y) / 2};
    dir_ = {(e0.x + e1.x) / 2 - origin_.x, (e0.y + e1.y) / 2 - origin_.y};
  }

  bool run() {
    if (start_on_a_ ? (na_ < 1 || nb_ < 2) : (na_ < 2 || nb_ < 1)) return false;
    return start_on_a_ ? start_a() : start_b();
  }

  std::vector<Point> row;
  std::vector<Face> faces;

 private:
  Point at(Ref r) const { return r >= 0 ? work_.pts[static_cast<std::size_t>(r)] : row[static_cast<std::size_t>(-1 - r)]; }
  Point pa(int i) const { return work_.pts[a_[static_cast<std::size_t>(i)]]; }
  Point pb(int j) const { return work_.pts[b_[static_cast<std::size_t>(j)]]; }
  Ref ra(int i) const { return a_[static_cast<std::size_t>(i)]; }
  Ref rb(int j) const { return b_[static_cast<std::size_t>(j)]; }
  double along(const Point& p) const { return (p.x - origin_.x) * dir_.x + (p.y - origin_.y) * dir_.y; }
  // The point of `chain` at p's position along the channel (its nearest end
  // node where the chain does not reach that far).
  Point facing(const std::vector<NodeId>& chain, const Point& p) const {
    const double s = along(p);
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
      const Point &u = work_.pts[chain[k]], &w = work_.pts[chain[k + 1]];
      const double su = along(u), sw = along(w);
      if ((su <= s && s <= sw) || (sw <= s && s <= su)) return su == sw ? u : lerp(u, w, (s - su) / (sw - su));
    }
    const Point &f = work_.pts[chain.front()], &l = work_.pts[chain.back()];
    return std::fabs(along(f) - s) <= std::fabs(along(l) - s) ? f : l;
  }
  // Candidate v of a node with rungs to a_i and b_j.
  Point both(int i, int j, std::size_t v) const {
    if (v < kBoth.size()) return lerp(pb(j), pa(i), kBoth[v]);
    if (v == kBoth.size()) return lerp(pb(j), facing(a_, pb(j)), 0.5);
    return lerp(facing(b_, pa(i)), pa(i), 0.5);
  }
  // Candidate w (0..3) of an apex toward A with a rung to a_i, in a fan at b_j.
  Point toward_a(int i, int j, std::size_t w) const {
    return w < 2 ? lerp(pb(j), pa(i), kTowardA[w]) : lerp(facing(b_, pa(i)), pa(i), kTowardA[w - 2]);
  }
  // Candidate w (0..3) of an apex toward B with a rung to b_j, in a fan at a_i.
  Point toward_b(int i, int j, std::size_t w) const {
    return w < 2 ? lerp(pb(j), pa(i), kTowardB[w]) : lerp(pb(j), facing(a_, pb(j)), kTowardB[w - 2]);
  }

  bool face_ok(const Face& f) {
    if (budget_ == 0) return false;
    --budget_;
    const std::array<Point, 4> p = {at(f[0]), at(f[1]), at(f[2]), at(f[3])};
    return strictly_convex(p[0], p[1], p[2], p[3]) && (!want_float_ || float_quad_ok(p));
  }
  Ref add(const Point& p) {
    row.push_back(p);
    return -static_cast<Ref>(row.size());
  }
  // Adds the faces if all are good; else leaves row and faces as they were
  // before the caller's add() calls (`mark` nodes).
  bool try_faces(std::initializer_list<Face> fs, std::size_t mark) {
    for (const Face& f : fs) {
      if (!face_ok(f)) {
        row.resize(mark);
        return false;
      }
    }
    faces.insert(faces.end(), fs.begin(), fs.end());
    return true;
  }
  void undo(std::size_t rows, std::size_t nfaces) {
    row.resize(rows);
    faces.resize(nfaces);
  }

  // M_0 = a_0: an apex toward B with a rung to b_1, then a node at (1, 2).
  bool start_a() {
    for (const int anchor : {1, 0})
      for (std::size_t w = 0; w < 4; ++w)
        for (std::size_t v = 0; v < kBothCount; ++v) {
          if (anchor == 0 && w >= 2) continue;  // the same points as anchor 1
          const std::size_t mark = row.size(), nf = faces.size();
          const Ref l = add(toward_b(anchor, 1, w));
          const Ref n = add(both(1, 2, v));
          if (!try_faces({Face{rb(1), rb(0), ra(0), l}, Face{rb(2), rb(1), l, n}, Face{ra(0), ra(1), n, l}}, mark))
            continue;
          if (from(1, 2, v, n)) return true;
          undo(mark, nf);
        }
    return false;
  }
  // M_0 = b_0: an apex toward A with a rung to a_1, then a node at (2, 1).
  bool start_b() {
    for (const int anchor : {1, 0})
      for (std::size_t w = 0; w < 4; ++w)
        for (std::size_t v = 0; v < kBothCount; ++v) {
          if (anchor == 0 && w >= 2) continue;
          const std::size_t mark = row.size(), nf = faces.size();
          const Ref h = add(toward_a(1, anchor, w));
          const Ref n = add(both(2, 1, v));
          if (!try_faces({Face{ra(0), ra(1), h, rb(0)}, Face{ra(1), ra(2), n, h}, Face{rb(1), rb(0), h, n}}, mark))
            continue;
          if (from(2, 1, v, n)) return true;
          undo(mark, nf);
        }
    return false;
  }
  bool finish(int i, int j, Ref d) {
    if (!end_on_a_ && i == na_ - 2 && j == nb_ - 1) {  // M_L = b_nB
      for (const int anchor : {nb_ - 1, nb_})
        for (std::size_t w = 0; w < 4; ++w) {
          if (anchor == nb_ && w >= 2) continue;
          const std::size_t mark = row.size();
          const Ref h = add(toward_a(na_ - 1, anchor, w));
          if (try_faces({Face{ra(na_ - 2), ra(na_ - 1), h, d}, Face{ra(na_ - 1), ra(na_), rb(nb_), h},
                         Face{rb(nb_), rb(nb_ - 1), d, h}},
                        mark))
            return true;
        }
    }
    if (end_on_a_ && i == na_ - 1 && j == nb_ - 2) {  // M_L = a_nA
      for (const int anchor : {na_ - 1, na_})
        for (std::size_t w = 0; w < 4; ++w) {
          if (anchor == na_ && w >= 2) continue;
          const std::size_t mark = row.size();
          const Ref l = add(toward_b(anchor, nb_ - 1, w));
          if (try_faces({Face{rb(nb_ - 1), rb(nb_ - 2), d, l}, Face{rb(nb_), rb(nb_ - 1), l, ra(na_)},
                         Face{ra(na_ - 1), ra(na_), l, d}},
                        mark))
            return true;
        }
    }
    return false;
  }

  // From the free node d (at position v of its segment b_j - a_i, rungs to both).
  bool from(int i, int j, std::size_t v, Ref d) {
    if (finish(i, j, d)) return true;
    const std::size_t key = (static_cast<std::size_t>(i) * static_cast<std::size_t>(nb_ + 1) + static_cast<std::size_t>(j)) *
                                kBothCount + v;
    if (failed_[key] || budget_ == 0) return false;
    // Steps (di, dj): both walls advance, A by two (a fan on B), B by two (a
    // fan on A); the one that keeps the rungs most across the channel first.
    std::array<std::pair<double, int>, 3> steps{};
    const std::array<std::pair<int, int>, 3> delta = {std::pair{1, 1}, std::pair{2, 0}, std::pair{0, 2}};
    for (int s = 0; s < 3; ++s) {
      const int i2 = i + delta[static_cast<std::size_t>(s)].first, j2 = j + delta[static_cast<std::size_t>(s)].second;
      const bool inside = i2 <= na_ - 1 && j2 <= nb_ - 1;
      steps[static_cast<std::size_t>(s)] = {inside ? std::fabs(along(pa(i2)) - along(pb(j2))) : INFINITY, s};
    }
    std::stable_sort(steps.begin(), steps.end());
    for (const auto& [score, s] : steps) {
      if (!std::isfinite(score)) break;
      const int i2 = i + delta[static_cast<std::size_t>(s)].first, j2 = j + delta[static_cast<std::size_t>(s)].second;
      for (std::size_t v2 = 0; v2 < kBothCount; ++v2) {
        for (std::size_t w = 0; w < (s == 0 ? 1 : 4); ++w) {
          const std::size_t mark = row.size(), nf = faces.size();
          bool ok = false;
          Ref n = 0;
          if (s == 0) {
            n = add(both(i2, j2, v2));
            ok = try_faces({Face{ra(i), ra(i2), n, d}, Face{rb(j2), rb(j), d, n}}, mark);
          } else if (s == 1) {  // apex toward A with a rung to a_{i+1}, fan at b_j
            const Ref h = add(toward_a(i + 1, j, w));
            n = add(both(i2, j2, v2));
            ok = try_faces({Face{ra(i), ra(i + 1), h, d}, Face{ra(i + 1), ra(i2), n, h}, Face{rb(j), d, h, n}}, mark);
          } else {  // apex toward B with a rung to b_{j+1}, fan at a_i
            const Ref l = add(toward_b(i, j + 1, w));
            n = add(both(i2, j2, v2));
            ok = try_faces({Face{rb(j + 1), rb(j), d, l}, Face{rb(j2), rb(j + 1), l, n}, Face{ra(i), n, l, d}}, mark);
          }
          if (!ok) continue;
          if (from(i2, j2, v2, n)) return true;
          undo(mark, nf);
        }
      }
    }
    failed_[key] = 1;
    return false;
  }

  const WorkMesh& work_;
  std::vector<NodeId> a_, b_;
  int na_, nb_;
  bool start_on_a_, end_on_a_, want_float_;
  std::size_t& budget_;
  std::vector<std::uint8_t> failed_;
  Point origin_{}, dir_{};
};

// Appends the ladder's nodes and quads to `work`.
void append(const Ladder& ladder, const Walk& walk, WorkMesh& work) {
  const std::size_t n = walk.size();
  double h = 0;
  for (const NodeId v : walk) h += work.spacing[v] / static_cast<double>(n);
  std::vector<NodeId> ids;
  ids.reserve(ladder.row.size());
  for (const Point& q : ladder.row) ids.push_back(work.add_node(q, h, false, 4));
  std::vector<std::uint64_t> walk_edges, edges;
  for (std::size_t k = 0; k < n; ++k) walk_edges.push_back(WorkMesh::edge_key(walk[k], walk[(k + 1) % n]));
  std::sort(walk_edges.begin(), walk_edges.end());
  for (const Face& f : ladder.faces) {
    Quad quad{};
    for (std::size_t c = 0; c < 4; ++c) quad[c] = f[c] >= 0 ? f[c] : ids[static_cast<std::size_t>(-1 - f[c])];
    work.quads.push_back(quad);
    for (std::size_t c = 0; c < 4; ++c) edges.push_back(WorkMesh::edge_key(quad[c], quad[(c + 1) % 4]));
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  for (const std::uint64_t e : edges) {  // the new edges (each in two faces)
    if (std::binary_search(walk_edges.begin(), walk_edges.end(), e)) continue;
    ++work.valence[static_cast<std::size_t>(e >> 32)];
    ++work.valence[static_cast<std::size_t>(e & 0xffffffffu)];
  }
}

// The first ladder found over every split of the walk into two chains.
bool find_ladder(const Walk& walk, WorkMesh& work, bool want_float) {
  const std::size_t n = walk.size();
  std::size_t budget = kBudget;
  for (std::size_t p = 0; p < n; ++p) {
    for (std::size_t na = 2; na + 3 <= n; ++na) {  // A: walk[p .. p + na], B: the rest, against the walk
      std::vector<NodeId> a, b;
      for (std::size_t k = 0; k <= na; ++k) a.push_back(walk[(p + k) % n]);
      for (std::size_t k = 0; k + na + 2 <= n; ++k) b.push_back(walk[(p + n - 1 - k) % n]);
      for (const bool start_on_a : {false, true}) {
        for (const bool end_on_a : {false, true}) {
          Ladder ladder(work, a, b, start_on_a, end_on_a, want_float, budget);
          if (ladder.run()) {
            append(ladder, walk, work);
            return true;
          }
          if (budget == 0) return false;
        }
      }
    }
  }
  return false;
}

}  // namespace

bool channel_ladder(const Walk& walk, WorkMesh& work) {
  const std::size_t n = walk.size();
  if (n < kMinNodes || n > kMaxNodes || n % 2 != 0) return false;
  return find_ladder(walk, work, true) || find_ladder(walk, work, false);
}

}  // namespace quadsplit::detail
