#include "smooth/smoothing_sweeps.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "smooth/ring_quality.hpp"

namespace quadsplit::detail {
namespace {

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
    if (sj.size() != work.quads.size()) sj = quad_qualities(work);
    floor = std::max(o.floor, min_of(sj) + 1e-12);
  }
  std::vector<double> trial(static_cast<std::size_t>(rings.max_ring));
  // With a tolerance, a sweep after the first visits only the nodes in the
  // rings of the nodes the previous sweep moved (in node order): O(moved).
  const bool track = o.tolerance > 0.0;
  std::vector<NodeId> active, next;
  std::vector<int> queued(track ? nv : 0, -1);  // sweep a node is queued for
  const double tol2 = o.tolerance * o.tolerance;
  auto queue = [&](NodeId x, int sweep) {
    if (rings.movable[x] && queued[x] != sweep) {
      queued[x] = sweep;
      next.push_back(x);
    }
  };
  for (int s = 0; s < o.sweeps; ++s) {
    const bool all = s == 0 || !track;
    const std::size_t count = all ? nv : active.size();
    for (std::size_t i = 0; i < count; ++i) {
      const auto v = all ? static_cast<NodeId>(i) : active[i];
      if (!rings.movable[v]) continue;
      const std::int32_t b = rings.begin(v), e = rings.end(v);
      double h2 = 0.0;
      const Point target =
          o.kind == SweepKind::angle ? angle_target(work, rings, v, h2) : laplace_target(work, rings, v, h2);
      const Point old = work.pts[v];
      double dx = o.relaxation * (target.x - old.x), dy = o.relaxation * (target.y - old.y);
      if (track && dx * dx + dy * dy <= tol2 * h2) continue;
      if (!std::isfinite(dx) || !std::isfinite(dy)) continue;
      const double before = o.quality_guard ? cached_ring_quality(rings, sj, v) : 0.0;
      bool moved = false;
      for (int attempt = 0; attempt < 3 && !moved; ++attempt, dx *= 0.5, dy *= 0.5) {
        const Point p{old.x + dx, old.y + dy};
        const double after = ring_quality(work, rings, v, p, trial.data());
        if (after < 0.0) continue;
        if (o.quality_guard && !(after >= std::min(before, floor))) continue;
        work.pts[v] = p;
        moved = true;
        if (o.quality_guard)
          for (std::int32_t k = b; k < e; ++k) sj[rings.slots[k].quad] = trial[k - b];
        if (track) {
          queue(v, s + 1);
          for (std::int32_t k = b; k < e; ++k) {
            queue(rings.slots[k].nbr, s + 1);
            queue(rings.slots[k].opp, s + 1);
          }
        }
      }
      if (moved) {
        ++stats.moves;
      } else {
        ++stats.refused;
      }
    }
    ++stats.sweeps;
    if (track) {
      std::sort(next.begin(), next.end());
      active.swap(next);
      next.clear();
      if (active.empty()) break;
    }
  }
  return stats;
}

}  // namespace quadsplit::detail
