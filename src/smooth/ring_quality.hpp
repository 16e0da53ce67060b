#pragma once
// Scaled Jacobian of the quads around one node at a trial position, with the
// validity tests of the mesh (strictly convex, clear of slivers) folded in.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/work_mesh.hpp"
#include "geometry/convex_quad.hpp"
#include "smooth/node_rings.hpp"
#include "smooth/parallel_ranges.hpp"

namespace quadsplit::detail {

/// Scaled Jacobian of quad (p, a, o, b), counter-clockwise: the smallest
/// corner sine. Returns -1 if the quad is not strictly convex (exact test
/// when the rounded value is near 0) or closer to a sliver than
/// `clearance` (exact distances only when the cheap bound, shortest edge x
/// smallest sine, cannot decide).
inline double checked_quad_quality(const Point& p, const Point& a, const Point& o, const Point& b, double clearance,
                                   double* moving = nullptr) {
  const double e0x = a.x - p.x, e0y = a.y - p.y;  // p -> a
  const double e1x = o.x - a.x, e1y = o.y - a.y;  // a -> o
  const double e2x = b.x - o.x, e2y = b.y - o.y;  // o -> b
  const double e3x = p.x - b.x, e3y = p.y - b.y;  // b -> p
  const double l0 = std::sqrt(e0x * e0x + e0y * e0y), l1 = std::sqrt(e1x * e1x + e1y * e1y);
  const double l2 = std::sqrt(e2x * e2x + e2y * e2y), l3 = std::sqrt(e3x * e3x + e3y * e3y);
  // Corner sine = cross(incoming, outgoing) / lengths for a counter-clockwise quad.
  const double cp = (e3x * e0y - e3y * e0x) / (l3 * l0);
  const double ca = (e0x * e1y - e0y * e1x) / (l0 * l1);
  const double co = (e1x * e2y - e1y * e2x) / (l1 * l2);
  const double cb = (e2x * e3y - e2y * e3x) / (l2 * l3);
  const double pab = std::min(cp, std::min(ca, cb));
  const double sj = std::min(pab, co);
  if (!(sj > 1e-10) && !strictly_convex(p, a, o, b)) return -1.0;
  if (!(sj > 0.0)) return -1.0;
  const double shortest = std::min(std::min(l0, l1), std::min(l2, l3));
  if (!(0.99 * shortest * sj > clearance) && !(quad_clearance(p, a, o, b) > clearance)) return -1.0;
  if (moving) *moving = pab;  // the corners that move with p (o's does not)
  return sj;
}

/// Per-quad scaled Jacobian of every quad (the smoothers' cache), -1 for a
/// quad that is not valid. threads > 1 (0: every core) fills large caches
/// in that many ranges (each value is computed alone: the same for any count).
inline std::vector<double> quad_qualities(const WorkMesh& work, int threads = 1) {
  std::vector<double> sj(work.quads.size());
  parallel_ranges(work.quads.size(), threads, 50000, [&](std::size_t b, std::size_t e, std::size_t) {
    for (std::size_t k = b; k < e; ++k) {
      const Quad& q = work.quads[k];
      sj[k] = checked_quad_quality(work.pts[q[0]], work.pts[q[1]], work.pts[q[2]], work.pts[q[3]], work.clearance);
    }
  });
  return sj;
}

/// Worst scaled Jacobian of v's quads with v at p; writes each quad's value
/// to out[0 .. ring size). Returns -1 as soon as one quad is invalid.
/// With `at_least`, it may stop at the first quad below that and return its
/// value (< at_least, out[] then incomplete): a guard that only accepts
/// at_least or more decides the same.
inline double ring_quality(const WorkMesh& work, const NodeRings& rings, NodeId v, const Point& p, double* out,
                           double at_least = -INFINITY) {
  const std::int32_t b = rings.begin(v), e = rings.end(v);
  double worst = 2.0;
  for (std::int32_t i = b; i < e; ++i) {
    const NodeId next = rings.slots[i + 1 < e ? i + 1 : b].nbr;
    const double q = checked_quad_quality(p, work.pts[rings.slots[i].nbr], work.pts[rings.slots[i].opp], work.pts[next],
                                          work.clearance);
    if (q < 0.0) return -1.0;
    if (q < at_least) return q;
    out[i - b] = q;
    worst = std::min(worst, q);
  }
  return worst;
}

/// As ring_quality, but returns the worst corner sine over the corners that
/// move with v (at v and at its edge neighbours; the corner opposite v in
/// each quad keeps its angle). Maximising this instead of the quads' worst
/// value is not stalled by a quad whose worst corner v cannot change (a
/// sharp boundary corner across the quad), and it never lowers the ring's
/// worst quad: that is the smaller of this value and the fixed corners.
/// With `at_most`, it may stop early, at the first quad whose moving corners
/// are no better than that, and return a value <= at_most (out[] then
/// incomplete): a search that only takes a position better than at_most
/// decides the same.
inline double ring_moving_quality(const WorkMesh& work, const NodeRings& rings, NodeId v, const Point& p, double* out,
                                  double at_most = -INFINITY) {
  const std::int32_t b = rings.begin(v), e = rings.end(v);
  double worst = 2.0;
  for (std::int32_t i = b; i < e; ++i) {
    const NodeId next = rings.slots[i + 1 < e ? i + 1 : b].nbr;
    double moving = 0.0;
    const double q = checked_quad_quality(p, work.pts[rings.slots[i].nbr], work.pts[rings.slots[i].opp], work.pts[next],
                                          work.clearance, &moving);
    if (q < 0.0) return -1.0;
    out[i - b] = q;
    worst = std::min(worst, moving);
    if (worst <= at_most) return worst;
  }
  return worst;
}

/// The parts of v's quads that do not move with v, per slot i of quad
/// (v, a, o, n): a = nbr[i], o = opp[i], n = nbr[i+1]. With them a trial
/// position costs one square root per edge at v (each is shared by two
/// quads) instead of four per quad; the values are bit for bit those of
/// checked_quad_quality (the same operations on the same operands).
struct RingCorner {
  double ax, ay;    ///< a
  double e1x, e1y;  ///< o - a
  double e2x, e2y;  ///< n - o
  double l1, l2;    ///< |o - a|, |n - o|
  double co;        ///< corner sine at o
};

inline void ring_corners(const WorkMesh& work, const NodeRings& rings, NodeId v, RingCorner* c) {
  const std::int32_t b = rings.begin(v), e = rings.end(v);
  for (std::int32_t i = b; i < e; ++i) {
    const Point& a = work.pts[rings.slots[i].nbr];
    const Point& o = work.pts[rings.slots[i].opp];
    const Point& n = work.pts[rings.slots[i + 1 < e ? i + 1 : b].nbr];
    RingCorner& r = c[i - b];
    r.ax = a.x, r.ay = a.y;
    r.e1x = o.x - a.x, r.e1y = o.y - a.y;
    r.e2x = n.x - o.x, r.e2y = n.y - o.y;
    r.l1 = std::sqrt(r.e1x * r.e1x + r.e1y * r.e1y);
    r.l2 = std::sqrt(r.e2x * r.e2x + r.e2y * r.e2y);
    r.co = (r.e1x * r.e2y - r.e1y * r.e2x) / (r.l1 * r.l2);
  }
}

/// Squared lengths of the k edges at v with v at p into d2; returns the
/// smallest (= shortest_edge2).
inline double ring_edges2(const RingCorner* c, std::int32_t k, const Point& p, double* d2) {
  double m = INFINITY;
  for (std::int32_t i = 0; i < k; ++i) {
    const double dx = c[i].ax - p.x, dy = c[i].ay - p.y;
    d2[i] = dx * dx + dy * dy;
    m = std::min(m, d2[i]);
  }
  return m;
}

/// ring_quality (Moving = false, bound = at_least) or ring_moving_quality
/// (Moving = true, bound = at_most) from ring_corners and ring_edges2 at p:
/// the same values and the same decisions. The quads are taken from slot
/// `first` on (the one that limited the last position is the likeliest to
/// stop a worse one early; a complete evaluation is a minimum, the same in
/// any order); `limiting` gets the slot of the minimum of a complete one.
template <bool Moving>
inline double ring_quality_at(const WorkMesh& work, const NodeRings& rings, NodeId v, const RingCorner* c,
                              const double* d2, const Point& p, double* out, double bound, std::int32_t first = 0,
                              std::int32_t* limiting = nullptr) {
  const std::int32_t b = rings.begin(v), k = rings.end(v) - b;
  double worst = 2.0;
  std::int32_t worst_at = first;
  const double l_first = std::sqrt(d2[first]);
  double l0 = l_first;
  std::int32_t i = first;
  for (std::int32_t step = 0; step < k; ++step) {
    const RingCorner& r = c[i];
    const std::int32_t j = i + 1 < k ? i + 1 : 0;
    const RingCorner& rn = c[j];
    const double l3 = j == first ? l_first : std::sqrt(d2[j]);
    const double e0x = r.ax - p.x, e0y = r.ay - p.y;    // p -> a
    const double e3x = p.x - rn.ax, e3y = p.y - rn.ay;  // n -> p
    const double cp = (e3x * e0y - e3y * e0x) / (l3 * l0);
    const double ca = (e0x * r.e1y - e0y * r.e1x) / (l0 * r.l1);
    const double cb = (r.e2x * e3y - r.e2y * e3x) / (r.l2 * l3);
    const double pab = std::min(cp, std::min(ca, cb));
    const double q = std::min(pab, r.co);
    bool ok = true;
    if (!(q > 1e-10) || !(0.99 * std::min(std::min(l0, r.l1), std::min(r.l2, l3)) * q > work.clearance)) {
      // The rare exact tests, on the points themselves.
      const Point a{r.ax, r.ay}, n{rn.ax, rn.ay};
      const Point& o = work.pts[rings.slots[b + i].opp];
      if (!(q > 1e-10) && !strictly_convex(p, a, o, n)) ok = false;
      else if (!(q > 0.0)) ok = false;
      else if (!(0.99 * std::min(std::min(l0, r.l1), std::min(r.l2, l3)) * q > work.clearance) &&
               !(quad_clearance(p, a, o, n) > work.clearance))
        ok = false;
    }
    if (!ok) return -1.0;
    const double value = Moving ? pab : q;  // (a valid quad's values are numbers: no NaN here)
    if constexpr (!Moving) {
      if (q < bound) return q;
    }
    out[i] = q;
    if (value < worst) worst = value, worst_at = i;
    if constexpr (Moving) {
      if (worst <= bound) return worst;
    }
    l0 = l3;
    i = j;
  }
  if (limiting) *limiting = worst_at;
  return worst;
}

/// Squared length of the shortest edge at v with v at p.
inline double shortest_edge2(const WorkMesh& work, const NodeRings& rings, NodeId v, const Point& p) {
  double m = INFINITY;
  for (std::int32_t k = rings.begin(v); k < rings.end(v); ++k) {
    const Point& q = work.pts[rings.slots[k].nbr];
    m = std::min(m, (q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y));
  }
  return m;
}

/// Mean length of the edges at v.
inline double mean_edge(const WorkMesh& work, const NodeRings& rings, NodeId v) {
  double sum = 0.0;
  const Point& p = work.pts[v];
  for (std::int32_t k = rings.begin(v); k < rings.end(v); ++k) {
    const Point& q = work.pts[rings.slots[k].nbr];
    sum += std::sqrt((q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y));
  }
  return sum / static_cast<double>(rings.end(v) - rings.begin(v));
}

/// Worst cached value over v's quads.
inline double cached_ring_quality(const NodeRings& rings, const std::vector<double>& sj, NodeId v) {
  double worst = 2.0;
  for (std::int32_t i = rings.begin(v); i < rings.end(v); ++i) worst = std::min(worst, sj[rings.slots[i].quad]);
  return worst;
}

/// Smallest value of a cache (2 when empty).
inline double min_of(const std::vector<double>& sj) {
  double m = 2.0;
  for (double q : sj) m = std::min(m, q);
  return m;
}

}  // namespace quadsplit::detail
