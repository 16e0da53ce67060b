// Tests of the triangle fallback (quadrangulate_by_triangles) on convex,
// non-convex, many-node and sliver loops, and of the guarded Laplacian
// smoothing (never inverts, never moves fixed nodes, recentres a node).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "core/work_mesh.hpp"
#include "geometry/convex_quad.hpp"
#include "geometry/predicates.hpp"
#include "quadsplit/check.hpp"
#include "smooth/laplacian_smoothing.hpp"
#include "split/triangle_fallback.hpp"

namespace quadsplit::detail {
namespace {

double polygon_area(const std::vector<Point>& p) {
  const double ox = p[0].x, oy = p[0].y;
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point& u = p[i];
    const Point& v = p[(i + 1) % p.size()];
    a += (u.x - ox) * (v.y - oy) - (u.y - oy) * (v.x - ox);
  }
  return a / 2;
}

double quad_area(const WorkMesh& w, const Quad& q) {
  std::vector<Point> p;
  for (NodeId v : q) p.push_back(w.pts[v]);
  return polygon_area(p);
}

/// A WorkMesh holding the loop's nodes (fixed) and the walk through them.
std::pair<WorkMesh, Walk> loop_mesh(const std::vector<Point>& pts) {
  WorkMesh w;
  Walk walk;
  for (const Point& p : pts) walk.push_back(w.add_node(p, 1.0, true, 2));
  return {std::move(w), walk};
}

/// The quads of `w` as a public QuadMesh (for check_mesh); nodes 0..n-1 are the loop.
QuadMesh as_quad_mesh(const WorkMesh& w, int n) {
  QuadMesh m;
  m.nodes = w.pts;
  for (const Quad& q : w.quads) m.quads.push_back({q[0], q[1], q[2], q[3]});
  for (int i = 0; i < n; ++i) m.boundary_edges.push_back({i, (i + 1) % n, 0});
  return m;
}

/// The quads tile the loop: strictly convex, each loop edge in exactly one
/// quad (forwards), each other edge in exactly two with opposite
/// directions, no node inside another's edge, area equal to the loop's,
/// loop nodes unmoved.
void expect_tiles_loop(const std::vector<Point>& loop, const WorkMesh& w) {
  const int n = static_cast<int>(loop.size());
  ASSERT_FALSE(w.quads.empty());
  for (int i = 0; i < n; ++i) EXPECT_EQ(w.pts[i], loop[i]) << "loop node " << i << " moved";
  std::map<std::pair<NodeId, NodeId>, int> directed;
  double area = 0.0;
  for (const Quad& q : w.quads) {
    const Point &a = w.pts[q[0]], &b = w.pts[q[1]], &c = w.pts[q[2]], &d = w.pts[q[3]];
    EXPECT_TRUE(strictly_convex(a, b, c, d)) << "quad " << q[0] << " " << q[1] << " " << q[2] << " " << q[3];
    for (int k = 0; k < 4; ++k) ++directed[{q[k], q[(k + 1) % 4]}];
    area += quad_area(w, q);
  }
  for (int i = 0; i < n; ++i) {
    const std::pair<NodeId, NodeId> fwd{i, (i + 1) % n}, back{(i + 1) % n, i};
    EXPECT_EQ(directed.count(fwd) ? directed[fwd] : 0, 1) << "loop edge " << i;
    EXPECT_EQ(directed.count(back), 0u) << "loop edge " << i << " used backwards";
  }
  for (const auto& [e, count] : directed) {
    EXPECT_EQ(count, 1) << e.first << "-" << e.second << " used twice the same way";
    const bool loop_edge = e.first < n && e.second < n && e.second == (e.first + 1) % n;
    const std::pair<NodeId, NodeId> back{e.second, e.first};
    if (!loop_edge) {
      EXPECT_EQ(directed.count(back), 1u) << "interior edge " << e.first << "-" << e.second << " in one quad only";
    }
  }
  // No node strictly inside an edge (conforming, no hanging nodes).
  for (const auto& [e, count] : directed) {
    const Point& a = w.pts[e.first];
    const Point& b = w.pts[e.second];
    for (std::size_t v = 0; v < w.size(); ++v) {
      if (static_cast<NodeId>(v) == e.first || static_cast<NodeId>(v) == e.second) continue;
      EXPECT_FALSE(on_segment(w.pts[v], a, b)) << "node " << v << " on edge " << e.first << "-" << e.second;
    }
  }
  const double expect = polygon_area(loop);
  EXPECT_NEAR(area, expect, 1e-9 * std::fabs(expect));
  const CheckReport report = check_mesh(as_quad_mesh(w, n));
  for (const std::string& p : report.problems) ADD_FAILURE() << p;
}

/// Fallback on the loop, then smoothing of its new nodes: both must tile it.
void run_fallback(const std::vector<Point>& loop) {
  ASSERT_EQ(loop.size() % 2, 0u);
  ASSERT_GT(polygon_area(loop), 0.0);
  auto [w, walk] = loop_mesh(loop);
  ASSERT_TRUE(quadrangulate_by_triangles(walk, w));
  EXPECT_GE(w.quads.size(), loop.size() / 2 - 1);
  {
    SCOPED_TRACE("after the fallback");
    expect_tiles_loop(loop, w);
  }
  for (std::size_t v = loop.size(); v < w.size(); ++v) EXPECT_FALSE(w.fixed[v]) << "new node " << v;
  smooth_laplacian(w, 10, 1.0);
  SCOPED_TRACE("after smoothing");
  expect_tiles_loop(loop, w);
}

// ---------------------------------------------------------------- fallback

TEST(TriangleFallback, SquareWithTwoEdgesPerSide) {
  run_fallback({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}});
}

TEST(TriangleFallback, Dart) {
  // Arrowhead: tip (2, 0), notch (0.5, 0): 4 nodes, one reflex.
  run_fallback({{0, -1}, {2, 0}, {0, 1}, {0.5, 0}});
}

TEST(TriangleFallback, ConvexQuadAndLShape) {
  run_fallback({{0, 0}, {3, 0}, {3.5, 2}, {-0.5, 1.5}});
  run_fallback({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  // L with more nodes along its arms.
  run_fallback({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {2, 1}, {1, 1}, {1, 2}, {1, 3}, {0, 3}, {0, 2}, {0, 1}});
}

TEST(TriangleFallback, ZigZagComb) {
  // Bottom edge with a midpoint, top a zig-zag of 21 nodes: 24 nodes.
  std::vector<Point> loop{{0, 0}, {5, 0}, {10, 0}};
  for (int k = 20; k >= 0; --k) loop.push_back({0.5 * k, k % 2 == 0 ? 2.0 : 1.0});
  ASSERT_EQ(loop.size(), 24u);
  run_fallback(loop);
}

TEST(TriangleFallback, RectangularComb) {
  // Five teeth of width 1 and height 2 on a 9 x 1 back.
  std::vector<Point> loop{{0, 0}, {9, 0}};
  for (int t = 4; t >= 0; --t) {
    const double x = 2.0 * t;
    loop.push_back({x + 1, 3});
    loop.push_back({x, 3});
    if (t > 0) {
      loop.push_back({x, 1});
      loop.push_back({x - 1, 1});
    }
  }
  // (9,0) -> (9,3) closes the right side; (0,3) -> (0,0) the left.
  ASSERT_EQ(loop.size() % 2, 0u);
  ASSERT_GE(loop.size(), 20u);
  run_fallback(loop);
}

TEST(TriangleFallback, ThinSliver) {
  // One long bottom edge and a nearly straight top chain at y ~ 0.02.
  run_fallback({{0, 0}, {5.4, 0}, {5.4, 0.02}, {4.3, 0.0201}, {3.2, 0.0199}, {2.1, 0.0202}, {1.0, 0.0198}, {0, 0.02}});
  // And nearly straight in the other sense (slightly concave top).
  run_fallback({{0, 0}, {5.4, 0}, {5.4, 0.02}, {4.3, 0.0195}, {3.2, 0.019}, {2.1, 0.019}, {1.0, 0.0195}, {0, 0.02}});
}

TEST(TriangleFallback, CoastlineSliverNeedsAFan) {
  // From a coastline mesh: two nearly coincident lines (width ~1e-5 over a
  // length of 0.013, far from the origin). Ear clipping leaves flat
  // triangles whose collars round badly; a fan from one end works.
  run_fallback({{150.7311443310069, -22.625330311140484},
                {150.73111201290976, -22.626887366899098},
                {150.73138998793971, -22.61376956652337},
                {150.73136659120104, -22.614860730734907},
                {150.73134562490992, -22.615838545073139},
                {150.73132683659202, -22.616714784295375},
                {150.73131000000001, -22.6175},
                {150.73123319237286, -22.621130296818894}});
}

TEST(TriangleFallback, ManyNodesOnACircle) {
  std::vector<Point> loop;
  for (int k = 0; k < 40; ++k) {
    const double t = 2 * 3.14159265358979323846 * k / 40;
    loop.push_back({std::cos(t), std::sin(t)});
  }
  run_fallback(loop);
}

TEST(TriangleFallback, RefusesOddAndTinyWalks) {
  {
    auto [w, walk] = loop_mesh({{0, 0}, {1, 0}, {0, 1}});
    EXPECT_FALSE(quadrangulate_by_triangles(walk, w));
    EXPECT_TRUE(w.quads.empty());
  }
  {
    auto [w, walk] = loop_mesh({{0, 0}, {1, 0}, {2, 0}, {1, 1}, {0, 1}});
    EXPECT_FALSE(quadrangulate_by_triangles(walk, w));
  }
}

// ---------------------------------------------------------------- smoothing

/// A structured (nx+1) x (ny+1) grid of nodes through f(i, j); boundary nodes fixed.
WorkMesh grid(int nx, int ny, Point (*f)(int, int)) {
  WorkMesh w;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) w.add_node(f(i, j), 1.0, i == 0 || j == 0 || i == nx || j == ny, 4);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const NodeId a = j * (nx + 1) + i;
      w.quads.push_back({a, a + 1, a + nx + 2, a + nx + 1});
    }
  return w;
}

bool all_convex(const WorkMesh& w) {
  return std::all_of(w.quads.begin(), w.quads.end(), [&](const Quad& q) {
    return strictly_convex(w.pts[q[0]], w.pts[q[1]], w.pts[q[2]], w.pts[q[3]]);
  });
}

double min_clearance(const WorkMesh& w) {
  double m = INFINITY;
  for (const Quad& q : w.quads) m = std::min(m, quad_clearance(w.pts[q[0]], w.pts[q[1]], w.pts[q[2]], w.pts[q[3]]));
  return m;
}

// A 2 x 2 grid bent into a chevron, y' = y + 3|x|: the centre's neighbour
// average (0, 1.5) lies above its upper neighbour (0, 1), outside its star.
Point chevron(int i, int j) { return {i - 1.0, j - 1.0 + 3.0 * std::abs(i - 1)}; }

TEST(Smoothing, ChevronWouldInvertUnderPlainLaplacian) {
  WorkMesh w = grid(2, 2, chevron);
  const NodeId centre = 4;
  ASSERT_EQ(w.pts[centre], (Point{0, 0}));
  ASSERT_TRUE(all_convex(w));
  // Plain Laplacian: the centre moves to its neighbours' mean and inverts a quad.
  {
    WorkMesh plain = w;
    plain.pts[centre] = {0.0, (-1.0 + 1.0 + 3.0 + 3.0) / 4};
    EXPECT_FALSE(all_convex(plain));
  }
  const std::vector<Point> before = w.pts;
  const SmoothStats stats = smooth_laplacian(w, 20, 1.0);
  EXPECT_EQ(stats.sweeps, 20);
  EXPECT_EQ(stats.moves + stats.refused, 20u);  // one free node per sweep
  EXPECT_GT(stats.moves, 0u);                    // shortened moves are taken
  EXPECT_TRUE(all_convex(w));
  for (std::size_t v = 0; v < w.size(); ++v)
    if (w.fixed[v]) {
      EXPECT_EQ(w.pts[v], before[v]) << "fixed node " << v << " moved";
    }
  // It moved up, towards the mean, but stayed below (0, 1), and at least the
  // edge floor (core/edge_floor.hpp: a quarter of its mean edge, about 0.52
  // at the start) away from it.
  EXPECT_GT(w.pts[centre].y, 0.3);
  EXPECT_LT(w.pts[centre].y, 1.0 - 0.4);
  EXPECT_DOUBLE_EQ(w.pts[centre].x, 0.0);
}

TEST(Smoothing, ChevronKeepsClearance) {
  WorkMesh w = grid(2, 2, chevron);
  w.clearance = 0.05;
  ASSERT_GT(min_clearance(w), w.clearance);
  smooth_laplacian(w, 20, 1.0);
  EXPECT_TRUE(all_convex(w));
  EXPECT_GE(min_clearance(w), 0.05);
  EXPECT_LT(w.pts[4].y, 1.0);
}

TEST(Smoothing, LBracketMeshStaysConvex) {
  // An L-shaped region meshed as a 4 x 4 grid minus the top-right 2 x 2
  // block, with every interior node scrambled (but all quads convex), and
  // relaxation 1.9 to provoke overshoot.
  WorkMesh w;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  std::map<std::pair<int, int>, NodeId> id;
  auto in_l = [](int i, int j) { return i <= 2 || j <= 2; };
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i) {
      if (!in_l(i, j)) continue;
      const bool boundary = i == 0 || j == 0 || i == 4 || j == 4 || (i == 2 && j >= 2) || (j == 2 && i >= 2);
      Point p{static_cast<double>(i), static_cast<double>(j)};
      if (!boundary) p = {p.x + jitter(rng), p.y + jitter(rng)};
      id[{i, j}] = w.add_node(p, 1.0, boundary, 4);
    }
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
      if (in_l(i + 1, j + 1) && (i < 2 || j < 2))
        w.quads.push_back({id[{i, j}], id[{i + 1, j}], id[{i + 1, j + 1}], id[{i, j + 1}]});
  ASSERT_EQ(w.quads.size(), 12u);
  ASSERT_TRUE(all_convex(w));
  const std::vector<Point> before = w.pts;
  for (int rep = 0; rep < 3; ++rep) {
    smooth_laplacian(w, 10, 1.9);
    EXPECT_TRUE(all_convex(w));
  }
  for (std::size_t v = 0; v < w.size(); ++v)
    if (w.fixed[v]) {
      EXPECT_EQ(w.pts[v], before[v]);
    }
}

Point unit_grid(int i, int j) { return {static_cast<double>(i), static_cast<double>(j)}; }

TEST(Smoothing, DisplacedCentreReturns) {
  WorkMesh w = grid(2, 2, unit_grid);
  const NodeId centre = 4;
  ASSERT_FALSE(w.fixed[centre]);
  w.pts[centre] = {1.3, 0.8};
  smooth_laplacian(w, 3, 1.0);
  EXPECT_NEAR(w.pts[centre].x, 1.0, 1e-12);
  EXPECT_NEAR(w.pts[centre].y, 1.0, 1e-12);
  // Under-relaxed: the offset halves each sweep.
  w.pts[centre] = {1.3, 0.8};
  smooth_laplacian(w, 1, 0.5);
  EXPECT_NEAR(w.pts[centre].x, 1.15, 1e-12);
  EXPECT_NEAR(w.pts[centre].y, 0.9, 1e-12);
  smooth_laplacian(w, 20, 0.5);
  EXPECT_NEAR(w.pts[centre].x, 1.0, 1e-6);
  EXPECT_NEAR(w.pts[centre].y, 1.0, 1e-6);
}

TEST(Smoothing, FixedInteriorNodesNeverMove) {
  WorkMesh w = grid(4, 4, unit_grid);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  for (std::size_t v = 0; v < w.size(); ++v)
    if (!w.fixed[v]) w.pts[v] = {w.pts[v].x + jitter(rng), w.pts[v].y + jitter(rng)};
  const NodeId pinned = 2 * 5 + 2;  // the middle node
  w.fixed[pinned] = 1;
  const Point pin = w.pts[pinned];
  const std::vector<Point> before = w.pts;
  smooth_laplacian(w, 200, 1.0);
  EXPECT_EQ(w.pts[pinned], pin);
  for (std::size_t v = 0; v < w.size(); ++v)
    if (w.fixed[v]) {
      EXPECT_EQ(w.pts[v], before[v]);
    }
  EXPECT_TRUE(all_convex(w));
  // The free nodes converge to the discrete harmonic positions, which are
  // not the unit grid (the pinned node is off it) but do satisfy the mean rule.
  for (std::size_t v = 0; v < w.size(); ++v) {
    if (w.fixed[v]) continue;
    const int i = static_cast<int>(v) % 5, j = static_cast<int>(v) / 5;
    const Point& l = w.pts[j * 5 + i - 1];
    const Point& r = w.pts[j * 5 + i + 1];
    const Point& d = w.pts[(j - 1) * 5 + i];
    const Point& u = w.pts[(j + 1) * 5 + i];
    EXPECT_NEAR(w.pts[v].x, (l.x + r.x + d.x + u.x) / 4, 1e-9);
    EXPECT_NEAR(w.pts[v].y, (l.y + r.y + d.y + u.y) / 4, 1e-9);
  }
}

TEST(Smoothing, ScrambledGridConvergesToTheGrid) {
  WorkMesh w = grid(4, 4, unit_grid);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for (std::size_t v = 0; v < w.size(); ++v)
    if (!w.fixed[v]) w.pts[v] = {w.pts[v].x + jitter(rng), w.pts[v].y + jitter(rng)};
  ASSERT_TRUE(all_convex(w));
  const SmoothStats s = smooth_laplacian(w, 100, 1.5);
  EXPECT_EQ(s.sweeps, 100);
  for (std::size_t v = 0; v < w.size(); ++v) {
    EXPECT_NEAR(w.pts[v].x, static_cast<double>(v % 5), 1e-9) << v;
    EXPECT_NEAR(w.pts[v].y, static_cast<double>(v / 5), 1e-9) << v;
  }
  // Zero sweeps: nothing happens.
  w.pts[6] = {1.2, 1.1};
  const SmoothStats none = smooth_laplacian(w, 0, 1.0);
  EXPECT_EQ(none.sweeps, 0);
  EXPECT_EQ(w.pts[6], (Point{1.2, 1.1}));
}

}  // namespace
}  // namespace quadsplit::detail
