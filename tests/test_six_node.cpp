// Tests of resolve_six_node_loop on each of the paper's 6-node categories,
// under every rotation of the node order, mirroring, scaling and offsets:
// the patch must be strictly convex quads that tile the loop exactly.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "geometry/convex_quad.hpp"
#include "geometry/predicates.hpp"
#include "quadsplit/quality.hpp"
#include "split/six_node.hpp"

namespace quadsplit::detail {
namespace {

using Loop6 = std::array<Point, 6>;

struct Category {
  std::string name;
  Loop6 loop;         // counter-clockwise
  int quads;          // expected number of quads of the best patch (-1: any)
  int new_points;     // and of new interior points
};

const double kS3 = std::sqrt(3.0);

std::vector<Category> categories() {
  return {
      // Rectangle 2 x 1, one node in the middle of each long side: one cut, two squares.
      {"2-1-2-1", {{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {0, 1}}}, 2, 0},
      // Convex pentagon with one side split: one cut from the split node.
      {"2-1-1-1-1", {{{0, 0}, {1, 0}, {2, 0}, {2.6, 1.2}, {1, 2}, {-0.6, 1.2}}}, 2, 0},
      // Convex (irregular) hexagon: one cut is valid at every rotation, but
      // two interior nodes give better quads here; either is right.
      {"1-1-1-1-1-1", {{{0, 0}, {2, -0.2}, {3, 1}, {2.2, 2.1}, {0.1, 2}, {-0.9, 0.9}}}, -1, -1},
      // Equilateral triangle with its mid-side nodes: a centre node.
      {"2-2-2", {{{0, 0}, {1, 0}, {2, 0}, {1.5, kS3 / 2}, {1, kS3}, {0.5, kS3 / 2}}}, 3, 1},
      // Square with two adjacent sides split: a centre node.
      {"2-2-1-1", {{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {0, 2}}}, 3, 1},
      // Rectangle 3 x 1 with two extra nodes on one long side: two interior nodes.
      {"3-1-1-1", {{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {0, 1}}}, 4, 2},
      // Triangle, 3 edges on one side and 2 on another.
      {"3-2-1", {{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {2, 1.25}, {1, 2.5}}}, 4, 2},
      // Triangle with 3 nodes on one side: split through into two 6-node loops.
      {"4-1-1", {{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {2, 3}}}, -1, -1},
  };
}

double loop_area(const Loop6& p) {
  // Relative to the first node: offsets cost no precision.
  const long double ox = p[0].x, oy = p[0].y;
  long double a = 0;
  for (int i = 0; i < 6; ++i) {
    const Point& u = p[i];
    const Point& v = p[(i + 1) % 6];
    a += (u.x - ox) * (v.y - oy) - (u.y - oy) * (v.x - ox);
  }
  return static_cast<double>(a / 2);
}

double quad_area(const std::array<Point, 4>& q) {
  // Relative to the first corner, to keep offsets from costing precision.
  const double ox = q[0].x, oy = q[0].y;
  double a = 0;
  for (int i = 0; i < 4; ++i) {
    const Point& u = q[i];
    const Point& v = q[(i + 1) % 4];
    a += (u.x - ox) * (v.y - oy) - (u.y - oy) * (v.x - ox);
  }
  return a / 2;
}

/// Exact: q inside the counter-clockwise loop and on none of its edges.
bool strictly_inside(const Loop6& p, const Point& q) {
  int winding = 0;
  for (int i = 0; i < 6; ++i) {
    const Point& u = p[i];
    const Point& v = p[(i + 1) % 6];
    if (on_segment(q, u, v)) return false;
    if (u.y <= q.y && q.y < v.y && orient2d(u, v, q) > 0) ++winding;
    if (v.y <= q.y && q.y < u.y && orient2d(u, v, q) < 0) --winding;
  }
  return winding == 1;
}

/// Checks that `patch` tiles the counter-clockwise, weakly convex loop `p`.
void expect_valid_patch(const Loop6& p, const SixNodePatch& patch, double clearance = 0.0) {
  const int np = 6 + static_cast<int>(patch.new_points.size());
  auto at = [&](int i) -> const Point& { return i < 6 ? p[i] : patch.new_points[i - 6]; };
  ASSERT_FALSE(patch.quads.empty());
  std::vector<int> used(np, 0);
  double area = 0.0, worst = 2.0;
  std::map<std::pair<int, int>, int> directed;
  for (const auto& q : patch.quads) {
    for (int i : q) {
      ASSERT_GE(i, 0);
      ASSERT_LT(i, np);
      ++used[i];
    }
    const std::array<Point, 4> pts{at(q[0]), at(q[1]), at(q[2]), at(q[3])};
    for (int k = 0; k < 4; ++k) {
      EXPECT_GT(orient2d(pts[(k + 3) % 4], pts[k], pts[(k + 1) % 4]), 0) << "corner " << k << " of a quad";
      ++directed[{q[k], q[(k + 1) % 4]}];
    }
    EXPECT_TRUE(strictly_convex(pts[0], pts[1], pts[2], pts[3]));
    EXPECT_GT(quad_clearance(pts[0], pts[1], pts[2], pts[3]), clearance);
    area += quad_area(pts);
    worst = std::min(worst, scaled_jacobian(pts));
  }
  for (int i = 0; i < np; ++i) EXPECT_GT(used[i], 0) << "point " << i << " unused";
  const double expect = loop_area(p);
  EXPECT_NEAR(area, expect, 1e-9 * std::fabs(expect));
  EXPECT_NEAR(patch.min_quality, worst, 1e-12);
  // Each loop edge once, forwards, never backwards; every other edge twice,
  // once each way.
  for (int i = 0; i < 6; ++i) {
    const int j = (i + 1) % 6;
    const std::pair<int, int> fwd{i, j}, back{j, i};
    EXPECT_EQ(directed.count(fwd), 1u) << "loop edge " << i;
    EXPECT_EQ(directed.count(back), 0u) << "loop edge " << i << " reversed";
  }
  for (const auto& [e, count] : directed) {
    EXPECT_EQ(count, 1) << "edge " << e.first << "-" << e.second << " used twice the same way";
    const bool loop_edge = e.first < 6 && e.second < 6 && (e.second == (e.first + 1) % 6);
    const std::pair<int, int> back{e.second, e.first};
    if (!loop_edge) {
      EXPECT_EQ(directed.count(back), 1u) << "edge " << e.first << "-" << e.second;
    }
  }
  // New points strictly inside.
  for (const Point& q : patch.new_points) EXPECT_TRUE(strictly_inside(p, q)) << q.x << ", " << q.y;
}

Loop6 rotate(const Loop6& p, int r) {
  Loop6 q;
  for (int i = 0; i < 6; ++i) q[i] = p[(i + r) % 6];
  return q;
}

Loop6 mirror(const Loop6& p) {
  Loop6 q;
  for (int i = 0; i < 6; ++i) q[i] = {-p[5 - i].x, p[5 - i].y};  // reversed: still counter-clockwise
  return q;
}

Loop6 transform(const Loop6& p, double scale, double offset) {
  Loop6 q;
  for (int i = 0; i < 6; ++i) q[i] = {p[i].x * scale + offset, p[i].y * scale + offset};
  return q;
}

TEST(SixNode, CategoriesInEveryPose) {
  for (const Category& c : categories()) {
    ASSERT_GT(loop_area(c.loop), 0) << c.name;
    for (bool mirrored : {false, true}) {
      for (const auto& [scale, offset] : std::vector<std::pair<double, double>>{
               {1.0, 0.0}, {1e-6, 0.0}, {1e6, 0.0}, {1.0, 1e6}, {1e-6, 1.0}, {1e6, -1e6}}) {
        for (int r = 0; r < 6; ++r) {
          const Loop6 p = rotate(transform(mirrored ? mirror(c.loop) : c.loop, scale, offset), r);
          SCOPED_TRACE(::testing::Message() << c.name << (mirrored ? " mirrored" : "") << " scale " << scale
                                            << " offset " << offset << " rotation " << r);
          const auto patch = resolve_six_node_loop(p, 0.0);
          ASSERT_TRUE(patch.has_value());
          expect_valid_patch(p, *patch);
          if (c.quads > 0) {
            EXPECT_EQ(static_cast<int>(patch->quads.size()), c.quads);
            EXPECT_EQ(static_cast<int>(patch->new_points.size()), c.new_points);
          }
        }
      }
    }
  }
}

TEST(SixNode, NonConvexLoops) {
  // L shape: the cut from the reflex node to the far corner gives two quads.
  const Loop6 ell{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}};
  // Chevron / arrowhead with a notch.
  const Loop6 chevron{{{0, 0}, {2, 1}, {4, 0}, {4, 1.5}, {2, 2.5}, {0, 1.5}}};
  for (const Loop6& base : {ell, chevron}) {
    for (int r = 0; r < 6; ++r) {
      const Loop6 p = rotate(base, r);
      SCOPED_TRACE(::testing::Message() << "rotation " << r);
      const auto patch = resolve_six_node_loop(p, 0.0);
      ASSERT_TRUE(patch.has_value());
      expect_valid_patch(p, *patch);
    }
  }
  const Loop6 inside_check{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}};
  EXPECT_TRUE(strictly_inside(inside_check, {0.5, 0.5}));
  EXPECT_FALSE(strictly_inside(inside_check, {1.5, 1.5}));
  EXPECT_FALSE(strictly_inside(inside_check, {1, 1.5}));
  EXPECT_FALSE(strictly_inside(inside_check, {0, 1}));
}

TEST(SixNode, BestPatchOfTheRectangleIsTwoSquares) {
  const auto patch = resolve_six_node_loop(categories()[0].loop, 0.0);
  ASSERT_TRUE(patch.has_value());
  ASSERT_EQ(patch->quads.size(), 2u);
  EXPECT_NEAR(patch->min_quality, 1.0, 1e-15);
  // The cut joins the two mid-side nodes 1 and 4.
  for (const auto& q : patch->quads) {
    EXPECT_NE(std::find(q.begin(), q.end(), 1), q.end());
    EXPECT_NE(std::find(q.begin(), q.end(), 4), q.end());
  }
}

TEST(SixNode, ClearanceIsHonoured) {
  // A thin 2-1-2-1 rectangle, 2 x 0.01.
  const Loop6 thin{{{0, 0}, {1, 0}, {2, 0}, {2, 0.01}, {1, 0.01}, {0, 0.01}}};
  const auto ok = resolve_six_node_loop(thin, 0.0);
  ASSERT_TRUE(ok.has_value());
  expect_valid_patch(thin, *ok);
  const auto still_ok = resolve_six_node_loop(thin, 0.005);
  ASSERT_TRUE(still_ok.has_value());
  expect_valid_patch(thin, *still_ok, 0.005);
  EXPECT_FALSE(resolve_six_node_loop(thin, 0.02).has_value());
}

TEST(SixNode, ImpossibleLoopsGiveNothing) {
  // All six nodes on one line.
  const Loop6 collinear{{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}}};
  EXPECT_FALSE(resolve_six_node_loop(collinear, 0.0).has_value());
  // Out and back along a line (zero area).
  const Loop6 flat{{{0, 0}, {1, 1}, {2, 2}, {3, 3}, {2, 2}, {1, 1}}};
  EXPECT_FALSE(resolve_six_node_loop(flat, 0.0).has_value());
  // Every category given clockwise.
  for (const Category& c : categories()) {
    Loop6 cw;
    for (int i = 0; i < 6; ++i) cw[i] = c.loop[5 - i];
    EXPECT_FALSE(resolve_six_node_loop(cw, 0.0).has_value()) << c.name << " clockwise";
  }
  // A self-intersecting loop (a bow tie with mid-side nodes).
  const Loop6 bow{{{0, 0}, {1, 0.5}, {2, 1}, {2, 0}, {1, 0.5}, {0, 1}}};
  EXPECT_FALSE(resolve_six_node_loop(bow, 0.0).has_value());
}

}  // namespace
}  // namespace quadsplit::detail

namespace quadsplit::detail {
namespace {

// The top bar of a letter J as the recursion leaves it (p2t_letter_j's and
// tests/data/quality/hook_bar.poly's): a 3200 x 900 box
// whose top, right and left sides are single edges and whose bottom has two
// more nodes (the concave corner of the letter and a node of the split line).
// The table's patterns peak at 0.321 (two interior nodes, a 157 degree corner
// after smoothing); the ring gives every box corner two quads.
TEST(SixNode, LongBoxWithNodesOnOneSideGetsTheRing) {
  const Loop6 bar{{{-1040.0, 2500.0},
                   {-240.0, 2425.0},
                   {560.0, 2350.0},
                   {2160.0, 2350.0},
                   {2160.0, 3245.0},
                   {-1040.0, 3245.0}}};
  for (bool mirrored : {false, true})
    for (int r = 0; r < 6; ++r) {
      const Loop6 p = rotate(mirrored ? mirror(bar) : bar, r);
      SCOPED_TRACE(::testing::Message() << (mirrored ? "mirrored" : "") << " rotation " << r);
      const auto simple = resolve_six_node_loop(p, 0.0);
      ASSERT_TRUE(simple.has_value());
      EXPECT_LT(simple->min_quality, 0.35);
      const auto ring = six_node_ring_patch(p, 0.0, *simple);
      ASSERT_TRUE(ring.has_value());
      expect_valid_patch(p, *ring);
      EXPECT_GT(ring->min_quality, 0.38);
      EXPECT_GT(ring->min_quality, simple->min_quality + kRingMargin);
      EXPECT_EQ(ring->quads.size(), 8u);
      EXPECT_EQ(ring->new_points.size(), 6u);
    }
}

TEST(SixNode, NoRingWhereTheTableIsGood) {
  for (const Category& c : categories()) {
    const auto simple = resolve_six_node_loop(c.loop, 0.0);
    ASSERT_TRUE(simple.has_value()) << c.name;
    if (simple->min_quality >= kRingTryBelow) {
      EXPECT_FALSE(six_node_ring_patch(c.loop, 0.0, *simple).has_value()) << c.name;
    }
  }
}

TEST(SixNode, RingOnlyWhileEnabledOnThisThread) {
  EXPECT_FALSE(six_node_ring_enabled());
  {
    const RingSixNodeLeaves ring;
    EXPECT_TRUE(six_node_ring_enabled());
    {
      const RingSixNodeLeaves nested;
      EXPECT_TRUE(six_node_ring_enabled());
    }
    EXPECT_TRUE(six_node_ring_enabled());
  }
  EXPECT_FALSE(six_node_ring_enabled());
}

}  // namespace
}  // namespace quadsplit::detail
