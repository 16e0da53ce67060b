#include "smooth/quality_optimization.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <vector>

#include "core/edge_floor.hpp"
#include "smooth/huge_page_array.hpp"
#include "smooth/parallel_ranges.hpp"
#include "smooth/ring_quality.hpp"

namespace quadsplit::detail {
namespace {

constexpr std::size_t kQuadsPerThread = 50000;  // below these a thread costs more than it saves
constexpr std::size_t kNodesPerThread = 1024;   // seam nodes of a colour scanned per thread
constexpr std::size_t kFillPerThread = std::size_t{1} << 18;  // entries of a per-node array set per thread

// n copies of `value`, set (and so first touched) by the threads at once.
template <class T>
HugePageArray<T> filled(std::size_t n, T value, int threads) {
  HugePageArray<T> a(n);
  parallel_ranges(n, threads, kFillPerThread, [&](std::size_t b, std::size_t e, std::size_t) {
    for (std::size_t i = b; i < e; ++i) a[i] = value;
  });
  return a;
}

constexpr double kDirs[8][2] = {{1, 0},  {0.7071067811865476, 0.7071067811865476},   {0, 1},
                                {-0.7071067811865476, 0.7071067811865476},           {-1, 0},
                                {-0.7071067811865476, -0.7071067811865476},          {0, -1},
                                {0.7071067811865476, -0.7071067811865476}};

}  // namespace

OptimizeStats optimize_worst_quality(WorkMesh& work, const NodeRings& rings, int sweeps, double target,
                                     std::vector<double>* cache, int threads) {
  OptimizeStats stats;
  if (sweeps <= 0 || work.quads.empty()) return stats;
  std::vector<double> own;
  std::vector<double>& sj = cache ? *cache : own;
  if (sj.size() != work.quads.size()) sj = quad_qualities(work, threads);
  const std::size_t nq = work.quads.size();
  const std::size_t max_chunks = chunk_count(std::size_t{1} << 40, threads, 1);
  struct Scratch {
    std::vector<double> trial, best_trial, d2;
    std::vector<RingCorner> corners;
    std::size_t found = 0;  // candidates this range of quads marked first
    std::size_t moves = 0;
  };
  std::vector<Scratch> scratch(max_chunks);
  for (Scratch& sc : scratch) {
    sc.trial.resize(static_cast<std::size_t>(rings.max_ring));
    sc.best_trial.resize(sc.trial.size());
    sc.d2.resize(sc.trial.size());
    sc.corners.resize(sc.trial.size());
  }
  HugePageArray<int> mark = filled(work.size(), -1, threads);  // sweep that made the node a candidate
  // Sweep in which a node's ring last changed: a node whose ring did not
  // change since its last search would find the same (no) move again.
  HugePageArray<int> changed = filled(work.size(), 0, threads);
  HugePageArray<double> first_mean = filled(work.size(), -1.0, threads);  // written only by the search of its own node
  // Pattern search at v; moves it if that raises its ring's worst moving corner.
  auto search = [&](NodeId v, int s, Scratch& sc) {
    const double cached = cached_ring_quality(rings, sj, v);
    if (cached < 0.0 || cached >= target) return;
    const Point start = work.pts[v];
    const std::int32_t ring = rings.end(v) - rings.begin(v);
    RingCorner* corners = sc.corners.data();
    double* d2 = sc.d2.data();
    ring_corners(work, rings, v, corners);
    const double h2 = ring_edges2(corners, ring, start, d2);
    std::int32_t limiting = 0, trial_limiting = 0;  // the slot of the worst moving corner at best_pos
    double best =
        ring_quality_at<true>(work, rings, v, corners, d2, start, sc.best_trial.data(), -INFINITY, 0, &limiting);
    if (best < 0.0) return;
    Point best_pos = start;
    const double h = std::sqrt(h2);
    // The mean at the node's first search: a floor that moved with the
    // edges would let them shrink by the fraction again at every sweep.
    if (first_mean[v] < 0.0) first_mean[v] = mean_edge(work, rings, v);
    const double floor = std::min(h, kMinEdgeFraction * first_mean[v]);
    const double floor2 = floor * floor;
    for (double step = 0.25 * h; step > 0.01 * h; step *= 0.5) {
      bool improved = true;
      for (int walk = 0; improved && walk < 4; ++walk) {
        improved = false;
        const Point centre = best_pos;
        for (const auto& d : kDirs) {
          const Point p{centre.x + step * d[0], centre.y + step * d[1]};
          if (ring_edges2(corners, ring, p, d2) < floor2) continue;
          const double q = ring_quality_at<true>(work, rings, v, corners, d2, p, sc.trial.data(), best + 1e-9, limiting,
                                                 &trial_limiting);
          if (q > best + 1e-9) {
            best = q;
            limiting = trial_limiting;
            best_pos = p;
            sc.best_trial.swap(sc.trial);
            improved = true;
          }
        }
      }
    }
    if (best_pos == start) return;
    work.pts[v] = best_pos;
    // Nodes of one colour may share a neighbour: they store the same value.
    auto touch = [&](NodeId x) { std::atomic_ref<int>(changed[x]).store(s + 1, std::memory_order_relaxed); };
    for (std::int32_t k = rings.begin(v); k < rings.end(v); ++k) {
      sj[rings.slots[k].quad] = sc.best_trial[k - rings.begin(v)];
      touch(rings.slots[k].nbr);
      touch(rings.slots[k].opp);
    }
    touch(v);
    ++sc.moves;
  };
  BlockSchedule blocks(rings.blocks());
  for (int s = 0; s < sweeps; ++s) {
    // Marks (mark = s) the movable nodes of the quads below target whose
    // ring changed since their last search; each range counts the nodes it
    // marked first.
    parallel_ranges(nq, threads, kQuadsPerThread, [&](std::size_t b, std::size_t e, std::size_t chunk) {
      std::size_t found = 0;
      for (std::size_t k = b; k < e; ++k) {
        if (!(sj[k] < target)) continue;
        for (NodeId v : work.quads[k]) {
          if (!rings.movable[v] || changed[v] < s) continue;
          std::atomic_ref<int> m(mark[v]);
          if (m.load(std::memory_order_relaxed) != s && m.exchange(s, std::memory_order_relaxed) != s) ++found;
        }
      }
      scratch[chunk].found = found;
    });
    std::size_t candidates = 0;
    for (Scratch& sc : scratch) candidates += sc.found, sc.found = 0;
    if (candidates == 0) {
      ++stats.sweeps;
      break;
    }
    // The marked inner nodes block by block (blocks in parallel, each in
    // node order), then the marked seam nodes colour by colour: the result
    // depends on neither quad order nor threads. (Scanning the blocks' and
    // colours' node lists, which are ascending, needs no sort.)
    std::size_t moved_before = 0;
    for (const Scratch& sc : scratch) moved_before += sc.moves;
    blocks.run(threads, [&](std::size_t block, std::size_t worker) {
      for (std::int32_t i = rings.inner_start[block]; i < rings.inner_start[block + 1]; ++i) {
        const NodeId v = rings.inner_nodes[static_cast<std::size_t>(i)];
        if (mark[v] == s) search(v, s, scratch[worker]);
      }
    });
    for (int c = 0; c < rings.colours(); ++c) {
      const NodeId* nodes = rings.colour_nodes.data() + rings.colour_start[c];
      const auto n = static_cast<std::size_t>(rings.colour_start[c + 1] - rings.colour_start[c]);
      parallel_ranges(n, threads, kNodesPerThread, [&](std::size_t b, std::size_t e, std::size_t chunk) {
        for (std::size_t i = b; i < e; ++i)
          if (mark[nodes[i]] == s) search(nodes[i], s, scratch[chunk]);
      });
    }
    std::size_t moved_after = 0;
    for (const Scratch& sc : scratch) moved_after += sc.moves;
    ++stats.sweeps;
    if (moved_after == moved_before) break;
  }
  for (const Scratch& sc : scratch) stats.moves += sc.moves;
  return stats;
}

OptimizeStats optimize_worst_quality(WorkMesh& work, int sweeps, double target) {
  if (sweeps <= 0 || work.quads.empty()) return {};
  const NodeRings rings(work);
  return optimize_worst_quality(work, rings, sweeps, target);
}

}  // namespace quadsplit::detail
