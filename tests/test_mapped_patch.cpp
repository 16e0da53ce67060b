// Tests of the mapped (structured) fill of logical rectangles: what the
// detection accepts and rejects, that the transfinite grid is valid and
// structured, that a grid that would fold is refused (and the loop split
// instead), and the end-to-end effect of MeshOptions::mapped_patches.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <vector>

#include "check/domain_area.hpp"
#include "domain/prepare_domain.hpp"
#include "geometry/convex_quad.hpp"
#include "quadsplit/check.hpp"
#include "quadsplit/mesh.hpp"
#include "quadsplit/quality.hpp"
#include "split/mapped_patch.hpp"
#include "split/recursive_split.hpp"

namespace quadsplit::detail {
namespace {

// A work mesh whose nodes are `loop` (counter-clockwise), as the input
// boundary would be, and the walk 0 .. n-1.
struct LoopMesh {
  WorkMesh work;
  Walk walk;
};

LoopMesh loop_mesh(const std::vector<Point>& loop) {
  LoopMesh m;
  const std::size_t n = loop.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Point& a = loop[k];
    const Point& p = loop[(k + n - 1) % n];
    const Point& q = loop[(k + 1) % n];
    const double h = 0.5 * (std::hypot(a.x - p.x, a.y - p.y) + std::hypot(q.x - a.x, q.y - a.y));
    const NodeId v = m.work.add_node(a, h, true, 4);
    m.work.valence[v] = 2;
    m.walk.push_back(v);
  }
  m.work.clearance = 1e-9;
  return m;
}

// Appends the points of the segment a -> b split into `edges` edges at the
// fractions f(k / edges), without b.
template <class F>
void side(std::vector<Point>& out, Point a, Point b, int edges, F f) {
  for (int k = 0; k < edges; ++k) {
    const double s = f(static_cast<double>(k) / edges);
    out.push_back({a.x + (b.x - a.x) * s, a.y + (b.y - a.y) * s});
  }
}
double uniform(double s) { return s; }

// Rectangle [0, w] x [0, h] with i edges along x and j along y, from (0, 0).
std::vector<Point> rectangle(double w, double h, int i, int j) {
  std::vector<Point> p;
  side(p, {0, 0}, {w, 0}, i, uniform);
  side(p, {w, 0}, {w, h}, j, uniform);
  side(p, {w, h}, {0, h}, i, uniform);
  side(p, {0, h}, {0, 0}, j, uniform);
  return p;
}

// Quarter annulus r in [r0, r1], angle [0, 90 deg]: radial sides of `radial`
// edges, arcs of `arc` edges.
std::vector<Point> annulus_quarter(double r0, double r1, int radial, int arc) {
  std::vector<Point> p;
  side(p, {r0, 0}, {r1, 0}, radial, uniform);
  for (int k = 0; k < arc; ++k) {
    const double t = 0.5 * std::numbers::pi * k / arc;
    p.push_back({r1 * std::cos(t), r1 * std::sin(t)});
  }
  side(p, {0, r1}, {0, r0}, radial, uniform);
  for (int k = arc; k > 0; --k) {
    const double t = 0.5 * std::numbers::pi * k / arc;
    p.push_back({r0 * std::cos(t), r0 * std::sin(t)});
  }
  return p;
}

using checking::signed_area;  // check/domain_area.hpp

// Fills the loop and checks the grid: I * J strictly convex
// counter-clockwise quads covering the loop's area, every new node in
// exactly four quads, the walk's side nodes with one more edge and its
// corners none.
void expect_valid_grid(const std::vector<Point>& loop, int I, int J) {
  LoopMesh m = loop_mesh(loop);
  const std::vector<std::int32_t> valence_before = m.work.valence;
  const std::optional<RectangleSides> sides = detect_rectangle(m.walk, m.work);
  ASSERT_TRUE(sides);
  EXPECT_EQ(std::min(sides->i, sides->j), std::min(I, J));
  EXPECT_EQ(std::max(sides->i, sides->j), std::max(I, J));
  ASSERT_TRUE(fill_mapped_patch(m.walk, m.work));
  const WorkMesh& w = m.work;
  ASSERT_EQ(w.quads.size(), static_cast<std::size_t>(I * J));
  ASSERT_EQ(w.size(), loop.size() + static_cast<std::size_t>((I - 1) * (J - 1)));
  double area = 0;
  std::map<NodeId, int> uses;
  for (const Quad& q : w.quads) {
    EXPECT_TRUE(strictly_convex(w.pts[q[0]], w.pts[q[1]], w.pts[q[2]], w.pts[q[3]]));
    EXPECT_GE(scaled_jacobian({w.pts[q[0]], w.pts[q[1]], w.pts[q[2]], w.pts[q[3]]}), kMinPatchScaledJacobian);
    area += 0.5 * (cross3(w.pts[q[0]], w.pts[q[1]], w.pts[q[2]]) + cross3(w.pts[q[0]], w.pts[q[2]], w.pts[q[3]]));
    for (NodeId v : q) ++uses[v];
  }
  EXPECT_NEAR(area, signed_area(loop), 1e-9 * std::fabs(signed_area(loop)));
  for (NodeId v = static_cast<NodeId>(loop.size()); v < static_cast<NodeId>(w.size()); ++v) {
    EXPECT_EQ(uses[v], 4) << "node " << v;
    EXPECT_EQ(w.valence[v], 4);
    EXPECT_FALSE(w.fixed[v]);
    EXPECT_GT(w.spacing[v], 0.0);
  }
  int corners = 0;
  for (NodeId v = 0; v < static_cast<NodeId>(loop.size()); ++v) {
    const int added = w.valence[v] - valence_before[v];
    EXPECT_EQ(added, uses[v] - 1) << "node " << v;  // a boundary node in k quads has k - 1 inner edges
    corners += uses[v] == 1;
  }
  EXPECT_EQ(corners, 4);
}

TEST(MappedPatch, AcceptsARectangleFromAnyStart) {
  std::vector<Point> loop = rectangle(20, 14, 20, 14);
  for (int start = 0; start < static_cast<int>(loop.size()); ++start) {
    std::vector<Point> turned(loop.begin() + start, loop.end());
    turned.insert(turned.end(), loop.begin(), loop.begin() + start);
    expect_valid_grid(turned, 20, 14);
  }
}

TEST(MappedPatch, SquareGridIsExact) {
  LoopMesh m = loop_mesh(rectangle(16, 16, 16, 16));
  ASSERT_TRUE(fill_mapped_patch(m.walk, m.work));
  for (NodeId v = 64; v < static_cast<NodeId>(m.work.size()); ++v) {
    const Point p = m.work.pts[v];
    EXPECT_NEAR(p.x, std::round(p.x), 1e-12);
    EXPECT_NEAR(p.y, std::round(p.y), 1e-12);
  }
}

TEST(MappedPatch, AcceptsAGradedRectangleAndKeepsItsGrading) {
  // x spacing grows geometrically on both long sides: the grid columns are
  // the sides' own x positions (arc-length parameters, not uniform ones).
  auto graded = [](double s) { return (std::pow(1.15, 24 * s) - 1) / (std::pow(1.15, 24) - 1); };
  std::vector<Point> p;
  side(p, {0, 0}, {12, 0}, 24, graded);
  side(p, {12, 0}, {12, 4}, 8, uniform);
  side(p, {12, 4}, {0, 4}, 24, [&](double s) { return 1 - graded(1 - s); });
  side(p, {0, 4}, {0, 0}, 8, uniform);
  expect_valid_grid(p, 24, 8);
  LoopMesh m = loop_mesh(p);
  ASSERT_TRUE(fill_mapped_patch(m.walk, m.work));
  for (NodeId v = static_cast<NodeId>(p.size()); v < static_cast<NodeId>(m.work.size()); ++v) {
    const double x = m.work.pts[v].x;
    const bool on_column = std::any_of(p.begin(), p.begin() + 24, [&](const Point& b) { return std::fabs(b.x - x) < 1e-9; });
    EXPECT_TRUE(on_column) << x;
  }
}

TEST(MappedPatch, AcceptsACurvedQuarterAnnulus) {
  expect_valid_grid(annulus_quarter(1, 2, 8, 24), 8, 24);
  // Its grid lines follow the arcs: every new node at a radius of the radial side's nodes.
  LoopMesh m = loop_mesh(annulus_quarter(1, 2, 8, 24));
  ASSERT_TRUE(fill_mapped_patch(m.walk, m.work));
  for (NodeId v = 8 * 2 + 24 * 2; v < static_cast<NodeId>(m.work.size()); ++v) {
    const double r = std::hypot(m.work.pts[v].x, m.work.pts[v].y);
    EXPECT_LT(std::fabs(r * 8 - std::round(r * 8)), 1e-9) << r;
  }
}

TEST(MappedPatch, RejectsFiveCorners) {
  std::vector<Point> p;
  for (int k = 0; k < 5; ++k) {
    const double t0 = 2 * std::numbers::pi * k / 5, t1 = 2 * std::numbers::pi * (k + 1) / 5;
    side(p, {std::cos(t0), std::sin(t0)}, {std::cos(t1), std::sin(t1)}, 14, uniform);
  }
  LoopMesh m = loop_mesh(p);
  EXPECT_FALSE(detect_rectangle(m.walk, m.work));
  EXPECT_FALSE(fill_mapped_patch(m.walk, m.work));
  EXPECT_TRUE(m.work.quads.empty());
  EXPECT_EQ(m.work.size(), p.size());
}

TEST(MappedPatch, RejectsUnequalOppositeSides) {
  std::vector<Point> p;
  side(p, {0, 0}, {20, 0}, 20, uniform);
  side(p, {20, 0}, {20, 14}, 14, uniform);
  side(p, {20, 14}, {0, 14}, 18, uniform);
  side(p, {0, 14}, {0, 0}, 14, uniform);
  LoopMesh m = loop_mesh(p);
  EXPECT_FALSE(detect_rectangle(m.walk, m.work));
  // Equal opposite sides are accepted (the test can tell).
  LoopMesh ok = loop_mesh(rectangle(20, 14, 20, 14));
  EXPECT_TRUE(detect_rectangle(ok.walk, ok.work));
}

TEST(MappedPatch, RejectsAConcaveSideAndABentSide) {
  // A step in the bottom side: a reflex node (interior 270 degrees), the
  // opposite side counts still equal.
  std::vector<Point> p = rectangle(20, 14, 20, 14);
  for (int k = 11; k <= 20; ++k) p[k].y = 1;  // bottom nodes 11.. up by 1,
  p[11].x = 10;                                // node 11 straight above 10: turns of +90 and -90 (interior 270)
  for (int k = 21; k <= 34; ++k) p[k].y = 1 + (p[k].y) * 13.0 / 14.0;
  LoopMesh m = loop_mesh(p);
  EXPECT_FALSE(detect_rectangle(m.walk, m.work));
  // A side node bent by more than the straight tolerance: neither straight nor a corner.
  std::vector<Point> q = rectangle(20, 14, 20, 14);
  q[10] = {10, -0.73};  // bottom middle pulled down: turns of -36 and +72 degrees
  LoopMesh mq = loop_mesh(q);
  EXPECT_FALSE(detect_rectangle(mq.walk, mq.work));
}

// A logical rectangle whose bottom side bulges far into it: two flat
// stretches of edges `flat` long, a bump of edges 0.4 long turning by 28
// degrees at most per node up to 84 degrees and back down, `across` edges on
// the left and right sides. Every node is within the detection's thresholds.
std::vector<Point> bulging_rectangle(int across, double flat) {
  std::vector<Point> p;
  Point at{0, 0};
  while (at.x < 2 - 1e-9) {
    p.push_back(at);
    at.x += flat;
  }
  at.x = 2;
  const double dirs[] = {0, 28, 56, 84, 84, 84, 56, 28, 0, -28, -56, -84, -84, -84, -56, -28, 0};
  for (double d : dirs) {
    p.push_back(at);
    at = {at.x + 0.4 * std::cos(d * std::numbers::pi / 180), at.y + 0.4 * std::sin(d * std::numbers::pi / 180)};
  }
  at.y = 0;
  while (at.x < 8 - 0.5 * flat) {
    p.push_back(at);
    at.x += flat;
  }
  const int bottom_edges = static_cast<int>(p.size());
  side(p, {8, 0}, {8, 2.5}, across, uniform);
  side(p, {8, 2.5}, {0, 2.5}, bottom_edges, uniform);
  side(p, {0, 2.5}, {0, 0}, across, uniform);
  return p;
}

// The grid of this one folds: some quads are not convex.
std::vector<Point> folding_rectangle() { return bulging_rectangle(3, 0.2); }
// The grid of this one does not fold, but has quads below the scaled Jacobian floor.
std::vector<Point> distorted_rectangle() { return bulging_rectangle(11, 1.0); }

void expect_refused(const std::vector<Point>& p) {
  ASSERT_GE(p.size(), static_cast<std::size_t>(kMinMappedNodes));
  LoopMesh m = loop_mesh(p);
  ASSERT_TRUE(detect_rectangle(m.walk, m.work)) << "the shape must pass detection for this test to mean anything";
  EXPECT_FALSE(fill_mapped_patch(m.walk, m.work));
  EXPECT_TRUE(m.work.quads.empty());
  EXPECT_EQ(m.work.size(), p.size());
  EXPECT_EQ(m.work.valence, std::vector<std::int32_t>(p.size(), 2));
}

TEST(MappedPatch, RefusesAGridThatWouldFold) { expect_refused(folding_rectangle()); }

TEST(MappedPatch, RefusesAGridBelowTheQualityFloor) { expect_refused(distorted_rectangle()); }

Domain domain_of(const std::vector<Point>& loop) {
  Domain d;
  d.loops.push_back({loop, {}});
  return d;
}

TEST(MappedPatch, FoldingLoopsAreSplitAndValid) {
  for (const Domain& d : {domain_of(folding_rectangle()), domain_of(distorted_rectangle())})
  for (bool mapped : {true, false}) {
    MeshOptions o;
    o.mapped_patches = mapped;
    const QuadMesh mesh = quadsplit::mesh(d, o);
    EXPECT_TRUE(check_mesh(mesh).ok());
    EXPECT_TRUE(check_mesh(mesh, d).ok());
  }
}

SplitStats split_stats(const Domain& d, bool mapped) {
  WorkMesh work;
  const PreparedDomain prep = prepare_domain(d, work);
  MeshOptions o;
  o.mapped_patches = mapped;
  o.threads = 1;
  return split_all(prep.loops, work, o, prep.diagonal);
}

TEST(MappedPatch, SquareIsOneStructuredPatch) {
  const Domain d = domain_of(rectangle(30, 30, 30, 30));
  const SplitStats on = split_stats(d, true);
  EXPECT_EQ(on.mapped, 1u);
  EXPECT_EQ(on.splits, 0u);
  const SplitStats off = split_stats(d, false);
  EXPECT_EQ(off.mapped, 0u);
  EXPECT_GT(off.splits, 0u);
  for (bool mapped : {true, false}) {
    MeshOptions o;
    o.mapped_patches = mapped;
    const QuadMesh mesh = quadsplit::mesh(d, o);
    ASSERT_TRUE(check_mesh(mesh, d).ok());
    EXPECT_EQ(mesh.quads.size(), 900u);
    if (mapped) {
      const QualitySummary q = summarize_quality(mesh);
      EXPECT_GT(q.min_scaled_jacobian, 1.0 - 1e-9);
      EXPECT_EQ(q.irregular_vertex_fraction, 0.0);
    }
  }
}

// A plate with a hole: the fill takes the rectangles the splitting leaves,
// the mesh is valid either way and the same for every thread count.
Domain plate_with_hole() {
  Domain d;
  d.loops.push_back({rectangle(100, 30, 100, 30), {}});
  std::vector<Point> hole;
  for (int k = 0; k < 32; ++k) {
    const double t = -2 * std::numbers::pi * k / 32;  // clockwise
    hole.push_back({15 + 5 * std::cos(t), 15 + 5 * std::sin(t)});
  }
  d.loops.push_back({hole, {}});
  return d;
}

TEST(MappedPatch, PlateWithHoleValidAndThreadIndependent) {
  const Domain d = plate_with_hole();
  EXPECT_GT(split_stats(d, true).mapped, 0u);
  for (bool mapped : {true, false}) {
    MeshOptions o;
    o.mapped_patches = mapped;
    o.threads = 1;
    const QuadMesh one = quadsplit::mesh(d, o);
    ASSERT_TRUE(check_mesh(one, d).ok());
    o.threads = 2;
    const QuadMesh two = quadsplit::mesh(d, o);
    ASSERT_EQ(one.quads, two.quads);
    ASSERT_EQ(one.nodes.size(), two.nodes.size());
    for (std::size_t k = 0; k < one.nodes.size(); ++k) {
      EXPECT_EQ(one.nodes[k].x, two.nodes[k].x);
      EXPECT_EQ(one.nodes[k].y, two.nodes[k].y);
    }
  }
}

}  // namespace
}  // namespace quadsplit::detail
