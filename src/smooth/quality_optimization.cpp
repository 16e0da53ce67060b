#include "smooth/quality_optimization.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "smooth/ring_quality.hpp"

namespace quadsplit::detail {
namespace {

double shortest_edge(const WorkMesh& work, const NodeRings& rings, NodeId v) {
  double m = INFINITY;
  const Point& p = work.pts[v];
  for (std::int32_t k = rings.begin(v); k < rings.end(v); ++k) {
    const Point& q = work.pts[rings.slots[k].nbr];
    m = std::min(m, (q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y));
  }
  return std::sqrt(m);
}

constexpr double kDirs[8][2] = {{1, 0},  {0.7071067811865476, 0.7071067811865476},   {0, 1},
                                {-0.7071067811865476, 0.7071067811865476},           {-1, 0},
                                {-0.7071067811865476, -0.7071067811865476},          {0, -1},
                                {0.7071067811865476, -0.7071067811865476}};

}  // namespace

OptimizeStats optimize_worst_quality(WorkMesh& work, const NodeRings& rings, int sweeps, double target,
                                     std::vector<double>* cache) {
  OptimizeStats stats;
  if (sweeps <= 0 || work.quads.empty()) return stats;
  std::vector<double> own;
  std::vector<double>& sj = cache ? *cache : own;
  if (sj.size() != work.quads.size()) sj = quad_qualities(work);
  std::vector<double> trial(static_cast<std::size_t>(rings.max_ring)), best_trial(trial.size());
  std::vector<std::uint8_t> mark(work.size(), 0);
  std::vector<NodeId> candidates;
  // Sweep in which a node's ring last changed: a node whose ring did not
  // change since its last search would find the same (no) move again.
  std::vector<int> changed(work.size(), 0);
  for (int s = 0; s < sweeps; ++s) {
    candidates.clear();
    for (std::size_t k = 0; k < work.quads.size(); ++k) {
      if (!(sj[k] < target)) continue;
      for (NodeId v : work.quads[k])
        if (rings.movable[v] && !mark[v] && changed[v] >= s) {
          mark[v] = 1;
          candidates.push_back(v);
        }
    }
    std::sort(candidates.begin(), candidates.end());  // node order: the result does not depend on quad order
    std::size_t moved = 0;
    for (NodeId v : candidates) {
      mark[v] = 0;
      const double cached = cached_ring_quality(rings, sj, v);
      if (cached < 0.0 || cached >= target) continue;
      const Point start = work.pts[v];
      double best = ring_moving_quality(work, rings, v, start, best_trial.data());
      if (best < 0.0) continue;
      Point best_pos = start;
      const double h = shortest_edge(work, rings, v);
      for (double step = 0.25 * h; step > 0.01 * h; step *= 0.5) {
        bool improved = true;
        for (int walk = 0; improved && walk < 4; ++walk) {
          improved = false;
          const Point centre = best_pos;
          for (const auto& d : kDirs) {
            const Point p{centre.x + step * d[0], centre.y + step * d[1]};
            const double q = ring_moving_quality(work, rings, v, p, trial.data());
            if (q > best + 1e-9) {
              best = q;
              best_pos = p;
              best_trial.swap(trial);
              improved = true;
            }
          }
        }
      }
      if (!(best_pos == start)) {
        work.pts[v] = best_pos;
        for (std::int32_t k = rings.begin(v); k < rings.end(v); ++k) {
          sj[rings.slots[k].quad] = best_trial[k - rings.begin(v)];
          changed[rings.slots[k].nbr] = changed[rings.slots[k].opp] = s + 1;
        }
        changed[v] = s + 1;
        ++moved;
      }
    }
    stats.moves += moved;
    ++stats.sweeps;
    if (moved == 0) break;
  }
  return stats;
}

OptimizeStats optimize_worst_quality(WorkMesh& work, int sweeps, double target) {
  if (sweeps <= 0 || work.quads.empty()) return {};
  const NodeRings rings(work);
  return optimize_worst_quality(work, rings, sweeps, target);
}

}  // namespace quadsplit::detail
