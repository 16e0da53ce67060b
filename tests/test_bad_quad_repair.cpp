// Repair of quads below scaled Jacobian 0.5 (src/cleanup/bad_quad_repair.hpp):
// a quality-driven edge rotation, or a re-placement of the free nodes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "cleanup/bad_quad_repair.hpp"
#include "core/work_mesh.hpp"
#include "smooth/ring_quality.hpp"
#include "quadsplit/quadsplit.hpp"
#include "support/quad_mesh_checks.hpp"
#include "support/work_mesh_checks.hpp"

namespace quadsplit::detail {
namespace {

using quadsplit::testing::min_quality;
using quadsplit::testing::conforming;
using quadsplit::testing::quads_at;

// A convex hexagon of six input nodes (every corner above 100 degrees) cut
// by its diagonal H0-H3 into two valid quads of scaled Jacobian 0.85 and
// 0.38; its diagonal H1-H4 gives 0.81 and 0.85.
WorkMesh skew_hexagon(bool record_rim) {
  WorkMesh w;
  const Point P[6] = {{0.87, -0.06}, {0.43, 0.79}, {-0.88, 0.68}, {-1.16, 0.1}, {-0.46, -0.68}, {0.12, -0.96}};
  for (const Point& p : P) w.add_node(p, 1.0, true, 2);
  w.quads = {{0, 1, 2, 3}, {3, 4, 5, 0}};
  w.clearance = 1e-6;
  if (record_rim) {
    std::vector<std::uint64_t> rim;
    for (NodeId i = 0; i < 6; ++i) rim.push_back(WorkMesh::edge_key(i, (i + 1) % 6));
    w.set_input_edges(rim);
  }
  return w;
}

TEST(BadQuadRepair, RotatesTheDiagonalOfABadPair) {
  WorkMesh w = skew_hexagon(true);
  ASSERT_LT(min_quality(w), 0.4);
  const std::vector<Point> pts = w.pts;
  const BadQuadRepairStats s = repair_bad_quads(w);
  EXPECT_GE(s.candidates, 1u);
  EXPECT_EQ(s.moves, 1u);
  EXPECT_EQ(w.quads.size(), 2u);
  EXPECT_GT(min_quality(w), 0.8);
  EXPECT_TRUE(conforming(w));
  EXPECT_EQ(quads_at(w, 0), 1);  // the diagonal H1-H4: H0 and H3 lost a quad
  EXPECT_EQ(quads_at(w, 1), 2);
  EXPECT_EQ(quads_at(w, 4), 2);
  for (std::size_t v = 0; v < pts.size(); ++v) {
    EXPECT_EQ(w.pts[v].x, pts[v].x);
    EXPECT_EQ(w.pts[v].y, pts[v].y);
  }
}

TEST(BadQuadRepair, KeepsAnInputEdge) {
  // Without recorded input edges every edge between two input nodes counts as one.
  WorkMesh w = skew_hexagon(false);
  const std::vector<Quad> quads = w.quads;
  const BadQuadRepairStats s = repair_bad_quads(w);
  EXPECT_EQ(s.moves, 0u);
  EXPECT_EQ(w.quads, quads);
}

// A 2 x 2 grid of unit quads with its middle node (free) pushed towards a corner.
WorkMesh pushed_grid() {
  WorkMesh w;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) w.add_node({double(x), double(y)}, 1.0, !(x == 1 && y == 1), 4);
  w.pts[4] = {0.6, 0.6};  // 157 degrees in the quad at node 0
  w.quads = {{0, 1, 4, 3}, {1, 2, 5, 4}, {3, 4, 7, 6}, {4, 5, 8, 7}};
  w.clearance = 1e-6;
  return w;
}

TEST(BadQuadRepair, ReplacesAFreeNode) {
  WorkMesh w = pushed_grid();
  ASSERT_LT(min_quality(w), 0.5);
  const std::vector<Quad> quads = w.quads;
  const BadQuadRepairStats s = repair_bad_quads(w);
  EXPECT_GE(s.moves, 1u);
  EXPECT_EQ(w.quads, quads);  // the grid's edges are all input edges: only the node moves
  EXPECT_GE(min_quality(w), 0.5);
  for (NodeId v = 0; v < 9; ++v) {
    if (v != 4) {
      EXPECT_EQ(w.pts[v].x, double(v % 3));
    }
  }
}

TEST(BadQuadRepair, LeavesAGoodMeshAlone) {
  WorkMesh w = pushed_grid();
  w.pts[4] = {1.0, 1.0};
  const std::vector<Point> pts = w.pts;
  const BadQuadRepairStats s = repair_bad_quads(w);
  EXPECT_EQ(s.candidates, 0u);
  EXPECT_EQ(s.moves, 0u);
  for (std::size_t v = 0; v < pts.size(); ++v) EXPECT_EQ(w.pts[v].x, pts[v].x);
}

// An n x n grid of unit quads, its rim nodes input nodes and the others
// free, with the free nodes at (3 i + 2, 3 j + 2) pushed by (-0.4, -0.4):
// each leaves a quad with a 157 degree corner (scaled Jacobian 0.39).
WorkMesh pushed_nodes_grid(int n) {
  WorkMesh w;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) {
      const bool rim = x == 0 || y == 0 || x == n || y == n;
      const bool pushed = !rim && x % 3 == 2 && y % 3 == 2 && x < n - 1 && y < n - 1;
      w.add_node({x - (pushed ? 0.4 : 0.0), y - (pushed ? 0.4 : 0.0)}, 1.0, rim, 4);
    }
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const NodeId a = y * (n + 1) + x;
      w.quads.push_back({a, a + 1, a + n + 2, a + n + 1});
    }
  w.clearance = 1e-6;
  return w;
}

int below_half(const WorkMesh& w) {
  int n = 0;
  for (const Quad& q : w.quads)
    n += checked_quad_quality(w.pts[q[0]], w.pts[q[1]], w.pts[q[2]], w.pts[q[3]], w.clearance) < 0.5 ? 1 : 0;
  return n;
}

// Nine pushed nodes in a 12 x 12 grid (144 quads): the budget is that of
// 64 options. Each bad quad has some 50 options (its corners' edges, two
// diagonals each, two placements); tried in full, as before the screen,
// the budget went on the first two or three bad quads. With the screen and
// the wide placement for the best three rewrites only, it mends all nine.
TEST(BadQuadRepair, MendsEveryPushedNodeWithinTheBudget) {
  WorkMesh w = pushed_nodes_grid(12);
  ASSERT_EQ(below_half(w), 9);
  const double before = min_quality(w);
  const BadQuadRepairStats s = repair_bad_quads(w);
  EXPECT_GE(s.candidates, 1u);  // (a wide placement may mend a neighbour before its turn)
  EXPECT_EQ(below_half(w), 0);
  EXPECT_GE(min_quality(w), before);
  EXPECT_TRUE(conforming(w));
  EXPECT_LE(s.evaluations, 64u * 4000u + 4000u);  // the budget (one option may overrun it)
  for (NodeId v = 0; v < static_cast<NodeId>(w.size()); ++v)
    if (w.fixed[v]) {
      EXPECT_EQ(w.pts[v].x, double(v % 13));
      EXPECT_EQ(w.pts[v].y, double(v / 13));
    }
}

// A bad quad whose 157 degree corner is an input node between two input
// nodes: no placement can change that corner, so the screen skips every
// option (no compass search runs) and the mesh stays as it was.
TEST(BadQuadRepair, ScreensOptionsThatCannotPay) {
  WorkMesh w = pushed_grid();
  w.fixed[4] = 1;
  w.fixed[1] = 0;  // free, but on the rim: never moved either
  const std::vector<Point> pts = w.pts;
  const std::vector<Quad> quads = w.quads;
  const BadQuadRepairStats s = repair_bad_quads(w);
  EXPECT_EQ(s.candidates, 1u);
  EXPECT_EQ(s.moves, 0u);
  EXPECT_EQ(w.quads, quads);
  EXPECT_LT(s.evaluations, 20u);  // the region judged, no placement
  for (std::size_t v = 0; v < pts.size(); ++v) EXPECT_EQ(w.pts[v].x, pts[v].x);
}

// Six input nodes, a 2 x 1 rectangle whose long sides' midpoints stand out
// by 0.15 (input edges along the rim), filled by three quads around a free
// valence-3 node v: one of the quads has its corner at a midpoint (163
// degrees, scaled Jacobian 0.29) wherever v goes, and no edge may be
// rotated (v would keep two quads). Only the removal of v, the hexagon cut
// between the two midpoints, mends it.
TEST(BadQuadRepair, RemovesAValenceThreeNode) {
  WorkMesh w;
  const Point P[6] = {{0, 0}, {1, -0.15}, {2, 0}, {2, 1}, {1, 1.15}, {0, 1}};
  for (const Point& p : P) w.add_node(p, 1.0, true, 2);
  const NodeId v = w.add_node({1.0, 0.5}, 1.0, false, 4);
  w.quads = {{v, 0, 1, 2}, {v, 2, 3, 4}, {v, 4, 5, 0}};
  w.clearance = 1e-6;
  std::vector<std::uint64_t> rim;
  for (NodeId i = 0; i < 6; ++i) rim.push_back(WorkMesh::edge_key(i, (i + 1) % 6));
  w.set_input_edges(rim);
  ASSERT_GT(min_quality(w), 0.0);
  ASSERT_LT(min_quality(w), 0.3);
  const BadQuadRepairStats s = repair_bad_quads(w);
  EXPECT_EQ(s.moves, 1u);
  ASSERT_EQ(w.quads.size(), 2u);
  EXPECT_GT(min_quality(w), 0.9);
  EXPECT_TRUE(conforming(w));
  EXPECT_EQ(quads_at(w, v), 0);
  EXPECT_EQ(quads_at(w, 1), 2);  // the cut 1-4
  EXPECT_EQ(quads_at(w, 4), 2);
  EXPECT_EQ(quads_at(w, 0), 1);
}

// End to end on the graded ellipse of our own
// (tests/data/quality/graded_ellipse.poly): with the graded split-line
// nodes (session 8) the pipeline without the repair leaves 6 quads below
// scaled Jacobian 0.5 (min 0.4078); the repair mends two of them and raises
// the minimum to 0.4099, the same mesh with 2 threads.
TEST(BadQuadRepair, GradedEllipseEndToEnd) {
  const Domain d = quadsplit::read_poly(std::string(QUADSPLIT_TEST_DATA) + "/quality/graded_ellipse.poly");
  MeshOptions o;
  o.threads = 1;
  const QuadMesh m = quadsplit::mesh(d, o);
  EXPECT_TRUE(quadsplit::check_mesh(m, d).ok());
  const std::vector<double> sj = quadsplit::scaled_jacobians(m);
  EXPECT_LE(std::count_if(sj.begin(), sj.end(), [](double x) { return x < 0.5; }), 4);
  EXPECT_GE(quadsplit::summarize_quality(m).min_scaled_jacobian, 0.409);
  o.threads = 2;
  const QuadMesh two = quadsplit::mesh(d, o);
  EXPECT_TRUE(quadsplit::testing::same_mesh(two, m));
}

}  // namespace
}  // namespace quadsplit::detail
