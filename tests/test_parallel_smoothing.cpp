// The parallel quality stages give the same mesh for every thread count:
// node rings, their colouring, the quality cache, the smoothing sweeps and
// the optimisation on jittered grids large enough to be split into ranges,
// and the whole mesher on a domain of a few hundred thousand quads.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <set>
#include <utility>
#include <vector>

#include "cleanup/irregular_count.hpp"
#include "core/work_mesh.hpp"
#include "quadsplit/quadsplit.hpp"
#include "smooth/node_rings.hpp"
#include "smooth/parallel_ranges.hpp"
#include "smooth/quality_optimization.hpp"
#include "smooth/quality_stages.hpp"
#include "smooth/ring_quality.hpp"
#include "smooth/smoothing_sweeps.hpp"
#include "support/work_mesh_grid.hpp"

namespace quadsplit::detail {
namespace {

// An n x n grid whose interior nodes are moved by up to `amount` of a cell
// (a fixed pseudo-random sequence), with its quads in a scrambled order and
// rotated so that no range of quads is a band of the grid.
WorkMesh jittered_grid(int n, double amount) {
  WorkMesh w = quadsplit::testing::work_mesh_grid(n);
  std::uint64_t state = 12345;
  auto next = [&state] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5;  // [-0.5, 0.5)
  };
  for (std::size_t v = 0; v < w.size(); ++v)
    if (!w.fixed[v]) w.pts[v] = {w.pts[v].x + amount * next(), w.pts[v].y + amount * next()};
  for (std::size_t k = w.quads.size(); k > 1; --k) {
    const auto j = static_cast<std::size_t>((next() + 0.5) * static_cast<double>(k)) % k;
    std::swap(w.quads[k - 1], w.quads[j]);
  }
  for (std::size_t k = 0; k < w.quads.size(); ++k) std::rotate(w.quads[k].begin(), w.quads[k].begin() + k % 4, w.quads[k].end());
  return w;
}

bool same_points(const WorkMesh& a, const WorkMesh& b) {
  return a.pts.size() == b.pts.size() && std::memcmp(a.pts.data(), b.pts.data(), a.pts.size() * sizeof(Point)) == 0;
}

TEST(ParallelRings, TheSameSlotsAndColoursForEveryThreadCount) {
  const WorkMesh w = jittered_grid(420, 0.3);  // 176,400 quads: 3 ranges of quads
  const NodeRings one(w, 1);
  for (int threads : {2, 3, 0}) {
    const NodeRings r(w, threads);
    ASSERT_EQ(r.start, one.start) << threads;
    ASSERT_EQ(r.movable, one.movable) << threads;
    ASSERT_EQ(r.max_ring, one.max_ring) << threads;
    for (std::size_t i = 0; i < one.slots.size(); ++i) {
      ASSERT_EQ(r.slots[i].nbr, one.slots[i].nbr) << threads << " slot " << i;
      ASSERT_EQ(r.slots[i].opp, one.slots[i].opp) << threads << " slot " << i;
      ASSERT_EQ(r.slots[i].quad, one.slots[i].quad) << threads << " slot " << i;
    }
    EXPECT_EQ(r.colour, one.colour) << threads;
    EXPECT_EQ(r.inner_nodes, one.inner_nodes) << threads;
    EXPECT_EQ(r.colour_nodes, one.colour_nodes) << threads;
  }
}

TEST(ParallelRings, InnerNodesOfBlocksAndSeamColoursShareNoQuad) {
  const WorkMesh w = jittered_grid(300, 0.3);  // 90,601 nodes: 3 blocks
  const NodeRings r(w, 2);
  ASSERT_EQ(r.blocks(), 3u);
  EXPECT_GE(r.colours(), 2);
  EXPECT_LE(r.colours(), 9);  // greedy: at most one more than the 8 quad neighbours
  auto block = [](NodeId v) { return v / NodeRings::kBlockNodes; };
  std::vector<std::uint8_t> inner(w.size(), 0);
  for (std::size_t b = 0; b < r.blocks(); ++b)
    for (std::int32_t i = r.inner_start[b]; i < r.inner_start[b + 1]; ++i) {
      const NodeId v = r.inner_nodes[i];
      EXPECT_EQ(static_cast<std::size_t>(block(v)), b);
      if (i > r.inner_start[b]) {
        EXPECT_LT(r.inner_nodes[i - 1], v);
      }
      inner[v] = 1;
    }
  for (const Quad& q : w.quads)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        if (i == j || !r.movable[q[i]] || !r.movable[q[j]]) continue;
        // Two moving nodes of one quad: an inner one has the other in its block; seam ones differ in colour.
        if (inner[q[i]]) {
          EXPECT_EQ(block(q[i]), block(q[j]));
        }
        if (r.colour[q[i]] >= 0) {
          EXPECT_NE(r.colour[q[i]], r.colour[q[j]]);
        }
      }
  // Every movable node is listed once: inner, or under its colour in node order.
  std::size_t movable = 0, seam = 0;
  for (std::size_t v = 0; v < w.size(); ++v) {
    EXPECT_EQ(inner[v] || r.colour[v] >= 0, r.movable[v] != 0) << v;
    EXPECT_FALSE(inner[v] && r.colour[v] >= 0) << v;
    movable += r.movable[v];
    seam += r.colour[v] >= 0;
  }
  EXPECT_GT(seam, 0u);
  ASSERT_EQ(r.colour_nodes.size() + r.inner_nodes.size(), movable);
  for (int c = 0; c < r.colours(); ++c)
    for (std::int32_t i = r.colour_start[c]; i < r.colour_start[c + 1]; ++i) {
      EXPECT_EQ(r.colour[r.colour_nodes[i]], c);
      if (i > r.colour_start[c]) {
        EXPECT_LT(r.colour_nodes[i - 1], r.colour_nodes[i]);
      }
    }
}

TEST(ParallelQuality, TheCacheAndTheIrregularTestDoNotDependOnThreads) {
  WorkMesh w = jittered_grid(420, 0.3);
  const std::vector<double> one = quad_qualities(w, 1);
  for (int threads : {2, 3}) EXPECT_EQ(quad_qualities(w, threads), one) << threads;
  for (int threads : {1, 2, 3}) EXPECT_FALSE(any_irregular_free_node(w, threads)) << threads;
  // One interior node that loses a quad (the mesh is no longer a full grid there).
  w.quads.erase(std::find_if(w.quads.begin(), w.quads.end(), [](const Quad& q) {
    return std::find(q.begin(), q.end(), 200 * 421 + 200) != q.end();
  }));
  for (int threads : {1, 2, 3}) EXPECT_TRUE(any_irregular_free_node(w, threads)) << threads;
}

// The sweeps' block order (longest first after the first sweep) visits
// every block exactly once per sweep, whatever the threads and timings.
TEST(ParallelSmoothing, TheBlockScheduleRunsEveryBlockOncePerSweep) {
  for (int threads : {1, 2, 3}) {
    BlockSchedule schedule(7);
    for (int sweep = 0; sweep < 4; ++sweep) {
      std::vector<std::atomic<int>> runs(7);
      schedule.run(threads, [&](std::size_t block, std::size_t worker) {
        ASSERT_LT(worker, static_cast<std::size_t>(threads));
        runs[block].fetch_add(1);
        volatile double x = 0.0;  // uneven work: block b costs about b
        for (std::size_t i = 0; i < 20000 * block; ++i) x = x + 1.0;
      });
      for (std::size_t b = 0; b < runs.size(); ++b) EXPECT_EQ(runs[b].load(), 1) << threads << " " << sweep << " " << b;
    }
  }
}

TEST(ParallelSmoothing, SweepsGiveIdenticalPointsForOneTwoAndThreeThreads) {
  for (SweepKind kind : {SweepKind::laplace, SweepKind::angle}) {
    // 8 and 3 blocks of inner nodes, in 3 (or 2) ranges of blocks.
    const WorkMesh input = jittered_grid(kind == SweepKind::laplace ? 500 : 300, 0.45);
    const double before = min_scaled_jacobian(input);
    WorkMesh first;
    SmoothStats first_stats;
    for (int threads : {1, 2, 3}) {
      WorkMesh w = input;
      const NodeRings rings(w, threads);
      ASSERT_GE(rings.blocks(), 3u);
      SweepOptions o;
      o.kind = kind;
      o.sweeps = 6;
      o.tolerance = 1e-3;
      o.threads = threads;
      std::vector<double> cache;
      const SmoothStats s = smoothing_sweeps(w, rings, o, &cache);
      EXPECT_GT(s.moves, 80000u);
      EXPECT_GE(min_scaled_jacobian(w), before);
      EXPECT_EQ(cache, quad_qualities(w));  // the cache was kept current
      if (threads == 1) {
        first = w;
        first_stats = s;
        EXPECT_FALSE(same_points(w, input));
        continue;
      }
      EXPECT_TRUE(same_points(w, first)) << threads << " threads, kind " << static_cast<int>(kind);
      EXPECT_EQ(s.moves, first_stats.moves);
      EXPECT_EQ(s.refused, first_stats.refused);
      EXPECT_EQ(s.sweeps, first_stats.sweeps);
    }
  }
}

TEST(ParallelSmoothing, OptimisationGivesIdenticalPointsForOneTwoAndThreeThreads) {
  const WorkMesh input = jittered_grid(300, 0.5);
  const double before = min_scaled_jacobian(input);
  WorkMesh first;
  std::size_t first_moves = 0;
  for (int threads : {1, 2, 3}) {
    WorkMesh w = input;
    const NodeRings rings(w, threads);
    const OptimizeStats s = optimize_worst_quality(w, rings, 4, 0.9, nullptr, threads);
    EXPECT_GT(s.moves, 10000u);  // thousands of candidates per colour: several ranges
    EXPECT_GE(min_scaled_jacobian(w), before);
    if (threads == 1) {
      first = w;
      first_moves = s.moves;
      continue;
    }
    EXPECT_TRUE(same_points(w, first)) << threads << " threads";
    EXPECT_EQ(s.moves, first_moves);
  }
}

TEST(ParallelSmoothing, TheMesherGivesTheSameMeshForEveryThreadCount) {
  // A square with a square hole, 420 boundary edges a side: about 1.7 x 10^5 quads.
  Domain d;
  auto square = [](double lo, double hi, int n, bool ccw) {
    Loop l;
    for (int s = 0; s < 4; ++s)
      for (int i = 0; i < n; ++i) {
        const double t = lo + (hi - lo) * i / n;
        const Point corners[4] = {{t, lo}, {hi, t}, {hi + lo - t, hi}, {lo, hi + lo - t}};
        l.nodes.push_back(corners[s]);
      }
    if (!ccw) std::reverse(l.nodes.begin(), l.nodes.end());
    return l;
  };
  d.loops.push_back(square(0.0, 42.0, 420, true));
  d.loops.push_back(square(15.0, 23.0, 80, false));
  QuadMesh first;
  for (int threads : {1, 2, 3}) {
    MeshOptions o;
    o.threads = threads;
    const QuadMesh m = quadsplit::mesh(d, o);
    if (threads == 1) {
      first = m;
      ASSERT_GT(m.quads.size(), 150000u);
      continue;
    }
    ASSERT_EQ(m.quads, first.quads) << threads;
    ASSERT_EQ(m.nodes.size(), first.nodes.size()) << threads;
    EXPECT_EQ(std::memcmp(m.nodes.data(), first.nodes.data(), m.nodes.size() * sizeof(Point)), 0) << threads;
  }
}

}  // namespace
}  // namespace quadsplit::detail
