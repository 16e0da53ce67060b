#include "smooth/smoothing_sweeps.hpp"

#include <algorithm>
#include <cmath>
#include <atomic>
#include <vector>

#include "core/edge_floor.hpp"
#include "smooth/huge_page_array.hpp"
#include "smooth/parallel_ranges.hpp"
#include "smooth/ring_quality.hpp"

namespace quadsplit::detail {
namespace {

// Seam nodes of one colour per thread: a visit costs about a microsecond
// (a move with its quality check several), a thread's start tens.
constexpr std::size_t kSeamNodesPerThread = 1024;
constexpr std::size_t kFillPerThread = std::size_t{1} << 18;  // entries of a per-node array set per thread

// n copies of `value`, set (and so first touched) by the threads at once.
HugePageArray<int> filled(std::size_t n, int value, int threads) {
  HugePageArray<int> a(n);
  parallel_ranges(n, threads, kFillPerThread, [&](std::size_t b, std::size_t e, std::size_t) {
    for (std::size_t i = b; i < e; ++i) a[i] = value;
  });
  return a;
}

// Mean of the edge neighbours; `h2` gets the mean squared edge length.
Point laplace_target(const WorkMesh& work, const NodeRings& rings, NodeId v, double& h2) {
  const Point& p = work.pts[v];
  double sx = 0, sy = 0, s2 = 0;
  const std::int32_t b = rings.begin(v), e = rings.end(v);
  for (std::int32_t i = b; i < e; ++i) {
    const Point& n = work.pts[rings.slots[i].nbr];
    sx += n.x;
    sy += n.y;
    s2 += (n.x - p.x) * (n.x - p.x) + (n.y - p.y) * (n.y - p.y);
  }
  const double k = e - b;
  h2 = s2 / k;
  return {sx / k, sy / k};
}

// Zhou & Shimada (2000): edge neighbour n sees v between its diagonal
// neighbours in the two quads sharing edge v-n; it proposes the point at
// distance |v - n| on the bisector of that angle. The target is their mean.
Point angle_target(const WorkMesh& work, const NodeRings& rings, NodeId v, double& h2) {
  const Point& p = work.pts[v];
  double sx = 0, sy = 0, s2 = 0;
  const std::int32_t b = rings.begin(v), e = rings.end(v);
  for (std::int32_t i = b; i < e; ++i) {
    const Point& n = work.pts[rings.slots[i].nbr];
    const Point& o1 = work.pts[rings.slots[i].opp];               // quad (v, n, o1, next)
    const Point& o2 = work.pts[rings.slots[i > b ? i - 1 : e - 1].opp];  // quad (v, prev, o2, n)
    const double vx = p.x - n.x, vy = p.y - n.y;
    const double len = std::sqrt(vx * vx + vy * vy);
    double ux = o1.x - n.x, uy = o1.y - n.y, wx = o2.x - n.x, wy = o2.y - n.y;
    const double lu = std::sqrt(ux * ux + uy * uy), lw = std::sqrt(wx * wx + wy * wy);
    s2 += len * len;
    if (!(lu > 0.0 && lw > 0.0 && len > 0.0)) {
      sx += p.x;
      sy += p.y;
      continue;
    }
    ux /= lu, uy /= lu, wx /= lw, wy /= lw;
    // From n, v lies counter-clockwise of o1 and clockwise of o2 (both quads
    // are counter-clockwise); the bisector of the angle from o1 to o2 that holds v.
    double dx = ux + wx, dy = uy + wy;
    const double turn = ux * wy - uy * wx;  // > 0: the angle o1 -> o2 is below pi
    if (turn < 0.0) dx = -dx, dy = -dy;
    double ld = std::sqrt(dx * dx + dy * dy);
    if (ld < 1e-12) {  // a straight angle: the normal on v's side
      dx = -uy, dy = ux;
      ld = 1.0;
    }
    sx += n.x + len * dx / ld;
    sy += n.y + len * dy / ld;
  }
  const double k = e - b;
  h2 = s2 / k;
  return {sx / k, sy / k};
}

}  // namespace

SmoothStats smoothing_sweeps(WorkMesh& work, const NodeRings& rings, const SweepOptions& o,
                             std::vector<double>* cache) {
  SmoothStats stats;
  if (o.sweeps <= 0 || work.quads.empty()) return stats;
  const std::size_t nv = work.size();
  std::vector<double> own;  // per-quad cache, kept current as nodes move
  std::vector<double>& sj = cache ? *cache : own;
  double floor = 0.0;
  if (o.quality_guard) {
    if (sj.size() != work.quads.size()) sj = quad_qualities(work, o.threads);
    floor = std::max(o.floor, min_of(sj) + 1e-12);
  }
  // With a tolerance, a sweep after the first visits only the nodes in the
  // rings of the nodes the previous sweep moved: the sweep stamps them in
  // queued[(s + 1) & 1], the next one reads them there.
  const bool track = o.tolerance > 0.0;
  HugePageArray<int> queued[2];
  if (track) queued[0] = filled(nv, -1, o.threads), queued[1] = filled(nv, -1, o.threads);
  const double tol2 = o.tolerance * o.tolerance;
  const std::size_t max_chunks = chunk_count(std::size_t{1} << 40, o.threads, 1);
  struct Scratch {
    std::vector<double> trial, d2;
    std::vector<RingCorner> corners;
    std::size_t moves = 0, refused = 0;
  };
  std::vector<Scratch> scratch(max_chunks);
  for (Scratch& sc : scratch) {
    sc.trial.resize(static_cast<std::size_t>(rings.max_ring));
    sc.d2.resize(sc.trial.size());
    sc.corners.resize(sc.trial.size());
  }
  // Moves node v (if its target is far enough and the guard allows): it
  // reads its ring's points and cache entries and writes only its own point
  // and its quads' entries, so the nodes of one colour can move at once.
  auto visit = [&](NodeId v, int s, Scratch& sc) {
    const std::int32_t b = rings.begin(v), e = rings.end(v);
    double h2 = 0.0;
    const Point target =
        o.kind == SweepKind::angle ? angle_target(work, rings, v, h2) : laplace_target(work, rings, v, h2);
    const Point old = work.pts[v];
    double dx = o.relaxation * (target.x - old.x), dy = o.relaxation * (target.y - old.y);
    if (track && dx * dx + dy * dy <= tol2 * h2) return;
    if (!std::isfinite(dx) || !std::isfinite(dy)) return;
    const double before = o.quality_guard ? cached_ring_quality(rings, sj, v) : 0.0;
    // core/edge_floor.hpp: edges at v may shrink to a fraction of their mean only.
    const double keep = kMinEdgeFraction * mean_edge(work, rings, v);
    const std::int32_t ring = e - b;
    RingCorner* corners = sc.corners.data();
    double* d2 = sc.d2.data();
    ring_corners(work, rings, v, corners);
    const double floor2 = std::min(ring_edges2(corners, ring, old, d2), keep * keep);
    for (int attempt = 0; attempt < 3; ++attempt, dx *= 0.5, dy *= 0.5) {
      const Point p{old.x + dx, old.y + dy};
      if (ring_edges2(corners, ring, p, d2) < floor2) continue;
      const double after = ring_quality_at<false>(work, rings, v, corners, d2, p, sc.trial.data(),
                                                  o.quality_guard ? std::min(before, floor) : -INFINITY);
      if (after < 0.0) continue;
      if (o.quality_guard && !(after >= std::min(before, floor))) continue;
      work.pts[v] = p;
      if (o.quality_guard)
        for (std::int32_t k = b; k < e; ++k) sj[rings.slots[k].quad] = sc.trial[k - b];
      if (track) {
        // Several nodes of the colour may stamp one neighbour: the same value.
        HugePageArray<int>& q = queued[(s + 1) & 1];
        auto stamp = [&](NodeId x) { std::atomic_ref<int>(q[x]).store(s + 1, std::memory_order_relaxed); };
        stamp(v);
        for (std::int32_t k = b; k < e; ++k) {
          stamp(rings.slots[k].nbr);
          stamp(rings.slots[k].opp);
        }
      }
      ++sc.moves;
      return;
    }
    ++sc.refused;
  };
  BlockSchedule blocks(rings.blocks());
  // The blocks' inner nodes (blocks in parallel, each in node order), then
  // the seam nodes colour by colour (a colour's nodes in parallel): each
  // move depends only on points the other nodes moving with it do not
  // write, so the result is the same for every thread count.
  for (int s = 0; s < o.sweeps; ++s) {
    const bool all = s == 0 || !track;
    const HugePageArray<int>* now = all ? nullptr : &queued[s & 1];
    std::size_t moved_before = 0;
    for (const Scratch& sc : scratch) moved_before += sc.moves;
    auto run = [&](const NodeId* nodes, std::size_t b, std::size_t e, Scratch& sc) {
      for (std::size_t i = b; i < e; ++i)
        if (!now || (*now)[nodes[i]] == s) visit(nodes[i], s, sc);
    };
    blocks.run(o.threads, [&](std::size_t block, std::size_t worker) {
      run(rings.inner_nodes.data(), static_cast<std::size_t>(rings.inner_start[block]),
          static_cast<std::size_t>(rings.inner_start[block + 1]), scratch[worker]);
    });
    for (int c = 0; c < rings.colours(); ++c) {
      const NodeId* nodes = rings.colour_nodes.data() + rings.colour_start[c];
      const auto n = static_cast<std::size_t>(rings.colour_start[c + 1] - rings.colour_start[c]);
      parallel_ranges(n, o.threads, kSeamNodesPerThread,
                      [&](std::size_t b, std::size_t e, std::size_t chunk) { run(nodes, b, e, scratch[chunk]); });
    }
    ++stats.sweeps;
    std::size_t moved_after = 0;
    for (const Scratch& sc : scratch) moved_after += sc.moves;
    if (track && moved_after == moved_before) break;  // nothing queued for the next sweep
  }
  for (const Scratch& sc : scratch) stats.moves += sc.moves, stats.refused += sc.refused;
  return stats;
}

}  // namespace quadsplit::detail
