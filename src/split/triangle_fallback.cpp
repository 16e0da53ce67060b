#include "split/triangle_fallback.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "geometry/convex_quad.hpp"
#include "geometry/predicates.hpp"
#include "geometry/wedge.hpp"
#include "split/channel_ring.hpp"
#include "split/direct_quadrangulation.hpp"
#include "split/free_node_placement.hpp"
#include "split/six_node.hpp"

namespace quadsplit::detail {
namespace {

// Ears flatter than this (twice their area over their longest side squared)
// are avoided: their collars and centroids round badly.
constexpr double kFlatEar = 1e-6;

struct Triangle {
  std::array<NodeId, 3> v;     // counter-clockwise
  std::array<int, 3> side;     // side k joins v[k], v[k+1]: -1 loop edge, else diagonal id
};

class EarClipper {
 public:
  EarClipper(const Walk& walk, const WorkMesh& work) : work_(work), node_(walk) {
    const int n = static_cast<int>(walk.size());
    nxt_.resize(n);
    prv_.resize(n);
    side_.assign(n, -1);
    for (int i = 0; i < n; ++i) {
      nxt_[i] = (i + 1) % n;
      prv_[i] = (i + n - 1) % n;
    }
    alive_ = n;
  }

  bool run(std::vector<Triangle>& tris, int& diagonals) {
    int cursor = 0;
    diagonals = 0;
    while (alive_ > 3) {
      const int ear = find_ear(cursor);
      if (ear < 0) return false;
      const int a = prv_[ear], c = nxt_[ear];
      tris.push_back({{node_[a], node_[ear], node_[c]}, {side_[a], side_[ear], diagonals}});
      side_[a] = diagonals++;
      nxt_[a] = c;
      prv_[c] = a;
      --alive_;
      cursor = a;
    }
    const int a = cursor, b = nxt_[a], c = nxt_[b];
    if (orient2d(pt(a), pt(b), pt(c)) <= 0) return false;
    tris.push_back({{node_[a], node_[b], node_[c]}, {side_[a], side_[b], side_[c]}});
    return true;
  }

 private:
  const Point& pt(int i) const { return work_.pts[node_[i]]; }

  // Smallest angle of triangle (a, b, c), as a sine-like measure.
  double shape(int a, int b, int c) const {
    const Point& p = pt(a);
    const Point& q = pt(b);
    const Point& r = pt(c);
    const double area2 = cross3(p, q, r);
    const double ab = std::hypot(q.x - p.x, q.y - p.y);
    const double bc = std::hypot(r.x - q.x, r.y - q.y);
    const double ca = std::hypot(p.x - r.x, p.y - r.y);
    const double longest = std::max({ab, bc, ca});
    return area2 / (longest * longest);
  }

  bool is_ear(int i) const {
    const int a = prv_[i], c = nxt_[i];
    if (node_[a] == node_[c] || orient2d(pt(a), pt(i), pt(c)) <= 0) return false;
    // The diagonal a-c must start into the polygon at both ends and cross nothing.
    if (!in_wedge(pt(prv_[a]), pt(a), pt(nxt_[a]), pt(c))) return false;
    if (!in_wedge(pt(prv_[c]), pt(c), pt(nxt_[c]), pt(a))) return false;
    const Point& p = pt(a);
    const Point& q = pt(c);
    int k = c;
    do {
      const int l = nxt_[k];
      if (k != a && l != a && k != c && l != c) {
        const NodeId u = node_[k], w = node_[l];
        const bool shares = u == node_[a] || u == node_[c] || w == node_[a] || w == node_[c];
        if (!shares && segments_intersect(p, q, pt(k), pt(l))) return false;
        if (shares) {
          // Touching at a shared node is fine unless the edge runs along the diagonal.
          const bool at_a = u == node_[a] || w == node_[a];
          const Point& s = at_a ? p : q;
          const Point& m = at_a ? q : p;
          const Point& o = (u == node_[a] || u == node_[c]) ? pt(l) : pt(k);
          const double dot = (m.x - s.x) * (o.x - s.x) + (m.y - s.y) * (o.y - s.y);
          if (orient2d(s, m, o) == 0 && dot > 0.0) return false;
          const NodeId other = (u == node_[a] || u == node_[c]) ? w : u;
          if (other != node_[a] && other != node_[c] && on_segment(work_.pts[other], p, q)) return false;
        }
      }
      k = l;
    } while (k != a);
    return true;
  }

  // The fattest ear (small loops) or the first ear that is not nearly flat
  // (large loops); a nearly flat ear only if there is nothing else.
  int find_ear(int cursor) const {
    int best = -1;
    double best_shape = -1.0;
    int i = cursor;
    const bool exhaustive = alive_ <= 64;
    for (int step = 0; step < alive_; ++step, i = nxt_[i]) {
      if (!is_ear(i)) continue;
      const double s = shape(prv_[i], i, nxt_[i]);
      if (!exhaustive && s > kFlatEar) return i;
      if (s > best_shape) {
        best_shape = s;
        best = i;
      }
    }
    return best;
  }

  const WorkMesh& work_;
  Walk node_;
  std::vector<int> nxt_, prv_, side_;
  int alive_ = 0;
};

Point lerp(const Point& a, const Point& b, double t) { return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t}; }

// What emit() requires of new quads: clear of slivers by work.clearance,
// strictly convex, or nothing (free_node_placement moves their new nodes later).
enum class QuadTest { clear, convex, none };

// Appends the quads if all pass `test`.
bool emit(WorkMesh& work, QuadTest test, std::initializer_list<Quad> quads) {
  for (const Quad& q : quads)
    if (test == QuadTest::clear ? !work.good_quad(q[0], q[1], q[2], q[3])
        : test == QuadTest::convex ? !strictly_convex(work.pts[q[0]], work.pts[q[1]], work.pts[q[2]], work.pts[q[3]])
                                   : false)
      return false;
  for (const Quad& q : quads) work.quads.push_back(q);
  return true;
}

NodeId add_free(WorkMesh& work, const Point& p, double h) { return work.add_node(p, h, false, 4); }

// Triangle with a midpoint on every side: three quads around the centroid.
bool centroid_split(WorkMesh& work, QuadTest test, const std::array<NodeId, 3>& v,
                    const std::array<NodeId, 3>& mid) {
  const Point& a = work.pts[v[0]];
  const Point& b = work.pts[v[1]];
  const Point& c = work.pts[v[2]];
  const double h = (work.spacing[v[0]] + work.spacing[v[1]] + work.spacing[v[2]]) / 3;
  const NodeId g = add_free(work, {(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3}, h);
  return emit(work, test, {Quad{v[0], mid[0], g, mid[2]}, Quad{mid[0], v[1], mid[1], g}, Quad{mid[1], v[2], mid[2], g}});
}

// Triangle a, b, c with a midpoint m on side c-a only: a collar of four
// trapezoids around an inner quad keeps a, b, c as they are.
bool collar_split(WorkMesh& work, QuadTest test, NodeId a, NodeId b, NodeId c, NodeId m) {
  const Point pa = work.pts[a], pb = work.pts[b], pc = work.pts[c], pm = work.pts[m];
  const Point g{(pa.x + pb.x + pc.x) / 3, (pa.y + pb.y + pc.y) / 3};
  const double h = (work.spacing[a] + work.spacing[b] + work.spacing[c]) / 6;
  for (double t : {0.5, 0.4, 0.6, 0.3, 0.7, 0.2}) {
    const std::size_t mark_nodes = work.size();
    const NodeId ia = add_free(work, lerp(g, pa, t), h);
    const NodeId ib = add_free(work, lerp(g, pb, t), h);
    const NodeId ic = add_free(work, lerp(g, pc, t), h);
    const NodeId im = add_free(work, lerp(g, pm, t + (1 - t) * 0.5), h);
    if (emit(work, test, {Quad{a, b, ib, ia}, Quad{b, c, ic, ib}, Quad{c, m, im, ic}, Quad{m, a, ia, im},
                    Quad{ia, ib, ic, im}}))
      return true;
    work.roll_back(mark_nodes, work.quads.size());
  }
  return false;
}

// Turns a triangulation into quads. Triangles are listed so that each
// diagonal first appears in the triangle that leads to a later one (ear
// order, or fan order).
bool triangles_to_quads(const std::vector<Triangle>& tris, int diagonals, WorkMesh& work, QuadTest test) {
  // Dual tree: each diagonal joins the two triangles that share it.
  std::vector<std::array<int, 2>> owners(diagonals, {-1, -1});
  for (int t = 0; t < static_cast<int>(tris.size()); ++t)
    for (int d : tris[t].side)
      if (d >= 0) owners[d][owners[d][0] < 0 ? 0 : 1] = t;
  // Parity: x[d] = 1 gives diagonal d one edge, 0 gives it two. Every
  // triangle needs (loop sides + sum of x over its diagonals) even. Solve
  // leaf-first from the tree rooted at the last triangle (ear order makes
  // every earlier triangle's diagonal to a later one its parent edge).
  std::vector<int> x(diagonals, 0);
  for (int t = 0; t + 1 < static_cast<int>(tris.size()); ++t) {
    int parity = 0, parent = -1;
    for (int d : tris[t].side) {
      if (d < 0) {
        parity ^= 1;
      } else if (owners[d][0] == t) {
        parent = d;  // created when t was clipped: leads to a later triangle
      } else {
        parity ^= x[d];
      }
    }
    if (parent < 0) return false;
    x[parent] = parity;
  }
  std::vector<NodeId> mid(diagonals, -1);
  for (const Triangle& tr : tris)
    for (int k = 0; k < 3; ++k) {
      const int d = tr.side[k];
      if (d < 0 || x[d] == 1 || mid[d] >= 0) continue;
      const NodeId p = tr.v[k], q = tr.v[(k + 1) % 3];
      mid[d] = add_free(work, lerp(work.pts[p], work.pts[q], 0.5), 0.5 * (work.spacing[p] + work.spacing[q]));
    }
  for (const Triangle& tr : tris) {
    int two = 0;
    std::array<NodeId, 3> m{-1, -1, -1};
    for (int k = 0; k < 3; ++k)
      if (tr.side[k] >= 0 && x[tr.side[k]] == 0) {
        m[k] = mid[tr.side[k]];
        ++two;
      }
    bool ok = false;
    if (two == 3) {
      ok = centroid_split(work, test, tr.v, m);
    } else if (two == 1) {
      const int k = m[0] >= 0 ? 0 : (m[1] >= 0 ? 1 : 2);  // side v[k]-v[k+1] has the midpoint
      // Rotate so the midpoint is on side c-a: a = v[k+1], b = v[k+2], c = v[k].
      ok = collar_split(work, test, tr.v[(k + 1) % 3], tr.v[(k + 2) % 3], tr.v[k], m[k]);
    }
    if (!ok) return false;
  }
  return true;
}

// A fan of triangles from occurrence v to every other node, if every such
// diagonal is valid (the walk is star-shaped from v): the usual rescue for
// slivers, whose ear-clipped triangulations contain flat triangles.
bool fan_from(const Walk& walk, const WorkMesh& work, int v, std::vector<Triangle>& tris, int& diagonals) {
  const int n = static_cast<int>(walk.size());
  auto at = [&](int i) -> const Point& { return work.pts[walk[((i % n) + n) % n]]; };
  tris.clear();
  diagonals = 0;
  for (int k = 2; k <= n - 2; ++k) {
    const int j = (v + k) % n;
    if (walk[j] == walk[v]) return false;
    if (!in_wedge(at(v - 1), at(v), at(v + 1), at(j)) || !in_wedge(at(j - 1), at(j), at(j + 1), at(v))) return false;
    for (int e = 0; e < n; ++e) {
      const int f = (e + 1) % n;
      if (e == v || f == v || e == j || f == j) continue;
      const NodeId a = walk[e], b = walk[f];
      if (a == walk[v] || a == walk[j] || b == walk[v] || b == walk[j]) continue;
      if (segments_intersect(at(v), at(j), work.pts[a], work.pts[b])) return false;
    }
  }
  for (int k = 1; k <= n - 2; ++k) {
    const int a = (v + k) % n, b = (v + k + 1) % n;
    if (orient2d(at(v), at(a), at(b)) <= 0) return false;
    const int first = k == 1 ? -1 : diagonals - 1;   // diagonal v-a (or the loop edge v, v+1)
    const int last = k == n - 2 ? -1 : diagonals;     // diagonal b-v (or the loop edge v-1, v)
    tris.push_back({{walk[v], walk[a], walk[b]}, {first, -1, last}});
    if (last >= 0) ++diagonals;
  }
  return true;
}

// The triangulation of the walk (diagonals between its occurrences) whose
// flattest triangle is as fat as possible, by dynamic programming over the
// sub-chains i..j (O(n^3)). Greedy ear clipping can be left with a last
// triangle flatter than rounding can split (nodes of two nearly collinear
// hole sides across a tiny gap); this finds a better one whenever there is.
// Triangles come leaves first, as triangles_to_quads needs.
class FattestTriangulation {
 public:
  /// With `in_ulps`, a triangle whose smallest altitude is under kMinUlps
  /// ulps (of its largest coordinate) counts as worse than any other, so
  /// that the triangulation avoids triangles too flat for a node to fit in
  /// (relative flatness alone does not see them at large coordinates).
  FattestTriangulation(const Walk& walk, const WorkMesh& work, bool in_ulps = false)
      : walk_(walk), work_(work), n_(static_cast<int>(walk.size())), in_ulps_(in_ulps) {}

  bool run(std::vector<Triangle>& tris, int& diagonals) {
    tris.clear();
    diagonals = 0;
    const int n = n_;
    std::vector<char> ok(static_cast<std::size_t>(n * n), 0);
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) ok[i * n + j] = (j == i + 1 || (i == 0 && j == n - 1)) ? 1 : valid_diagonal(i, j);
    // "No triangulation" (the plain measure also treats values <= 0 so).
    const double none = in_ulps_ ? -INFINITY : -1.0;
    best_.assign(static_cast<std::size_t>(n * n), none);
    apex_.assign(static_cast<std::size_t>(n * n), -1);
    for (int len = 2; len < n; ++len)
      for (int i = 0; i + len < n; ++i) {
        const int j = i + len;
        if (!ok[i * n + j]) continue;
        for (int k = i + 1; k < j; ++k) {
          if (!ok[i * n + k] || !ok[k * n + j]) continue;
          const double left = k == i + 1 ? 1.0 : best_[i * n + k], right = k + 1 == j ? 1.0 : best_[k * n + j];
          const bool missing = in_ulps_ ? (left == none || right == none) : (left < 0.0 || right < 0.0);
          if (missing || orient2d(at(i), at(k), at(j)) <= 0) continue;
          const double value = std::min({left, right, shape(i, k, j)});
          if (value > best_[i * n + j]) {
            best_[i * n + j] = value;
            apex_[i * n + j] = k;
          }
        }
      }
    if (apex_[n - 1] < 0) return false;
    emit(0, n - 1, true, tris, diagonals);
    return true;
  }

 private:
  const Point& at(int i) const { return work_.pts[walk_[((i % n_) + n_) % n_]]; }

  double shape(int a, int b, int c) const {
    const Point &p = at(a), &q = at(b), &r = at(c);
    const double longest = std::max({std::hypot(q.x - p.x, q.y - p.y), std::hypot(r.x - q.x, r.y - q.y),
                                     std::hypot(p.x - r.x, p.y - r.y)});
    const double flat = cross3(p, q, r) / (longest * longest);
    if (!in_ulps_) return flat;
    const double big = std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(q.x), std::fabs(q.y), std::fabs(r.x),
                                 std::fabs(r.y), std::numeric_limits<double>::min()});
    const double altitude = cross3(p, q, r) / longest / (std::nextafter(big, INFINITY) - big);
    return altitude < kMinUlps ? altitude / kMinUlps - 1.0 : flat;
  }

  static constexpr double kMinUlps = 16.0;

  bool valid_diagonal(int i, int j) const { return walk_diagonal_valid(walk_, work_, i, j); }

  // Emits the triangles of chain i..j; returns the id of diagonal i-j (-1 for a loop edge).
  int emit(int i, int j, bool root, std::vector<Triangle>& tris, int& diagonals) const {
    if (j == i + 1) return -1;
    const int k = apex_[i * n_ + j];
    const int left = emit(i, k, false, tris, diagonals);
    const int right = emit(k, j, false, tris, diagonals);
    const int self = root ? -1 : diagonals++;
    tris.push_back({{walk_[i], walk_[k], walk_[j]}, {left, right, self}});
    return self;
  }

  const Walk& walk_;
  const WorkMesh& work_;
  int n_;
  bool in_ulps_;
  std::vector<double> best_;
  std::vector<int> apex_;
};

// The best 6-node pattern (six_node.hpp) with no clearance required.
bool six_node_patch(const Walk& walk, WorkMesh& work) {
  std::array<Point, 6> p;
  for (int i = 0; i < 6; ++i) p[i] = work.pts[walk[i]];
  const std::optional<SixNodePatch> patch = resolve_six_node_loop(p, 0.0);
  if (!patch) return false;
  std::array<NodeId, 12> local{};
  for (int i = 0; i < 6; ++i) local[i] = walk[i];
  double h = 0;
  for (NodeId v : walk) h += work.spacing[v] / 6;
  int k = 6;
  for (const Point& q : patch->new_points) local[k++] = add_free(work, q, h);
  for (const auto& q : patch->quads) work.quads.push_back({local[q[0]], local[q[1]], local[q[2]], local[q[3]]});
  return true;
}

// Sub-loops the diagonal cuts may try per loop, and the largest loop they
// cut, so that a loop nothing fits in fails in well under a second.
constexpr int kCutAttempts = 1500;
constexpr std::size_t kMaxCutLoop = 40;
constexpr int kCutLevels = 3;  // cuts of cuts of cuts

// Sub-loops (node sequences) quadrangulate_walk found nothing for, with the
// most cut levels it had then. With fewer or as many levels the same loop
// fails again (its options are a subset), so it is not done again: the cuts
// meet the same sub-loops from many diagonals (touching_holes 1316, a 38-node
// channel no cut fits, spent a third of its time there). Only failures are
// skipped, so every cut search that succeeded takes the same path.
using FailedWalks = std::map<Walk, int>;

bool quadrangulate_walk(const Walk& walk, WorkMesh& work, int cuts_left, int& attempts, FailedWalks& failed) {
  if (walk.size() < 4 || walk.size() % 2 != 0) return false;
  if (const auto it = failed.find(walk); it != failed.end() && it->second >= cuts_left) return false;
  ++fallback_effort();
  const std::size_t nodes = work.size(), quads = work.quads.size();
  std::vector<Triangle> tris;
  int diagonals = 0;
  // First with quads clear of slivers, then (valid but tight) without.
  for (const bool need_clearance : {true, false}) {
    tris.clear();  // the first pass's ear triangles must not leak into the second
    if (EarClipper(walk, work).run(tris, diagonals) && triangles_to_quads(tris, diagonals, work, need_clearance ? QuadTest::clear : QuadTest::convex))
      return true;
    work.roll_back(nodes, quads);
    if (walk.size() > 64) continue;
    for (int v = 0; v < static_cast<int>(walk.size()); ++v) {
      if (fan_from(walk, work, v, tris, diagonals) && triangles_to_quads(tris, diagonals, work, need_clearance ? QuadTest::clear : QuadTest::convex))
        return true;
      work.roll_back(nodes, quads);
    }
  }
  // Last resort for small loops: the triangulation with the fattest flattest triangle.
  if (walk.size() <= 64)
    for (const bool need_clearance : {true, false}) {
      if (FattestTriangulation(walk, work).run(tris, diagonals) && triangles_to_quads(tris, diagonals, work, need_clearance ? QuadTest::clear : QuadTest::convex))
        return true;
      work.roll_back(nodes, quads);
    }
  // Then the 6-node patterns without the sliver clearance (the split stage
  // tried them with it), and quads from the loop's own nodes.
  if (walk.size() == 6 && six_node_patch(walk, work)) return true;
  if (quadrangulate_directly(walk, work)) return true;
  // Then a bare diagonal (no new node on it) into two loops that can be done.
  if (cuts_left > 0 && walk.size() <= kMaxCutLoop) {
    const int n = static_cast<int>(walk.size());
    Walk left, right;
    for (int i = 0; i < n; ++i)
      for (int j = i + 3; j < n; j += 2) {
        if (i == 0 && j == n - 1) continue;
        if (!walk_diagonal_valid(walk, work, i, j)) continue;
        left.assign(walk.begin() + i, walk.begin() + j + 1);
        right.assign(walk.begin() + j, walk.end());
        right.insert(right.end(), walk.begin(), walk.begin() + i + 1);
        if (--attempts < 0) return false;
        if (quadrangulate_walk(left, work, cuts_left - 1, attempts, failed) &&
            quadrangulate_walk(right, work, cuts_left - 1, attempts, failed))
          return true;
        work.roll_back(nodes, quads);
      }
  }
  if (attempts >= 0) {  // a failure for want of attempts says nothing about the loop
    int& levels = failed.try_emplace(walk, cuts_left).first->second;
    levels = std::max(levels, cuts_left);
  }
  return false;
}

// The last resort: a triangulation turned into quads as above, but with the
// new nodes (diagonal midpoints, centroids, collars) placed by
// free_node_placement where the exact and rounded corner tests hold, instead
// of by formula. For loops so thin that the formula's points round to
// folded quads (channels ~100 ulps high between nearly touching holes).
bool quadrangulate_with_free_nodes(const Walk& walk, WorkMesh& work) {
  if (walk.size() < 4 || walk.size() % 2 != 0) return false;
  const std::size_t nodes = work.size(), quads = work.quads.size();
  const int n = static_cast<int>(walk.size());
  std::vector<Triangle> tris;
  int diagonals = 0;
  // With a positive rounded shoelace area for every quad first, then (for
  // quads too small for it at their coordinates' magnitude) without. An
  // attempt whose first placement never had all corners holding fails the
  // second time the same way (the moves do not depend on the shoelace
  // test), so only the others are placed again (touching_holes 1316).
  std::vector<char> corners_held;
  for (const bool shoelace : {true, false}) {
    std::size_t index = 0;
    auto attempt = [&](bool built) {
      const std::size_t k = index++;
      if (shoelace) corners_held.push_back(0);
      bool held = false;
      if (built && (shoelace || corners_held[k]) && triangles_to_quads(tris, diagonals, work, QuadTest::none) &&
          (++fallback_effort(), place_free_nodes(work, nodes, quads, shoelace, &held)))
        return true;
      if (shoelace) corners_held[k] = held;
      work.roll_back(nodes, quads);
      return false;
    };
    if (n <= 64 && attempt(FattestTriangulation(walk, work, true).run(tris, diagonals))) return true;
    if (n <= 64 && attempt(FattestTriangulation(walk, work).run(tris, diagonals))) return true;
    tris.clear();
    if (attempt(EarClipper(walk, work).run(tris, diagonals))) return true;
    if (n <= 64)
      for (int v = 0; v < n; ++v)
        if (attempt(fan_from(walk, work, v, tris, diagonals))) return true;
  }
  return false;
}

// A spike narrower than rounding can split (tip T between A and B, nodes
// ~1 ulp apart): only one quad can hold T, and its fourth corner X must lie
// in the spike's cone beyond the base A-B, where the cone is wider than an
// ulp. Emits quad B, T, A, X for the first such double X inside the walk
// (on the spike's axis, a fraction of the way from the base to the nearest
// other walk edge, nudged by up to 4 ulps), and quadrangulates the walk with X in T's place (X is then a
// reflex corner, not a spike). False (nothing appended) if none works.
bool cut_off_spike(const Walk& walk, WorkMesh& work, int depth) {
  const int n = static_cast<int>(walk.size());
  if (depth > 2 || n < 4 || n > 64) return false;
  auto at = [&](int i) -> const Point& { return work.pts[walk[((i % n) + n) % n]]; };
  for (int i = 0; i < n; ++i) {
    const Point &b = at(i - 1), &t = at(i), &a = at(i + 1);
    if (orient2d(b, t, a) <= 0) continue;
    const double ax = a.x - t.x, ay = a.y - t.y, bx = b.x - t.x, by = b.y - t.y;
    const double la = std::hypot(ax, ay), lb = std::hypot(bx, by);
    if (!(la > 0.0) || !(lb > 0.0) || std::fabs(ax * by - ay * bx) / (la * lb) > 1e-9) continue;  // not a spike
    const double ux = ax / la + bx / lb, uy = ay / la + by / lb, lu = std::hypot(ux, uy);
    // How far the walk goes on beyond the base: the nearest walk edge not at A, T or B.
    double room = la;
    for (int e = 0; e < n; ++e)
      if (e != i && (e + 1) % n != i && e != (i + 1) % n && (e + 1) % n != (i + n - 1) % n)
        room = std::min(room, distance_to_segment(a, at(e), at(e + 1)));
    for (const double beyond : {0.5, 0.25, 0.75, 0.1, 0.9}) {
      const double reach = 0.5 * (la + lb) + beyond * room;
      const Point centre{t.x + ux / lu * reach, t.y + uy / lu * reach};
      for (int k = 0; k < 81; ++k) {
        Point x = centre;
        for (int s = 0; s < std::abs(k % 9 - 4); ++s) x.x = std::nextafter(x.x, k % 9 < 4 ? -INFINITY : INFINITY);
        for (int s = 0; s < std::abs(k / 9 - 4); ++s) x.y = std::nextafter(x.y, k / 9 < 4 ? -INFINITY : INFINITY);
        if (orient2d(t, a, x) <= 0 || orient2d(a, x, b) <= 0 || orient2d(x, b, t) <= 0) continue;
        // X strictly inside the walk: A-X and X-B cross no walk edge and start into the region.
        if (!in_wedge(at(i), a, at(i + 2), x) || !in_wedge(at(i - 2), b, at(i), x)) continue;
        bool clear = true;
        for (int e = 0; e < n && clear; ++e) {
          const Point &p = at(e), &q = at(e + 1);
          const NodeId u = walk[e], w = walk[(e + 1) % n];
          if (u != walk[(i + 1) % n] && w != walk[(i + 1) % n] && segments_intersect(a, x, p, q)) clear = false;
          if (u != walk[(i + n - 1) % n] && w != walk[(i + n - 1) % n] && segments_intersect(b, x, p, q)) clear = false;
        }
        if (!clear) continue;
        const std::size_t nodes = work.size(), quads = work.quads.size();
        const NodeId xi = add_free(work, x, work.spacing[walk[i]]);
        work.quads.push_back({walk[(i + n - 1) % n], walk[i], walk[(i + 1) % n], xi});
        Walk rest = walk;
        rest[i] = xi;
        int attempts = kCutAttempts;
        FailedWalks failed;
        if (quadrangulate_walk(rest, work, kCutLevels, attempts, failed) || quadrangulate_with_free_nodes(rest, work) ||
            cut_off_spike(rest, work, depth + 1))
          return true;
        work.roll_back(nodes, quads);
        break;  // the next reach
      }
    }
  }
  return false;
}

}  // namespace

std::size_t& fallback_effort() {
  thread_local std::size_t effort = 0;
  return effort;
}

bool quadrangulate_by_triangles(const Walk& walk, WorkMesh& work) {
  int attempts = kCutAttempts;
  FailedWalks failed;
  bool ok = quadrangulate_walk(walk, work, kCutLevels, attempts, failed);
  if (!ok) ok = quadrangulate_with_free_nodes(walk, work);
  if (!ok) ok = cut_off_spike(walk, work, 0);
  if (!ok) ok = quadrangulate_by_ring(walk, work);
  return ok;
}

}  // namespace quadsplit::detail
