// The boundary-aware parts of the clean-up and of the optimisation: a node's
// fan of quads on the boundary, removal of a valence-3 node next to the
// boundary, and an optimiser that is not stalled by a bad corner it cannot move.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "cleanup/quad_topology.hpp"
#include "cleanup/topological_cleanup.hpp"
#include "core/work_mesh.hpp"
#include "smooth/quality_optimization.hpp"
#include "smooth/quality_stages.hpp"
#include "support/work_mesh_grid.hpp"

namespace quadsplit::detail {
namespace {

WorkMesh grid(int n) { return quadsplit::testing::work_mesh_grid(n); }

// Smallest corner sine over every corner of every quad, optionally skipping one (quad, corner).
double min_corner_sine(const WorkMesh& w, int skip_quad = -1, NodeId skip_node = -1) {
  double m = 2.0;
  for (std::size_t k = 0; k < w.quads.size(); ++k)
    for (int i = 0; i < 4; ++i) {
      const Quad& q = w.quads[k];
      if (static_cast<int>(k) == skip_quad && q[i] == skip_node) continue;
      const Point &p = w.pts[q[i]], &a = w.pts[q[(i + 1) % 4]], &b = w.pts[q[(i + 3) % 4]];
      const double ux = a.x - p.x, uy = a.y - p.y, vx = b.x - p.x, vy = b.y - p.y;
      m = std::min(m, (ux * vy - uy * vx) / (std::hypot(ux, uy) * std::hypot(vx, vy)));
    }
  return m;
}

TEST(QuadTopology, FanListsEveryQuadAtABoundaryNode) {
  WorkMesh w = grid(3);
  const QuadTopology t(w);
  std::vector<std::int32_t> fan;
  // Corner 0: one quad; bottom node 1: two; interior node 5: four (closed).
  const std::map<NodeId, std::size_t> want = {{0, 1}, {1, 2}, {5, 4}, {15, 1}, {7, 2}};
  for (const auto& [v, n] : want) {
    t.fan(v, fan);
    ASSERT_EQ(fan.size(), n) << "node " << v;
    std::vector<std::int32_t> quads;
    for (std::int32_t h : fan) {
      EXPECT_EQ(t.from(h), v);
      quads.push_back(h >> 2);
    }
    std::sort(quads.begin(), quads.end());
    EXPECT_EQ(std::unique(quads.begin(), quads.end()), quads.end()) << "node " << v;
  }
  // Straight boundary nodes want 2 quads, right-angle corners 1, interior nodes 4.
  EXPECT_NEAR(t.wanted[0], 1.0, 1e-6);
  EXPECT_NEAR(t.wanted[1], 2.0, 1e-6);
  EXPECT_NEAR(t.wanted[5], 4.0, 1e-6);
}

// A regular hexagon (all nodes fixed) cut into three quads around its centre:
// the centre is an irregular (valence-3) interior node; the clean-up replaces
// the three quads by two, leaving no interior node.
TEST(Cleanup, RemovesAValence3NodeNextToTheBoundary) {
  WorkMesh w;
  for (int k = 0; k < 6; ++k) {
    const double a = k * M_PI / 3.0;
    w.add_node({std::cos(a), std::sin(a)}, 1.0, true, 2);
  }
  const NodeId c = w.add_node({0.0, 0.0}, 1.0, false, 4);
  w.quads = {{c, 0, 1, 2}, {c, 2, 3, 4}, {c, 4, 5, 0}};
  w.clearance = 1e-9;
  const double before = min_scaled_jacobian(w);
  const CleanupStats s = topological_cleanup(w);
  EXPECT_EQ(s.removals, 1u);
  ASSERT_EQ(w.quads.size(), 2u);
  for (const Quad& q : w.quads) EXPECT_EQ(std::count(q.begin(), q.end(), c), 0);
  EXPECT_GE(min_scaled_jacobian(w), std::min(before, 0.75) - 1e-12);
  EXPECT_GT(min_corner_sine(w), 0.0);  // both quads counter-clockwise and convex
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(w.pts[k].x, std::cos(k * M_PI / 3.0));
  }
}

// Node 4 of a 3 x 3 grid whose far corner 8 is pulled out to (3, 3): quad
// (4, 5, 8, 7) has a 37 degree corner at 8 that moving 4 cannot change. The
// ring's worst quad is that one, so a search on the quads' worst value finds
// nothing; the optimiser raises the corners that do move with node 4.
TEST(Optimize, IsNotStalledByACornerTheNodeCannotMove) {
  WorkMesh w = grid(2);
  w.pts[8] = {3.0, 3.0};
  w.pts[4] = {0.9, 0.9};
  const double fixed_corner = min_scaled_jacobian(w);
  ASSERT_NEAR(fixed_corner, 0.6, 1e-9);
  const double moving_before = min_corner_sine(w, 3, 8);
  const OptimizeStats s = optimize_worst_quality(w, 4, 0.9);
  EXPECT_GT(s.moves, 0u);
  EXPECT_GT(min_corner_sine(w, 3, 8), moving_before + 0.01);
  EXPECT_GE(min_scaled_jacobian(w), fixed_corner - 1e-12);
}

}  // namespace
}  // namespace quadsplit::detail
