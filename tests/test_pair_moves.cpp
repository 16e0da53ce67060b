// The clean-up's pair moves (src/cleanup/pair_moves.hpp): two edge rotations
// made as one move where neither alone lowers the cost.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

#include "cleanup/best_of_stages.hpp"
#include "cleanup/pair_moves.hpp"
#include "cleanup/quad_topology.hpp"
#include "cleanup/topological_cleanup.hpp"
#include "core/work_mesh.hpp"
#include "smooth/ring_quality.hpp"
#include "support/work_mesh_grid.hpp"
#include "support/work_mesh_checks.hpp"

namespace quadsplit::detail {
namespace {

using quadsplit::testing::min_quality;

// Replaces the edge of half-edge h (between its quad and the twin's) by the
// hexagon diagonal H[s] - H[s + 3], H = b, c, d, a, e, f as in the clean-up.
void rotate(WorkMesh& w, std::int32_t h, int s) {
  const QuadTopology t(w);
  const std::int32_t tw = t.twin[h];
  ASSERT_GE(tw, 0);
  const int q1 = h >> 2, q2 = tw >> 2, k1 = h & 3, k2 = tw & 3;
  const Quad Q1 = w.quads[q1], Q2 = w.quads[q2];
  const std::array<NodeId, 6> H = {Q1[(k1 + 1) & 3], Q1[(k1 + 2) & 3], Q1[(k1 + 3) & 3],
                                   Q1[k1],           Q2[(k2 + 2) & 3], Q2[(k2 + 3) & 3]};
  for (int i = 0; i < 4; ++i) {
    w.quads[q1][i] = H[(s + i) % 6];
    w.quads[q2][i] = H[(s + 3 + i) % 6];
  }
}

// Laplacian smoothing of the free nodes until the mesh settles.
void settle(WorkMesh& w) {
  for (int it = 0; it < 200; ++it) {
    std::vector<Point> sum(w.size(), {0.0, 0.0});
    std::vector<int> count(w.size(), 0);
    for (const Quad& q : w.quads)
      for (int k = 0; k < 4; ++k) {
        sum[q[k]].x += w.pts[q[(k + 1) % 4]].x;
        sum[q[k]].y += w.pts[q[(k + 1) % 4]].y;
        ++count[q[k]];
      }
    for (std::size_t v = 0; v < w.size(); ++v)
      if (!w.fixed[v] && count[v] > 0) w.pts[v] = {sum[v].x / count[v], sum[v].y / count[v]};
  }
}

// A 5 x 5 grid with two rotations made in it: three irregular interior
// nodes, and no single collapse, removal or rotation that lowers the cost.
WorkMesh twice_rotated_grid() {
  WorkMesh w = quadsplit::testing::work_mesh_grid(5);
  rotate(w, 6, 1);
  rotate(w, 24, 1);
  settle(w);
  return w;
}

TEST(PairMoves, UndoTwoRotationsNoSingleMoveCanUndo) {
  const WorkMesh start = twice_rotated_grid();
  ASSERT_EQ(count_irregular(start).irregular, 3u);
  const double before = min_quality(start);
  ASSERT_GT(before, 0.3);

  // Without the pair moves the clean-up is stuck: this is what the test is about.
  WorkMesh single = start;
  CleanupRules off;
  off.pair_moves = false;
  const CleanupStats s0 = topological_cleanup(single, 3, -2.0, off);
  EXPECT_EQ(s0.pairs, 0u);
  EXPECT_EQ(count_irregular(single).irregular, 3u);

  WorkMesh w = start;
  CleanupRules on;
  on.pair_moves = true;
  const CleanupStats s = topological_cleanup(w, 3, -2.0, on);
  EXPECT_GE(s.pairs, 1u);
  EXPECT_GE(s.swaps, 2 * s.pairs);
  EXPECT_EQ(count_irregular(w).irregular, 0u);
  EXPECT_GE(min_quality(w), before);
  EXPECT_EQ(w.quads.size(), start.quads.size());
  // Input (boundary) nodes never move.
  for (std::size_t v = 0; v < w.size(); ++v)
    if (w.fixed[v]) {
      EXPECT_EQ(w.pts[v].x, start.pts[v].x);
      EXPECT_EQ(w.pts[v].y, start.pts[v].y);
    }
}

// The pass itself: on a regular grid there is nothing to gain; on the
// twice-rotated grid it makes one pair that leaves every quad convex and
// counter-clockwise and at least as good as the worst before.
TEST(PairMoves, PassOnlyWhereTheCostDrops) {
  WorkMesh grid = quadsplit::testing::work_mesh_grid(5);
  const std::vector<Quad> quads = grid.quads;
  {
    QuadTopology t(grid);
    const NodeCost cost = [&t](NodeId v, std::int32_t c) {
      const double d = c - (t.free[v] ? 4.0 : static_cast<double>(t.wanted[v]));
      return t.free[v] ? (c != 4 ? 64.0 : 0.0) + d * d : 48.0 * d * d;
    };
    EXPECT_EQ(pair_moves_pass(t, cost, 0.5).pairs, 0u);
  }
  EXPECT_EQ(grid.quads, quads);

  WorkMesh w = twice_rotated_grid();
  const double before = min_quality(w);
  QuadTopology t(w);
  const NodeCost cost = [&t](NodeId v, std::int32_t c) {
    const double d = c - (t.free[v] ? 4.0 : static_cast<double>(t.wanted[v]));
    return t.free[v] ? (c != 4 ? 64.0 : 0.0) + d * d : 48.0 * d * d;
  };
  EXPECT_GE(pair_moves_pass(t, cost, 0.5).pairs, 1u);
  EXPECT_LT(count_irregular(w).irregular, 3u);
  EXPECT_GE(min_quality(w), std::min(before, 0.5));
  EXPECT_GT(min_quality(w), 0.0);  // strictly convex and counter-clockwise (the checked quality)
  // The valences the pass kept agree with the quads.
  std::vector<std::int32_t> valence(w.size(), 0);
  for (const Quad& q : w.quads)
    for (NodeId v : q) ++valence[v];
  for (std::size_t v = 0; v < w.size(); ++v) EXPECT_EQ(t.valence[v], valence[v]) << "node " << v;
}

// One rotation next to the boundary of a 4 x 4 grid: the pair that undoes it
// changes a boundary node's fan, which the interior-only variant leaves alone.
TEST(PairMoves, InteriorOnlyKeepsTheBoundaryFans) {
  WorkMesh start = quadsplit::testing::work_mesh_grid(4);
  rotate(start, 6, 1);
  settle(start);
  ASSERT_GT(min_quality(start), 0.3);
  const auto fixed_valences = [](const WorkMesh& w) {
    std::vector<int> val(w.size(), 0);
    for (const Quad& q : w.quads)
      for (NodeId v : q)
        if (w.fixed[v]) ++val[v];
    return val;
  };
  std::size_t pairs[2] = {0, 0};
  bool fans_changed[2] = {false, false};
  for (int interior_only = 0; interior_only < 2; ++interior_only) {
    WorkMesh w = start;
    QuadTopology t(w);
    const NodeCost cost = [&t](NodeId v, std::int32_t c) {
      const double d = c - (t.free[v] ? 4.0 : static_cast<double>(t.wanted[v]));
      return t.free[v] ? (c != 4 ? 64.0 : 0.0) + d * d : 48.0 * d * d;
    };
    pairs[interior_only] = pair_moves_pass(t, cost, 0.5, interior_only == 1).pairs;
    fans_changed[interior_only] = fixed_valences(w) != fixed_valences(start);
    EXPECT_GT(min_quality(w), 0.0);
  }
  EXPECT_GE(pairs[0], 1u);
  EXPECT_TRUE(fans_changed[0]);
  EXPECT_EQ(pairs[1], 0u);
  EXPECT_FALSE(fans_changed[1]);
}

}  // namespace
}  // namespace quadsplit::detail
