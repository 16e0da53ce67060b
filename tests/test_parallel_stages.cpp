// The parallel parts of the mapped-patch fill give the same grid for every
// thread count (the renumbering of the result and the clean-up's parallel
// first tests are covered by test_parallel_smoothing's whole-mesher test);
// so do the clean-up's topology tables, the hole bridges' candidate search
// and the splitting whose tasks start during the top-level splits (from
// their walk's nodes only, which needs the mesh to depend on the node ids
// only through their order).

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <optional>
#include <vector>

#include "cleanup/irregular_count.hpp"
#include "cleanup/quad_topology.hpp"
#include "cleanup/topological_cleanup.hpp"
#include "core/work_mesh.hpp"
#include "domain/prepare_domain.hpp"
#include "quadsplit/mesh.hpp"
#include "split/mapped_patch.hpp"
#include "split/recursive_split.hpp"

namespace quadsplit::detail {
namespace {

// A graded annulus sector r in [1, 3] x angle [0, span] as an input loop
// (radial sides of `radial` edges, graded; arcs of `arc` edges).
WorkMesh annulus_loop(int radial, int arc, double span, Walk& walk) {
  std::vector<Point> p;
  auto r_at = [radial](int k) { return 1.0 + 2.0 * std::pow(static_cast<double>(k) / radial, 1.3); };
  for (int k = 0; k < radial; ++k) p.push_back({r_at(k), 0.0});
  for (int k = 0; k < arc; ++k) {
    const double t = span * k / arc;
    p.push_back({3.0 * std::cos(t), 3.0 * std::sin(t)});
  }
  for (int k = radial; k > 0; --k) p.push_back({r_at(k) * std::cos(span), r_at(k) * std::sin(span)});
  for (int k = arc; k > 0; --k) {
    const double t = span * k / arc;
    p.push_back({std::cos(t), std::sin(t)});
  }
  WorkMesh w;
  const std::size_t n = p.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Point& a = p[k];
    const Point& b = p[(k + n - 1) % n];
    const Point& c = p[(k + 1) % n];
    const double h = 0.5 * (std::hypot(a.x - b.x, a.y - b.y) + std::hypot(c.x - a.x, c.y - a.y));
    const NodeId v = w.add_node(a, h, true, 4);
    w.valence[v] = 2;
    walk.push_back(v);
  }
  w.clearance = 1e-12;
  return w;
}

TEST(ParallelMappedPatch, TheSameGridForOneTwoAndThreeThreads) {
  Walk walk;
  const WorkMesh base = annulus_loop(500, 700, 0.5 * std::numbers::pi, walk);  // 350,000 quads: 3 ranges of rows
  WorkMesh one = base;
  ASSERT_TRUE(fill_mapped_patch(walk, one, 1));
  ASSERT_EQ(one.quads.size(), 350000u);
  for (int threads : {2, 3, 0}) {
    WorkMesh w = base;
    ASSERT_TRUE(fill_mapped_patch(walk, w, threads)) << threads;
    ASSERT_EQ(w.pts.size(), one.pts.size()) << threads;
    EXPECT_EQ(std::memcmp(w.pts.data(), one.pts.data(), w.pts.size() * sizeof(Point)), 0) << threads;
    EXPECT_EQ(w.spacing, one.spacing) << threads;
    EXPECT_EQ(w.quads, one.quads) << threads;
    EXPECT_EQ(w.valence, one.valence) << threads;
    EXPECT_EQ(w.fixed, one.fixed) << threads;
    EXPECT_EQ(w.ideal_valence, one.ideal_valence) << threads;
  }
  // Every interior node is in four quads, numbered row by row after the loop's.
  std::vector<int> count(one.size(), 0);
  for (const Quad& q : one.quads)
    for (NodeId v : q) ++count[v];
  for (std::size_t v = walk.size(); v < one.size(); ++v) ASSERT_EQ(count[v], 4) << v;
}

// A fine version of test_mapped_patch's folding rectangle: [0, 8] x [0, 2.5]
// whose bottom side has a bump most of the way up; the transfinite grid
// folds over it. `s` refines every side s times.
WorkMesh bump_loop(int s, Walk& walk) {
  std::vector<Point> p;
  const double flat = 0.2 / s;
  Point at{0, 0};
  while (at.x < 2 - 1e-9) {
    p.push_back(at);
    at.x += flat;
  }
  at.x = 2;
  const double dirs[] = {0, 28, 56, 84, 84, 84, 56, 28, 0, -28, -56, -84, -84, -84, -56, -28, 0};
  for (double d : dirs)
    for (int k = 0; k < s; ++k) {
      p.push_back(at);
      at = {at.x + 0.4 / s * std::cos(d * std::numbers::pi / 180), at.y + 0.4 / s * std::sin(d * std::numbers::pi / 180)};
    }
  at.y = 0;
  while (at.x < 8 - 0.5 * flat) {
    p.push_back(at);
    at.x += flat;
  }
  const int bottom = static_cast<int>(p.size()), across = 3 * s;
  auto line = [&p](Point a, Point b, int edges) {
    for (int k = 0; k < edges; ++k) p.push_back({a.x + (b.x - a.x) * k / edges, a.y + (b.y - a.y) * k / edges});
  };
  line({8, 0}, {8, 2.5}, across);
  line({8, 2.5}, {0, 2.5}, bottom);
  line({0, 2.5}, {0, 0}, across);
  WorkMesh w;
  for (const Point& q : p) {
    const NodeId v = w.add_node(q, 0.2 / s, true, 4);
    w.valence[v] = 2;
    walk.push_back(v);
  }
  w.clearance = 1e-12;
  return w;
}

TEST(ParallelMappedPatch, RefusesAFoldingGridWithThreadsToo) {
  Walk walk;
  const WorkMesh w = bump_loop(44, walk);  // about 1,700 x 130 grid points: 2 ranges of rows
  const std::optional<RectangleSides> sides = detect_rectangle(walk, w);
  ASSERT_TRUE(sides) << "the shape must pass detection for this test to mean anything";
  ASSERT_GE(static_cast<double>(sides->i + 1) * (sides->j + 1), 200000.0);
  for (int threads : {1, 2, 3}) {
    WorkMesh t = w;
    EXPECT_FALSE(fill_mapped_patch(walk, t, threads)) << threads;
    EXPECT_EQ(t.size(), w.size()) << threads;
    EXPECT_TRUE(t.quads.empty()) << threads;
    EXPECT_EQ(t.valence, w.valence) << threads;
  }
}

TEST(ParallelTopology, TheSameTablesForOneTwoAndThreeThreads) {
  Walk walk;
  WorkMesh w = annulus_loop(300, 500, 0.5 * std::numbers::pi, walk);  // 150,000 quads: 2 or 3 ranges
  ASSERT_TRUE(fill_mapped_patch(walk, w, 1));
  // Some inner nodes fixed: they are not free and get angle sums, like the boundary's.
  for (std::size_t v = walk.size(); v < w.size(); v += 997) w.fixed[v] = 1;
  const QuadTopology one(w, 1);
  std::size_t boundary = 0, free_nodes = 0;
  for (std::size_t h = 0; h < one.twin.size(); ++h) {
    const std::int32_t t = one.twin[h];
    if (t < 0) {
      ++boundary;
      continue;
    }
    ASSERT_EQ(one.twin[static_cast<std::size_t>(t)], static_cast<std::int32_t>(h));
    ASSERT_EQ(one.from(t), one.to(static_cast<std::int32_t>(h)));
  }
  for (std::uint8_t f : one.free) free_nodes += f;
  EXPECT_EQ(boundary, walk.size());  // each loop edge once
  EXPECT_GT(free_nodes, 100000u);
  EXPECT_FLOAT_EQ(one.wanted[walk[1]], 2.0f);  // a node along a straight side wants two quads
  for (int threads : {2, 3, 0}) {
    const QuadTopology t(w, threads);
    ASSERT_EQ(t.twin.size(), one.twin.size());
    for (std::size_t h = 0; h < one.twin.size(); ++h) ASSERT_EQ(t.twin[h], one.twin[h]) << threads << " half-edge " << h;
    EXPECT_EQ(t.dead, one.dead) << threads;
    EXPECT_EQ(t.corner, one.corner) << threads;
    EXPECT_EQ(t.valence, one.valence) << threads;
    EXPECT_EQ(t.free, one.free) << threads;
    EXPECT_EQ(t.wanted, one.wanted) << threads;
  }
}

// A 6 x 4 rectangle with rows x cols circular holes of `n` nodes each.
Domain holes_domain(int rows, int cols, int n, int outer_per_side) {
  Domain d;
  Loop outer;
  const double W = 6.0, H = 4.0;
  for (int s = 0; s < 4; ++s)
    for (int i = 0; i < outer_per_side; ++i) {
      const double t = static_cast<double>(i) / outer_per_side;
      const Point c[4] = {{W * t, 0}, {W, H * t}, {W * (1 - t), H}, {0, H * (1 - t)}};
      outer.nodes.push_back(c[s]);
    }
  d.loops.push_back(outer);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      Loop hole;
      const double cx = W * (c + 0.5) / cols, cy = H * (r + 0.5) / rows, rad = 0.25 * std::min(W / cols, H / rows);
      for (int k = n; k > 0; --k) {  // clockwise
        const double a = 2.0 * std::numbers::pi * k / n + 0.1 * r + 0.05 * c;
        hole.nodes.push_back({cx + rad * std::cos(a), cy + rad * std::sin(a)});
      }
      d.loops.push_back(hole);
    }
  return d;
}

TEST(ParallelBridges, TheSameBridgesForOneTwoAndThreeThreads) {
  const Domain d = holes_domain(6, 6, 200, 60);  // 7,200 hole nodes: three ranges of the candidate search
  WorkMesh one;
  const PreparedDomain p1 = prepare_domain(d, one, 1);
  ASSERT_EQ(p1.loops.size(), 1u);  // every hole bridged
  EXPECT_GT(one.size(), 7200u + 240u);  // with bridge nodes
  for (int threads : {2, 3, 0}) {
    WorkMesh w;
    const PreparedDomain p = prepare_domain(d, w, threads);
    EXPECT_EQ(p.loops, p1.loops) << threads;
    ASSERT_EQ(w.size(), one.size()) << threads;
    EXPECT_EQ(std::memcmp(w.pts.data(), one.pts.data(), w.pts.size() * sizeof(Point)), 0) << threads;
    EXPECT_EQ(w.valence, one.valence) << threads;
  }
}

TEST(ParallelSplitting, TasksStartedDuringTheTopLevelSplitsGiveTheSameMesh) {
  const Domain d = holes_domain(2, 3, 120, 200);  // loops of ~1,500 nodes: top-level splits, then tasks
  WorkMesh base;
  const PreparedDomain prep = prepare_domain(d, base, 1);
  WorkMesh one = base;
  MeshOptions o;
  o.threads = 1;
  split_all(prep.loops, one, o, prep.diagonal);
  ASSERT_GT(one.quads.size(), 20000u);
  for (int threads : {2, 3}) {
    WorkMesh w = base;
    o.threads = threads;
    split_all(prep.loops, w, o, prep.diagonal);
    ASSERT_EQ(w.size(), one.size()) << threads;
    EXPECT_EQ(w.quads, one.quads) << threads;
    EXPECT_EQ(std::memcmp(w.pts.data(), one.pts.data(), w.pts.size() * sizeof(Point)), 0) << threads;
    EXPECT_EQ(w.valence, one.valence) << threads;
  }
}

// A split task starts from its walk's nodes only, renumbered in the order
// of their ids (src/split/recursive_split.cpp): that is right only if the
// splitting reads no other node before its own and depends on the ids only
// through their order. Here the same loops are split in a mesh whose nodes
// are spread out among unrelated ones (other ids, the same order): the
// mesh must be the same, node for node, at every thread count.
TEST(ParallelSplitting, TheMeshDependsOnTheNodeIdsOnlyThroughTheirOrder) {
  const Domain d = holes_domain(2, 2, 100, 160);  // bridged loops: walks that repeat nodes
  WorkMesh base;
  const PreparedDomain prep = prepare_domain(d, base, 1);
  const std::size_t n = base.size();
  constexpr NodeId kSpread = 3;  // node v becomes 3 v + 1; 3 v and 3 v + 2 are unused nodes
  WorkMesh spread;
  spread.clearance = base.clearance;
  spread.size_sources = base.size_sources;
  for (std::size_t v = 0; v < n; ++v) {
    for (int k = 0; k < kSpread; ++k) {
      const bool real = k == 1;
      const Point p = real ? base.pts[v] : Point{3.0 + 0.001 * static_cast<double>(v), 2.0 + 0.5 * k};
      const NodeId u = spread.add_node(p, real ? base.spacing[v] : 1.0, real ? base.fixed[v] != 0 : false,
                                       real ? base.ideal_valence[v] : 4);
      if (real) spread.valence[static_cast<std::size_t>(u)] = base.valence[v];
    }
  }
  std::vector<Walk> loops = prep.loops;
  for (Walk& w : loops)
    for (NodeId& v : w) v = kSpread * v + 1;
  const auto old_id = [&](NodeId v) {  // the spread mesh's id for the plain mesh's node v
    return static_cast<std::size_t>(v) < n ? kSpread * v + 1 : v - static_cast<NodeId>(n) + kSpread * static_cast<NodeId>(n);
  };
  MeshOptions o;
  for (int threads : {1, 2, 3}) {
    o.threads = threads;
    WorkMesh plain = base, wide = spread;
    split_all(prep.loops, plain, o, prep.diagonal);
    split_all(loops, wide, o, prep.diagonal);
    ASSERT_GT(plain.quads.size(), 5000u);
    ASSERT_EQ(wide.size() - spread.size(), plain.size() - n) << threads;
    ASSERT_EQ(wide.quads.size(), plain.quads.size()) << threads;
    for (std::size_t q = 0; q < plain.quads.size(); ++q)
      for (int i = 0; i < 4; ++i) ASSERT_EQ(wide.quads[q][i], old_id(plain.quads[q][i])) << threads << " quad " << q;
    for (std::size_t v = n; v < plain.size(); ++v) {
      const auto u = static_cast<std::size_t>(old_id(static_cast<NodeId>(v)));
      ASSERT_EQ(std::memcmp(&wide.pts[u], &plain.pts[v], sizeof(Point)), 0) << threads << " node " << v;
      EXPECT_EQ(wide.valence[u], plain.valence[v]) << threads;
    }
    for (std::size_t v = 0; v < n; ++v) EXPECT_EQ(wide.valence[static_cast<std::size_t>(old_id(static_cast<NodeId>(v)))], plain.valence[v]);
  }
}


// The clean-up's first pass with threads walks only the candidates its
// parallel first tests find hopeful (and those an accepted move re-opens):
// on a mesh above two ranges of quads that needs many moves, the same moves
// and the same mesh for one, two and three threads.
TEST(ParallelCleanup, TheSameMovesAndMeshForOneTwoAndThreeThreads) {
  const Domain d = holes_domain(4, 6, 160, 500);
  WorkMesh base;
  const PreparedDomain prep = prepare_domain(d, base, 1);
  MeshOptions o;
  o.threads = 1;
  split_all(prep.loops, base, o, prep.diagonal);
  ASSERT_GT(base.quads.size(), 100000u);  // two ranges of first tests at two threads, three at three
  WorkMesh one = base;
  const CleanupStats s1 = topological_cleanup(one, 3, -2.0, {}, 1);
  EXPECT_GT(s1.collapses + s1.swaps + s1.removals, 300u);
  EXPECT_GT(s1.passes, 1);
  for (int threads : {2, 3}) {
    WorkMesh w = base;
    const CleanupStats s = topological_cleanup(w, 3, -2.0, {}, threads);
    EXPECT_EQ(s.collapses, s1.collapses) << threads;
    EXPECT_EQ(s.swaps, s1.swaps) << threads;
    EXPECT_EQ(s.removals, s1.removals) << threads;
    EXPECT_EQ(s.passes, s1.passes) << threads;
    ASSERT_EQ(w.size(), one.size()) << threads;
    EXPECT_EQ(std::memcmp(w.pts.data(), one.pts.data(), w.pts.size() * sizeof(Point)), 0) << threads;
    EXPECT_EQ(w.quads, one.quads) << threads;
    EXPECT_EQ(w.valence, one.valence) << threads;
  }
}

// A quality stage that reports no move leaves the mesh bit for bit as it
// was (src/smooth/quality_stages.cpp then reports the minimum before as the
// one after, without a pass over every quad): here a clean-up that still
// tries (and undoes) moves on an unstructured mesh, after it has converged.
TEST(QualityStages, ACleanUpWithoutMovesLeavesTheMeshAsItWas) {
  const Domain d = holes_domain(1, 2, 60, 80);
  WorkMesh w;
  const PreparedDomain prep = prepare_domain(d, w, 1);
  MeshOptions o;
  o.threads = 1;
  split_all(prep.loops, w, o, prep.diagonal);
  ASSERT_GT(w.quads.size(), 2000u);
  std::size_t moves = 1;
  int runs = 0;
  WorkMesh before;
  for (; moves > 0 && runs < 20; ++runs) {
    before = w;
    const CleanupStats s = topological_cleanup(w, 3, -2.0, {}, runs % 2 + 1);
    moves = s.collapses + s.swaps + s.removals;
    if (runs == 0) {
      EXPECT_GT(moves, 0u);  // it did change the mesh at first
    }
  }
  ASSERT_EQ(moves, 0u);
  ASSERT_TRUE(any_irregular_free_node(before));  // so the last run did try moves
  ASSERT_EQ(w.size(), before.size());
  EXPECT_EQ(std::memcmp(w.pts.data(), before.pts.data(), w.pts.size() * sizeof(Point)), 0);
  EXPECT_EQ(w.quads, before.quads);
  EXPECT_EQ(w.valence, before.valence);
}

}  // namespace
}  // namespace quadsplit::detail
