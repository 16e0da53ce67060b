// Tests of the split-line admissibility rule (split/split_admissibility.hpp)
// and a regression domain on which lines passing a hole vertex at a few
// micro-units cut a cascade of slivers.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "quadsplit/quadsplit.hpp"
#include "split/split_admissibility.hpp"

namespace quadsplit::detail {
namespace {

constexpr double kPi = std::numbers::pi;

// Interior angles of a counter-clockwise loop, in (0, 2pi].
std::vector<double> interior_angles(const std::vector<Point>& p) {
  const std::size_t n = p.size();
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Point& a = p[(k + n - 1) % n];
    const Point& b = p[(k + 1) % n];
    double v = std::atan2(a.y - p[k].y, a.x - p[k].x) - std::atan2(b.y - p[k].y, b.x - p[k].x);
    while (v <= 0) v += 2 * kPi;
    while (v > 2 * kPi) v -= 2 * kPi;
    t[k] = v;
  }
  return t;
}

// A 4 x 2 rectangle with nodes every unit (12 nodes, counter-clockwise from
// the origin): the middle line from (2,0) (occurrence 2) to (2,2)
// (occurrence 8) with one node.
std::vector<Point> rectangle() {
  return {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {4, 1}, {4, 2}, {3, 2}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
}

TEST(SplitAdmissibility, CleanMiddleLineIsAdmissible) {
  const std::vector<Point> p = rectangle();
  EXPECT_TRUE(split_line_admissible(p, interior_angles(p), 2, 8, 1));
  EXPECT_TRUE(split_line_admissible(p, interior_angles(p), 5, 11, 3));  // (4,1)-(0,1)
}

TEST(SplitAdmissibility, LinePassingANodeClosely) {
  // The top middle node moved down to (2,1.02): the line from (4,1) to
  // (0,1) passes it at 0.02, a tenth of what the rule wants (0.2 x the
  // line's spacing 1).
  std::vector<Point> p = rectangle();
  p[8] = {2, 1.02};
  EXPECT_FALSE(split_line_admissible(p, interior_angles(p), 5, 11, 3));
  p[8] = {2, 1.5};  // half a unit away: fine
  EXPECT_TRUE(split_line_admissible(p, interior_angles(p), 5, 11, 3));
}

TEST(SplitAdmissibility, TinyAngleAtAnEnd) {
  // From (1,0) to (4,0.3): 5.7 degrees above the bottom side at (1,0).
  std::vector<Point> p = rectangle();
  p[5] = {4, 0.3};
  EXPECT_FALSE(split_line_admissible(p, interior_angles(p), 1, 5, 1));
  // From (1,0) to (4,1) (18 degrees): admissible.
  p[5] = {4, 1};
  EXPECT_TRUE(split_line_admissible(p, interior_angles(p), 1, 5, 1));
}

TEST(SplitAdmissibility, SharpCornerNeedsOnlyAShareOfItsAngle) {
  // A 12-degree wedge: a line from its tip can make at most 6 degrees with
  // each side, below the 10-degree limit, but a third of the corner is enough.
  const double t = 12.0 * kPi / 180.0;
  std::vector<Point> p = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3 * std::cos(t), 3 * std::sin(t)},
                          {2 * std::cos(t), 2 * std::sin(t)}, {std::cos(t), std::sin(t)}};
  // Tip (occurrence 0) to the middle of the far side: 6 degrees each way.
  p.insert(p.begin() + 4, {(3 + 3 * std::cos(t)) / 2, 3 * std::sin(t) / 2});
  const std::vector<double> th = interior_angles(p);
  EXPECT_TRUE(split_line_admissible(p, th, 0, 4, 1));
  // Tip to a far node 1 degree off the bottom side: below a third of the
  // corner (judged by the angle rule alone: no node clearance).
  std::vector<Point> q = p;
  q[4] = {(3 + 3 * std::cos(t)) / 2, (3 + 3 * std::cos(t)) / 2 * std::tan(kPi / 180.0)};
  const Admissibility angle_only{.node_clearance = 0.0};
  EXPECT_TRUE(split_line_admissible(p, th, 0, 4, 1, angle_only));
  EXPECT_FALSE(split_line_admissible(q, interior_angles(q), 0, 4, 1, angle_only));
}

TEST(SplitAdmissibility, NodeBetweenLongEdgesNeedsClearanceOfItsEdges) {
  // The rectangle without the top nodes (3,2) and (1,2): its top middle node
  // dips to (2,1.3) between two edges of length 2.1. The line from (4,1) to
  // (0,1) (spacing 1) passes it at 0.3: more than a fifth of the spacing
  // (what the rule asked before), but a thin strip as long as those edges.
  std::vector<Point> p = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {4, 1}, {4, 2}, {2, 1.3}, {0, 2}, {0, 1}};
  EXPECT_FALSE(split_line_admissible(p, interior_angles(p), 5, 9, 3));
  // At 0.6 below the top it keeps a fifth of its (reflex-scaled) edges.
  p[7] = {2, 1.6};
  EXPECT_TRUE(split_line_admissible(p, interior_angles(p), 5, 9, 3));
  // The same node as a bump of the bottom side, below the line.
  std::vector<Point> q = {{0, 0}, {2, 0.7}, {4, 0}, {4, 1}, {4, 2}, {3, 2}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
  // Line (4,1)-(0,1) passes (2,0.7) at 0.3 < 0.2 x 2.1: refused.
  EXPECT_FALSE(split_line_admissible(q, interior_angles(q), 3, 9, 3));
  q[1] = {2, 0.4};  // 0.6 away, more than 0.2 x 2.04
  EXPECT_TRUE(split_line_admissible(q, interior_angles(q), 3, 9, 3));
}

TEST(SplitAdmissibility, LineAlongASideCutsNoStrip) {
  // A 6 x 2 rectangle with unit nodes and a node a quarter up each short
  // side: the line between those two (spacing 1) runs along the bottom at
  // 0.25, more than the single-node clearance (0.2 x 1) from each bottom
  // node, but a strip a quarter as thick as its edges (the row of slivers
  // along a straight side of gmsh_stator's teeth).
  std::vector<Point> p = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}, {6, 0}, {6, 0.25}, {6, 1},
                          {6, 2}, {5, 2}, {4, 2}, {3, 2}, {2, 2}, {1, 2}, {0, 2}, {0, 1}, {0, 0.25}};
  EXPECT_FALSE(split_line_admissible(p, interior_angles(p), 7, 17, 5));
  const Admissibility nodes_only{.strip_clearance = 0.0};
  EXPECT_TRUE(split_line_admissible(p, interior_angles(p), 7, 17, 5, nodes_only));
  // Only one bottom node that close (its neighbours 0.35 from the line, the
  // next ones 0.75): a bump, not a strip.
  for (int k : {2, 4}) p[k].y = -0.1;
  for (int k : {1, 5}) p[k].y = -0.5;
  const Admissibility strip{.node_clearance = 0.1, .strip_clearance = 0.3};
  EXPECT_TRUE(split_line_admissible(p, interior_angles(p), 7, 17, 5, strip));
  p[2].y = 0.0;  // a second node at 0.25, next to the first
  EXPECT_FALSE(split_line_admissible(p, interior_angles(p), 7, 17, 5, strip));
}

// A 12 x 4 rectangle whose bottom is fine (edges 0.5) and whose other sides
// are coarse (edges 2): a line across with the coarse spacing must keep away
// from the fine bottom. Counter-clockwise from (0,0): bottom 0..23 (x = 0.5
// k), 24 (12,0), 25 (12,2), top 26..32 (x = 12, 10, ..., 0), 33 (0,2).
std::vector<Point> fine_bottom_box() {
  std::vector<Point> p;
  for (int k = 0; k < 24; ++k) p.push_back({0.5 * k, 0});
  p.push_back({12, 0});
  p.push_back({12, 2});
  for (int x = 12; x >= 0; x -= 2) p.push_back({static_cast<double>(x), 4});
  p.push_back({0, 2});
  return p;
}

TEST(SplitAdmissibility, CoarseLineKeepsAwayFromAFineSide) {
  const std::vector<Point> p = fine_bottom_box();
  const std::vector<double> t = interior_angles(p);
  const int left = static_cast<int>(p.size()) - 1, right = 25;  // (0,2) and (12,2)
  ASSERT_EQ(p[right].x, 12.0);
  ASSERT_EQ(p[right].y, 2.0);
  // (0,2)-(12,2) with 5 nodes: spacing 2, the fine bottom nodes 2 away
  // (2 <= 0.5 + 2 x 2): admissible with the grading.
  EXPECT_TRUE(split_line_admissible(p, t, right, left, 5, kGradedAdmissibility));
  // The same ends moved down to 0.5 above the bottom: spacing 2 is more
  // than 3 x 0.5 and more than 0.5 + 2 x 0.5. Refused with the grading, but
  // the old rule lets it pass (0.5 > 0.2 x 0.5 from every bottom node).
  std::vector<Point> q = p;
  q[left] = {0, 0.5};
  q[right] = {12, 0.5};
  const std::vector<double> tq = interior_angles(q);
  EXPECT_FALSE(split_line_admissible(q, tq, right, left, 5, kGradedAdmissibility));
  EXPECT_TRUE(split_line_admissible(q, tq, right, left, 5));
  // With 23 nodes the line is as fine as the bottom: admissible again.
  EXPECT_TRUE(split_line_admissible(q, tq, right, left, 23, kGradedAdmissibility));
  // A uniform mesh never meets the rule: the unit rectangle's lines.
  const std::vector<Point> r = rectangle();
  EXPECT_TRUE(split_line_admissible(r, interior_angles(r), 5, 11, 3, kGradedAdmissibility));
  EXPECT_TRUE(split_line_admissible(r, interior_angles(r), 2, 8, 1, kGradedAdmissibility));
}

// A line with more than 4 nodes is graded only against nodes closer than
// 3 of their edges. A 24 x 4 box with a fine bottom (edges 0.5): the line
// 1.6 above it with 5 nodes (spacing 4, above 3 x 0.5 and 0.5 + 2 x 1.6)
// is admitted, 1.0 above it refused; with 4 nodes (a short coarse chord,
// spacing 4.8) the far bottom still counts. Refusing long lines for a fine
// coast further away graded jig_us48's whole interior down (2.2x quads).
TEST(SplitAdmissibility, LongLinesIgnoreFarFineNodes) {
  auto box = [](double y) {
    std::vector<Point> p;
    for (int k = 0; k < 48; ++k) p.push_back({0.5 * k, 0});
    p.push_back({24, 0});
    p.push_back({24, y});  // 49
    for (int x = 24; x >= 0; x -= 2) p.push_back({static_cast<double>(x), 4});
    p.push_back({0, y});  // 63
    return p;
  };
  const std::vector<Point> far = box(1.6), near = box(1.0);
  ASSERT_EQ(far.size(), 64u);
  EXPECT_TRUE(split_line_admissible(far, interior_angles(far), 49, 63, 5, kGradedAdmissibility));
  EXPECT_FALSE(split_line_admissible(far, interior_angles(far), 49, 63, 4, kGradedAdmissibility));
  EXPECT_TRUE(split_line_admissible(far, interior_angles(far), 49, 63, 4));
  EXPECT_FALSE(split_line_admissible(near, interior_angles(near), 49, 63, 5, kGradedAdmissibility));
  EXPECT_TRUE(split_line_admissible(near, interior_angles(near), 49, 63, 5));
}

// The grading leaves loops of at most 12 nodes alone (the recursion's last
// small loops have few lines left; refusing them gave gmsh_many_holes a
// fan with a 9 degree corner). A 10 x 1 box with three fine bottom nodes
// (edges 0.3): the chord without nodes at y = 0.5 is admitted in the
// 9-node loop and refused in the same box with 13 nodes.
TEST(SplitAdmissibility, GradingLeavesSmallLoopsAlone) {
  const std::vector<Point> small = {{0, 0},  {4.7, 0}, {5, 0},  {5.3, 0}, {10, 0},
                                    {10, 0.5}, {10, 1},  {0, 1}, {0, 0.5}};
  EXPECT_TRUE(split_line_admissible(small, interior_angles(small), 5, 8, 0, kGradedAdmissibility));
  const std::vector<Point> big = {{0, 0},   {4.1, 0}, {4.4, 0}, {4.7, 0}, {5, 0},  {5.3, 0}, {5.6, 0},
                                  {5.9, 0}, {10, 0},  {10, 0.5}, {10, 1},  {0, 1}, {0, 0.5}};
  EXPECT_FALSE(split_line_admissible(big, interior_angles(big), 9, 12, 0, kGradedAdmissibility));
  EXPECT_TRUE(split_line_admissible(big, interior_angles(big), 9, 12, 0));
}

}  // namespace
}  // namespace quadsplit::detail

namespace {

// Two inputs whose minimum scaled Jacobian had fallen from about 0.6 to
// 0.31 and 0.43 (docs/paper.md): in two_holes a line passed the round
// hole's rightmost node at 0.0057, a fifth of its node spacing but a
// fourteenth of the hole's 0.08 edges; in the refined polygon a line passed
// a leader's free end (interior angle 360 degrees) at 0.035.
TEST(SplitAdmissibility, NoSliverStripAlongLongOrReflexNodes) {
  const std::string examples = std::string(QUADSPLIT_TEST_DATA) + "/../../";
  const quadsplit::Domain two_holes = quadsplit::read_domain(examples + "examples/two_holes.json", 0.0253);
  const quadsplit::QuadMesh a = quadsplit::mesh(two_holes);
  ASSERT_TRUE(quadsplit::check_mesh(a, two_holes).ok());
  EXPECT_GT(quadsplit::summarize_quality(a).min_scaled_jacobian, 0.6);  // was 0.31
  const quadsplit::Domain polygon = quadsplit::read_domain(examples + "bench/paper/refined_polygon.json");
  const quadsplit::QuadMesh b = quadsplit::mesh(polygon);
  ASSERT_TRUE(quadsplit::check_mesh(b, polygon).ok());
  EXPECT_GT(quadsplit::summarize_quality(b).min_scaled_jacobian, 0.6);  // was 0.43
}

// Unit square with 18 edges a side and two hexagonal holes, coordinates
// rounded to four decimals (the double_hex domain of J. Borggaard as
// distributed with Triangle): the left vertex of the second hole lies on
// x = 0.5, where the lines from the rounded square nodes pass it at 4e-6,
// and the recursion used to cut a cascade of slivers into the gap (raw
// minimum scaled Jacobian 4e-5, a node with 25 quads).
quadsplit::Domain double_hex() {
  quadsplit::Domain d;
  quadsplit::Loop outer;
  const int n = 18;
  auto r = [](double v) { return std::round(v * 1e4) / 1e4; };
  for (int i = 0; i < n; ++i) outer.nodes.push_back({r(double(i) / n), 0.0});
  for (int i = 0; i < n; ++i) outer.nodes.push_back({1.0, r(double(i) / n)});
  for (int i = 0; i < n; ++i) outer.nodes.push_back({r(1.0 - double(i) / n), 1.0});
  for (int i = 0; i < n; ++i) outer.nodes.push_back({0.0, r(1.0 - double(i) / n)});
  d.loops.push_back(outer);
  d.loops.push_back({{{0.15, 0.75}, {0.1752, 0.7933}, {0.2003, 0.8366}, {0.2503, 0.8363}, {0.3002, 0.836},
                      {0.3251, 0.793}, {0.35, 0.75}, {0.3251, 0.707}, {0.3002, 0.664}, {0.2503, 0.6637},
                      {0.2003, 0.6634}, {0.1752, 0.7067}},
                     {}});
  d.loops.push_back({{{0.5, 0.4}, {0.5252, 0.4433}, {0.5503, 0.4866}, {0.6003, 0.4863}, {0.6502, 0.486},
                      {0.6751, 0.443}, {0.7, 0.4}, {0.6751, 0.357}, {0.6502, 0.314}, {0.6003, 0.3137},
                      {0.5503, 0.3134}, {0.5252, 0.3567}},
                     {}});
  return d;
}

TEST(SplitAdmissibility, NoSliverCascadeAtAHoleVertexOnASplitLine) {
  const quadsplit::Domain d = double_hex();
  quadsplit::MeshOptions raw;
  raw.cleanup = false;
  raw.smooth_sweeps = 0;
  const quadsplit::QuadMesh m = quadsplit::mesh(d, raw);
  ASSERT_TRUE(quadsplit::check_mesh(m, d).ok());
  const quadsplit::QualitySummary q = quadsplit::summarize_quality(m);
  EXPECT_GT(q.min_scaled_jacobian, 0.1);  // was 4e-5
  EXPECT_LT(m.quads.size(), 450u);        // was 705: the cascade's slivers
  const quadsplit::QuadMesh full = quadsplit::mesh(d);
  EXPECT_GT(quadsplit::summarize_quality(full).min_scaled_jacobian, 0.5);  // was 0.000
}

// A coarse box around a fine flap (tests/data/quality/coarse_box_fine_flap.poly,
// our own): a 10 x 10 square with edges of 2 around a thin tilted ellipse
// with edges of 0.04, like gmsh_wing's flap. Lines between the coarse nodes
// passed the flap closely, and the strips between them and the flap were
// filled with fans of lines ending at the few nodes of the coarse line:
// 67 quads outside 30-150 degrees, min SJ 0.203. With the grading rule:
// none, 0.528.
TEST(SplitAdmissibility, CoarseBoxAroundAFineFlapGetsNoFans) {
  const quadsplit::Domain d =
      quadsplit::read_poly(std::string(QUADSPLIT_TEST_DATA) + "/quality/coarse_box_fine_flap.poly");
  quadsplit::MeshOptions o;
  o.threads = 1;
  const quadsplit::QuadMesh m = quadsplit::mesh(d, o);
  ASSERT_TRUE(quadsplit::check_mesh(m, d).ok());
  // No corner of the domain is sharper than 90 degrees: every quad must
  // have its angles within 30-150 degrees, i.e. a scaled Jacobian >= 0.5.
  int bad = 0;
  for (double sj : quadsplit::scaled_jacobians(m)) bad += sj < 0.5 ? 1 : 0;
  EXPECT_EQ(bad, 0);  // was 67
  EXPECT_GT(quadsplit::summarize_quality(m).min_scaled_jacobian, 0.5);  // was 0.203
  o.threads = 2;
  const quadsplit::QuadMesh m2 = quadsplit::mesh(d, o);
  EXPECT_EQ(m.quads, m2.quads);
  ASSERT_EQ(m.nodes.size(), m2.nodes.size());
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    EXPECT_EQ(m.nodes[i].x, m2.nodes[i].x);
    EXPECT_EQ(m.nodes[i].y, m2.nodes[i].y);
  }
}

}  // namespace
