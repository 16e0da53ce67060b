// The 6-node leaves of a needle creek: a poor 4-1-1 patch against the simple
// patch whose poor corners can still move (docs/quality.md, "Session 9
// (qual9a)").

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "quadsplit/quadsplit.hpp"
#include "split/six_node.hpp"
#include "support/quad_mesh_checks.hpp"

namespace {

using quadsplit::Point;
using quadsplit::detail::resolve_six_node_loop;
using quadsplit::detail::resolve_six_node_loop_cached;

// A needle triangle from a creek (a leaf of ec_water_huge's splitting, moved
// to the origin): corners of 38, 5 and 138 degrees, and three line nodes on
// its short side, bent up by 1e-3 so that they are (barely) convex corners.
std::array<Point, 6> needle_leaf() {
  return {{{13.0, 0.0}, {0.0, 10.0}, {11.0, 0.0}, {11.482, -1e-3}, {11.976, -1.3e-3}, {12.482, -1e-3}}};
}

double loop_area(const std::array<Point, 6>& p) {
  double a = 0;
  for (int i = 0; i < 6; ++i) a += p[i].x * p[(i + 1) % 6].y - p[(i + 1) % 6].x * p[i].y;
  return 0.5 * a;
}

TEST(SixNodeChoice, NeedleLeafKeepsTheSimplePatchWhereItsCornersCanMove) {
  const auto p = needle_leaf();
  ASSERT_GT(loop_area(p), 0.0);
  // Without node flags (and with every node fixed): the highest minimum, the
  // 4-1-1 patch (six new points, eight quads).
  const auto best = resolve_six_node_loop(p, 0.0);
  ASSERT_TRUE(best.has_value());
  EXPECT_EQ(best->quads.size(), 8u);
  EXPECT_LT(best->min_quality, quadsplit::detail::kSplitThroughGood);
  const std::array<bool, 6> all_fixed{true, true, true, true, true, true};
  const auto fixed = resolve_six_node_loop(p, 0.0, all_fixed);
  ASSERT_TRUE(fixed.has_value());
  EXPECT_EQ(fixed->quads.size(), 8u);
  // The three line nodes can move: the simple patch, fewer quads and new
  // points, its minimum lower (at those nodes, which the smoothing moves).
  const std::array<bool, 6> corners_fixed{true, true, true, false, false, false};
  const auto lean = resolve_six_node_loop(p, 0.0, corners_fixed);
  ASSERT_TRUE(lean.has_value());
  EXPECT_LT(lean->quads.size(), 8u);
  EXPECT_LT(lean->new_points.size(), 6u);
  EXPECT_LT(lean->min_quality, best->min_quality);
  // The cached calls give the same choices, in either order.
  EXPECT_EQ(resolve_six_node_loop_cached(p, 0.0, corners_fixed)->quads.size(), lean->quads.size());
  EXPECT_EQ(resolve_six_node_loop_cached(p, 0.0)->quads.size(), 8u);
  EXPECT_EQ(resolve_six_node_loop_cached(p, 0.0, all_fixed)->quads.size(), 8u);
  EXPECT_EQ(resolve_six_node_loop_cached(p, 0.0, corners_fixed)->quads.size(), lean->quads.size());
}

TEST(SixNodeChoice, GoodLeavesIgnoreTheFlags) {
  // A regular hexagon and a 2 x 1 rectangle with a node on each long side:
  // simple patches above the hopeless limit, whatever can move.
  const std::array<Point, 6> hex{{{1, 0}, {0.5, 0.866}, {-0.5, 0.866}, {-1, 0}, {-0.5, -0.866}, {0.5, -0.866}}};
  const std::array<Point, 6> rect{{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {0, 1}}};
  const std::array<bool, 6> none{};
  for (const auto& p : {hex, rect}) {
    const auto a = resolve_six_node_loop(p, 0.0);
    const auto b = resolve_six_node_loop(p, 0.0, none);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->quads.size(), b->quads.size());
    EXPECT_EQ(a->min_quality, b->min_quality);
  }
}

// Quads outside 30-150 degrees that touch no boundary node whose quads fill
// less than 90 degrees (as scripts/angle-violations.py judges).
int bad_quads(const quadsplit::QuadMesh& m) {
  const std::size_t n = m.nodes.size();
  std::vector<double> angle_sum(n, 0.0);
  std::map<std::pair<int, int>, int> edge_use;
  std::vector<std::array<double, 4>> angles(m.quads.size());
  for (std::size_t q = 0; q < m.quads.size(); ++q) {
    const auto& quad = m.quads[q];
    for (int k = 0; k < 4; ++k) {
      const Point& a = m.nodes[quad[(k + 3) % 4]];
      const Point& b = m.nodes[quad[k]];
      const Point& c = m.nodes[quad[(k + 1) % 4]];
      const double ux = c.x - b.x, uy = c.y - b.y, vx = a.x - b.x, vy = a.y - b.y;
      double t = std::atan2(ux * vy - uy * vx, ux * vx + uy * vy) * 180.0 / 3.14159265358979323846;
      if (t < 0) t += 360.0;
      angles[q][k] = t;
      angle_sum[quad[k]] += t;
      const int u = quad[k], v = quad[(k + 1) % 4];
      ++edge_use[{std::min(u, v), std::max(u, v)}];
    }
  }
  std::vector<bool> boundary(n, false);
  for (const auto& [e, uses] : edge_use)
    if (uses == 1) boundary[e.first] = boundary[e.second] = true;
  int bad = 0;
  for (std::size_t q = 0; q < m.quads.size(); ++q) {
    bool sharp = false, out = false;
    for (int k = 0; k < 4; ++k) {
      const int v = m.quads[q][k];
      sharp = sharp || (boundary[v] && angle_sum[v] < 90.0);
      out = out || angles[q][k] < 30.0 || angles[q][k] > 150.0;
    }
    bad += !sharp && out ? 1 : 0;
  }
  return bad;
}

TEST(SixNodeChoice, NeedleCreeksGetFewerBadQuads) {
  const quadsplit::Domain d =
      quadsplit::read_poly(std::string(QUADSPLIT_TEST_DATA) + "/quality/needle_creeks.poly");
  quadsplit::MeshOptions o;
  o.threads = 1;
  const quadsplit::QuadMesh m = quadsplit::mesh(d, o);
  ASSERT_TRUE(quadsplit::check_mesh(m, d).ok());
  // Before the choice: 187 quads, 87 bad, min SJ 0.043, 29 % irregular; now
  // 150 quads, 44 bad, min SJ 0.068.
  EXPECT_LE(bad_quads(m), 60);
  EXPECT_GT(quadsplit::summarize_quality(m).min_scaled_jacobian, 0.05);
  o.threads = 2;
  EXPECT_TRUE(quadsplit::testing::same_mesh(m, quadsplit::mesh(d, o)));
}

}  // namespace
