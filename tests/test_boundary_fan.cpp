// Boundary fans (src/cleanup/boundary_fan.hpp): an input vertex near 180
// degrees that lies in one quad gets a second one by an edge rotation.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "cleanup/boundary_fan.hpp"
#include "core/work_mesh.hpp"
#include "smooth/ring_quality.hpp"
#include "support/work_mesh_checks.hpp"

namespace quadsplit::detail {
namespace {

using quadsplit::testing::min_quality;
using quadsplit::testing::quads_at;

// The hexagon b, p, x, y, q, r (counter-clockwise) cut by p-q: the input
// vertex b (170 degrees) is a corner of (b, p, q, r) only. y and q lie on the
// rim of this piece but are no input vertices (in a whole mesh they would be
// inner nodes), so p-q is no leader edge and the diagonal b-y may be made.
WorkMesh hexagon(Point y_at) {
  WorkMesh w;
  const NodeId b = w.add_node({0.0, 0.0}, 1.0, true, 2);
  const NodeId p = w.add_node({1.0, 0.09}, 1.0, true, 2);
  const NodeId x = w.add_node({1.2, 1.2}, 1.0, true, 2);
  const NodeId y = w.add_node(y_at, 1.0, false, 2);
  const NodeId q = w.add_node({-1.2, 1.2}, 1.0, false, 2);
  const NodeId r = w.add_node({-1.0, 0.09}, 1.0, true, 2);
  w.quads = {{b, p, q, r}, {p, x, y, q}};
  w.clearance = 1e-6;
  return w;
}

TEST(BoundaryFan, FlatInputVertexGetsTwoQuads) {
  WorkMesh w = hexagon({0.0, 1.6});
  const double before = min_quality(w);
  ASSERT_LT(before, 0.5);  // the 170 degree corner
  ASSERT_EQ(quads_at(w, 0), 1);
  const std::vector<Point> pts = w.pts;
  const BoundaryFanStats s = boundary_fans(w);
  EXPECT_EQ(s.candidates, 1u);
  EXPECT_EQ(s.moves, 1u);
  EXPECT_EQ(quads_at(w, 0), 2);
  EXPECT_EQ(w.quads.size(), 2u);
  EXPECT_GT(min_quality(w), 0.5);
  EXPECT_GT(min_quality(w), before);
  for (std::size_t v = 0; v < w.size(); ++v) {  // boundary nodes never move
    EXPECT_EQ(w.pts[v].x, pts[v].x);
    EXPECT_EQ(w.pts[v].y, pts[v].y);
  }
}

TEST(BoundaryFanGuard, RotationThatWouldMakeAnInvalidOrWorseQuadIsUndone) {
  // y far to the left: (y, q, r, b) would not be convex at q. y far up: the
  // new quads' worst corner (at y) is sharper than b's 170 degrees now.
  for (const Point y : {Point{-2.0, 2.5}, Point{0.0, 8.0}}) {
    WorkMesh w = hexagon(y);
    const std::vector<Quad> quads = w.quads;
    const double before = min_quality(w);
    ASSERT_GT(before, 0.0);
    const BoundaryFanStats s = boundary_fans(w);
    EXPECT_GE(s.candidates, 1u);  // (x is a second one with y far up)
    EXPECT_EQ(s.moves, 0u);
    EXPECT_EQ(w.quads, quads);
    EXPECT_EQ(min_quality(w), before);
  }
}

TEST(BoundaryFan, NoCandidateNoChange) {
  WorkMesh w = hexagon({0.0, 1.6});
  w.pts[0] = {0.0, -0.6};  // b at about 118 degrees: one quad is what it wants
  const std::vector<Quad> quads = w.quads;
  const BoundaryFanStats s = boundary_fans(w);
  EXPECT_EQ(s.candidates, 0u);
  EXPECT_EQ(w.quads, quads);
}

// An edge between two input nodes may be a leader's (stress leaders seed
// 2004 lost one): never rotated, whatever it would gain.
TEST(BoundaryFanGuard, EdgeBetweenTwoInputNodesStays) {
  WorkMesh w = hexagon({0.0, 1.6});
  w.fixed[4] = 1;  // q: p-q now joins two input nodes
  const std::vector<Quad> quads = w.quads;
  const BoundaryFanStats s = boundary_fans(w);
  EXPECT_EQ(s.candidates, 1u);
  EXPECT_EQ(s.moves, 0u);
  EXPECT_EQ(w.quads, quads);
}

// With the input's edges recorded (as the pipeline does) only those stay:
// p-q between two input nodes rotates when it is a chord, never when it is
// a leader edge.
TEST(BoundaryFanGuard, RecordedLeaderStaysChordRotates) {
  for (const bool leader : {true, false}) {
    WorkMesh w = hexagon({0.0, 1.6});
    w.fixed[4] = 1;  // q
    std::vector<std::uint64_t> input = {WorkMesh::edge_key(0, 1), WorkMesh::edge_key(1, 2), WorkMesh::edge_key(5, 0)};
    if (leader) input.push_back(WorkMesh::edge_key(1, 4));
    w.set_input_edges(input);
    EXPECT_EQ(w.input_edge(1, 4), leader);
    EXPECT_TRUE(w.input_edge(0, 1));
    EXPECT_FALSE(w.input_edge(1, 3));  // y is free: never an input edge
    const std::vector<Quad> quads = w.quads;
    const BoundaryFanStats s = boundary_fans(w);
    EXPECT_EQ(s.candidates, 1u);
    if (leader) {
      EXPECT_EQ(s.moves, 0u);
      EXPECT_EQ(w.quads, quads);
    } else {
      EXPECT_EQ(s.moves, 1u);
      EXPECT_EQ(quads_at(w, 0), 2);
      EXPECT_GT(min_quality(w), 0.5);
    }
  }
}

}  // namespace
}  // namespace quadsplit::detail
