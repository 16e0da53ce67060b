// The float judge (src/check/float_judge.*): qmcheck's float64 tests
// replicated, and the repair that nudges free nodes until a mesh passes them.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "check/float_judge.hpp"
#include "geometry/convex_quad.hpp"
#include "quadsplit/quadsplit.hpp"

namespace {

using quadsplit::Point;
using quadsplit::QuadMesh;
using quadsplit::detail::float_judge_count;
using quadsplit::detail::float_judge_repair;
using quadsplit::detail::float_quad_area;
using quadsplit::detail::float_quad_ok;

// A 2 x 2 patch of quads around one free centre node, at (x0, y0), cell h,
// centre moved by (dx, dy): the 8 outer nodes are boundary (input) nodes.
QuadMesh patch(double x0, double y0, double h, double dx, double dy) {
  QuadMesh m;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) m.nodes.push_back({x0 + i * h, y0 + j * h});
  m.nodes[4] = {x0 + h + dx, y0 + h + dy};
  auto id = [](int i, int j) { return static_cast<std::int32_t>(3 * j + i); };
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  const int ring[8][2] = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
  for (int k = 0; k < 8; ++k)
    m.boundary_edges.push_back({id(ring[k][0], ring[k][1]), id(ring[(k + 1) % 8][0], ring[(k + 1) % 8][1]), 0});
  return m;
}

std::uint64_t splitmix(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

TEST(FloatJudge, ShoelaceMatchesHandValuesAwayFromRounding) {
  const std::array<Point, 4> unit{{{0, 0}, {2, 0}, {2, 1}, {0, 1}}};
  EXPECT_EQ(float_quad_area(unit), 2.0);
  EXPECT_TRUE(float_quad_ok(unit));
  const std::array<Point, 4> cw{{{0, 0}, {0, 1}, {2, 1}, {2, 0}}};
  EXPECT_EQ(float_quad_area(cw), -2.0);
  EXPECT_FALSE(float_quad_ok(cw));
  const std::array<Point, 4> dart{{{0, 0}, {2, 0}, {0.5, 0.5}, {0, 2}}};  // reflex corner: area > 0, a corner SJ < 0
  EXPECT_GT(float_quad_area(dart), 0.0);
  EXPECT_FALSE(float_quad_ok(dart));
}

// Quads of area 1e-4 at 10^6: exactly convex (our check passes them), but
// numpy's shoelace on the raw coordinates, whose products are rounded to
// 1.2e-4, says some are not positive. The repair nudges the free centre.
TEST(FloatJudge, ValidQuadWithNonPositiveFloatAreaIsRepaired) {
  std::uint64_t s = 7;
  int failing_meshes = 0, repaired = 0;
  for (int trial = 0; trial < 400 && failing_meshes < 20; ++trial) {
    const double jx = static_cast<double>(splitmix(s) % 1000) * 1e-6, jy = static_cast<double>(splitmix(s) % 1000) * 1e-6;
    QuadMesh m = patch(1e6 + 0.125, 1e6 - 0.375, 0.01, jx, jy);
    ASSERT_TRUE(quadsplit::check_mesh(m).ok());
    const auto before = float_judge_count(m);
    if (before.bad_quads_before == 0) continue;
    ++failing_meshes;
    // The failing quad is exactly counter-clockwise and convex.
    for (std::size_t q = 0; q < m.quads.size(); ++q) {
      const auto p = quadsplit::quad_points(m, q);
      EXPECT_TRUE(quadsplit::detail::strictly_convex(p[0], p[1], p[2], p[3]));
    }
    const Point centre = m.nodes[4];
    const auto after = float_judge_repair(m);
    EXPECT_EQ(after.bad_quads_before, before.bad_quads_before);
    EXPECT_TRUE(quadsplit::check_mesh(m).ok());
    for (int k : {0, 1, 2, 3, 5, 6, 7, 8}) EXPECT_EQ(m.nodes[static_cast<std::size_t>(k)].x, patch(1e6 + 0.125, 1e6 - 0.375, 0.01, jx, jy).nodes[static_cast<std::size_t>(k)].x);
    EXPECT_EQ(float_judge_count(m).bad_quads_after, after.bad_quads_after);
    if (after.bad_quads_after == 0) {
      ++repaired;
      EXPECT_GT(after.moves, 0u);
      // Some ulps at most.
      EXPECT_LE(std::fabs(m.nodes[4].x - centre.x), 48 * (std::nextafter(centre.x, 2e6) - centre.x));
      EXPECT_LE(std::fabs(m.nodes[4].y - centre.y), 48 * (std::nextafter(centre.y, 2e6) - centre.y));
    }
  }
  EXPECT_EQ(failing_meshes, 20);
  EXPECT_GE(repaired, 18);
}

TEST(FloatJudge, FixedNodesAreNeverMoved) {
  // Every node on the boundary: a failing quad stays as it is.
  std::uint64_t s = 11;
  for (int trial = 0; trial < 400; ++trial) {
    const double jx = static_cast<double>(splitmix(s) % 1000) * 1e-6;
    QuadMesh m = patch(1e6 + 0.125, 1e6 - 0.375, 0.002, jx * 0.2, 0.0);
    m.quads.resize(1);
    m.boundary_edges = {{0, 1, 0}, {1, 4, 0}, {4, 3, 0}, {3, 0, 0}};
    if (float_judge_count(m).bad_quads_before == 0) continue;
    const std::vector<Point> was = m.nodes;
    const auto r = float_judge_repair(m);
    EXPECT_EQ(r.moves, 0u);
    EXPECT_EQ(r.bad_quads_after, 1u);
    for (std::size_t k = 0; k < was.size(); ++k) EXPECT_TRUE(m.nodes[k].x == was[k].x && m.nodes[k].y == was[k].y);
    return;
  }
  FAIL() << "no failing single quad found";
}

// A node-dense comb at 10^6: mesh() returns a mesh whose raw coordinates pass
// the replica, and the float-judge stage says it moved nodes to get there.
quadsplit::Domain offset_comb(int teeth, double width, double depth, double ox, double oy) {
  quadsplit::Loop loop;
  auto add = [&](double x, double y) { loop.nodes.push_back({x + ox, y + oy}); };
  add(0, 0);
  add(1, 0);
  add(1, 1);
  for (int i = teeth - 1; i >= 0; --i) {
    const double x = (i + 0.5) / teeth;
    add(x + width / 2, 1);
    add(x + width / 2, 1 - depth);
    add(x - width / 2, 1 - depth);
    add(x - width / 2, 1);
  }
  add(0, 1);
  quadsplit::Domain d;
  d.loops.push_back(loop);
  return d;
}

TEST(FloatJudge, OffsetDomainMeshPassesTheReplica) {
  const quadsplit::Domain d = offset_comb(30, 6e-3, 0.5, 1e6, 1e6);
  quadsplit::MeshOptions o;
  o.threads = 1;
  const QuadMesh m = quadsplit::mesh(d, o);
  ASSERT_TRUE(quadsplit::check_mesh(m, d).ok());
  const auto c = float_judge_count(m);
  EXPECT_EQ(c.bad_quads_after, 0u);
  EXPECT_EQ(c.near_after, 0u);
  ASSERT_FALSE(m.stages.empty());
  EXPECT_EQ(m.stages.back().name, "float-judge");
  EXPECT_GT(m.stages.back().moves, 0u);  // else this domain does not test the repair
  o.threads = 2;
  const QuadMesh m2 = quadsplit::mesh(d, o);
  ASSERT_EQ(m2.nodes.size(), m.nodes.size());
  for (std::size_t k = 0; k < m.nodes.size(); ++k)
    EXPECT_TRUE(m.nodes[k].x == m2.nodes[k].x && m.nodes[k].y == m2.nodes[k].y) << k;
}

TEST(FloatJudge, CleanMeshIsUntouched) {
  QuadMesh m = patch(0.0, 0.0, 1.0, 0.1, -0.05);
  const std::vector<Point> was = m.nodes;
  const auto r = float_judge_repair(m);
  EXPECT_EQ(r.bad_quads_before, 0u);
  EXPECT_EQ(r.near_before, 0u);
  EXPECT_EQ(r.moves, 0u);
  for (std::size_t k = 0; k < was.size(); ++k) EXPECT_TRUE(m.nodes[k].x == was[k].x && m.nodes[k].y == was[k].y);
}

}  // namespace
